#include "armtracker/tracking/output_frame.hpp"

#include <cmath>

#include "armtracker/conventions.hpp"

namespace armtracker {

double headingAboutVertical_rad(const Eigen::Quaterniond& q) {
  if (q.w() == 0.0 && q.z() == 0.0) return 0.0;
  // q and −q are one rotation: the twist of −q is the same turn, so fold into (−π, π].
  const double heading_rad = 2.0 * std::atan2(q.z(), q.w());
  if (heading_rad > kPi) return heading_rad - 2.0 * kPi;
  if (heading_rad <= -kPi) return heading_rad + 2.0 * kPi;
  return heading_rad;
}

void OutputFrame::setReference(const Eigen::Quaterniond& q_imu_tpose_from_enu, const Eigen::Quaterniond& m_arm_from_imu) {
  q_imu_tpose_from_enu_ = q_imu_tpose_from_enu;
  m_arm_from_imu_ = m_arm_from_imu;
  q_G_from_G0_.setIdentity();
}

Eigen::Quaterniond OutputFrame::upperArmInG(const Eigen::Quaterniond& q_enu_from_imu) const {
  return (q_G_from_G0_ * m_arm_from_imu_ * q_imu_tpose_from_enu_ * q_enu_from_imu * m_arm_from_imu_.conjugate())
      .normalized();
}

void OutputFrame::resetHeading(const Eigen::Quaterniond& q_enu_from_imu) {
  // In G0 the arm's heading is h0; the reset's G is G0 turned by h0 about the vertical, so
  // Y = R_z(−h0) whatever earlier resets made it (a heading about z adds under R_z).
  const Eigen::Quaterniond q_G0_from_upperarm =
      (m_arm_from_imu_ * q_imu_tpose_from_enu_ * q_enu_from_imu * m_arm_from_imu_.conjugate()).normalized();
  // A twist too small to normalise (a half turn about a horizontal axis) has no heading.
  if (std::hypot(q_G0_from_upperarm.w(), q_G0_from_upperarm.z()) < 1e-9) return;
  q_G_from_G0_ = Eigen::AngleAxisd(-headingAboutVertical_rad(q_G0_from_upperarm), Eigen::Vector3d::UnitZ());
}

Eigen::Quaterniond leverArmMounting(const calibration::LeverArmFit& fit, const Eigen::Quaterniond& q_arm_from_imu_tilt) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-fit.yaw_applied_rad, Eigen::Vector3d::UnitZ())) * q_arm_from_imu_tilt;
}

}  // namespace armtracker
