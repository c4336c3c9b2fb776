#pragma once
// The first orientation of a filter, from one accelerometer + magnetometer reading.
#include <Eigen/Geometry>
#include <optional>

namespace armtracker {

// q_enu_from_sensor such that the accelerometer's direction maps to up (+z) and the
// horizontal part of the field to north (+y). Empty if the two are (nearly) parallel
// or either is zero: no heading can be had from them.
std::optional<Eigen::Quaterniond> orientationFromAccMag(const Eigen::Vector3d& accel_sensor_mps2,
                                                        const Eigen::Vector3d& mag_sensor);

// The Earth field in ENU implied by a reading taken at q_enu_from_sensor: (0, B_horizontal,
// B_up) after removing any east component (which the heading definition makes zero).
Eigen::Vector3d referenceFieldEnu(const Eigen::Quaterniond& q_enu_from_sensor, const Eigen::Vector3d& mag_sensor);

}  // namespace armtracker
