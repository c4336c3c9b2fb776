#include "armtracker/tracking/attitude_uncertainty.hpp"

#include <algorithm>
#include <cmath>

namespace armtracker {

AttitudeUncertainty attitudeUncertaintyInG(const Eigen::Quaterniond& q_G_from_enu,
                                           const Eigen::Matrix3d& covariance_now_enu_rad2,
                                           const Eigen::Matrix3d& covariance_reference_enu_rad2) {
  const Eigen::Matrix3d r_G_from_enu = q_G_from_enu.normalized().toRotationMatrix();
  AttitudeUncertainty u;
  const Eigen::Matrix3d sum_enu = covariance_now_enu_rad2 + covariance_reference_enu_rad2;
  u.covariance_G_rad2 = r_G_from_enu * sum_enu * r_G_from_enu.transpose();
  u.covariance_G_rad2 = 0.5 * (u.covariance_G_rad2 + u.covariance_G_rad2.transpose());
  u.up_G = r_G_from_enu * Eigen::Vector3d::UnitZ();
  return u;
}

double headingStd_rad(const AttitudeUncertainty& u) {
  // Rounding can leave a variance of a nearly singular covariance a hair below zero.
  return std::sqrt(std::max(0.0, u.up_G.dot(u.covariance_G_rad2 * u.up_G)));
}

double tiltStd_rad(const AttitudeUncertainty& u) {
  // The trace is invariant: the horizontal plane holds what the vertical does not.
  const double horizontal_rad2 = u.covariance_G_rad2.trace() - u.up_G.dot(u.covariance_G_rad2 * u.up_G);
  return std::sqrt(std::max(0.0, 0.5 * horizontal_rad2));
}

}  // namespace armtracker
