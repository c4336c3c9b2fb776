#include "armtracker/filter/initialization.hpp"

#include <Eigen/Core>

namespace armtracker {

std::optional<Eigen::Quaterniond> orientationFromAccMag(const Eigen::Vector3d& accel_sensor_mps2,
                                                        const Eigen::Vector3d& mag_sensor) {
  const double accel_norm = accel_sensor_mps2.norm();
  const double mag_norm = mag_sensor.norm();
  if (!(accel_norm > 0.0) || !(mag_norm > 0.0)) return std::nullopt;
  const Eigen::Vector3d up_sensor = accel_sensor_mps2 / accel_norm;
  const Eigen::Vector3d east_unnormalised = (mag_sensor / mag_norm).cross(up_sensor);
  // sin of the angle between field and vertical; below ~1° the heading is meaningless.
  if (east_unnormalised.norm() < 0.02) return std::nullopt;
  const Eigen::Vector3d east_sensor = east_unnormalised.normalized();
  const Eigen::Vector3d north_sensor = up_sensor.cross(east_sensor);
  // Rows of R_enu_from_sensor are the world axes expressed in the sensor frame.
  Eigen::Matrix3d r_enu_from_sensor;
  r_enu_from_sensor.row(0) = east_sensor.transpose();
  r_enu_from_sensor.row(1) = north_sensor.transpose();
  r_enu_from_sensor.row(2) = up_sensor.transpose();
  return Eigen::Quaterniond(r_enu_from_sensor).normalized();
}

Eigen::Vector3d referenceFieldEnu(const Eigen::Quaterniond& q_enu_from_sensor, const Eigen::Vector3d& mag_sensor) {
  const Eigen::Vector3d field_enu = q_enu_from_sensor * mag_sensor;
  return {0.0, field_enu.head<2>().norm(), field_enu.z()};
}

}  // namespace armtracker
