#include "armtracker/kinematics/arm_kinematics.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armtracker {

namespace {

constexpr double kMaxSegmentLengthM = 1.5;

// Shortest text that reads back as the same double ("0.3", not "0.300000").
std::string formatNumber(double value) {
  char text[32];
  const std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
  return std::string(text, written.ptr);
}

void checkLength(const char* field, double length_m) {
  if (std::isfinite(length_m) && length_m > 0.0 && length_m <= kMaxSegmentLengthM) return;
  throw std::invalid_argument("ArmGeometry." + std::string(field) + " = " +
                              formatNumber(length_m) + " m, expected a finite length in (0, " +
                              formatNumber(kMaxSegmentLengthM) + "] m");
}

// [0 v]: a vector as a pure quaternion.
Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return {0.0, v.x(), v.y(), v.z()}; }

// q ⊗ [0 v] ⊗ q*, the vector part (Hamilton product, conventions.hpp).
Eigen::Vector3d rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  return (q * pure(v) * q.conjugate()).vec();
}

}  // namespace

void ArmGeometry::validate() const {
  checkLength("upper_arm_length_m", upper_arm_length_m);
  checkLength("forearm_length_m", forearm_length_m);
  if (side != ArmSide::kRight && side != ArmSide::kLeft) {
    throw std::invalid_argument("ArmGeometry.side = " + std::to_string(static_cast<int>(side)) +
                                ", expected ArmSide::kRight or ArmSide::kLeft");
  }
}

ArmPose armPose(const Eigen::Quaterniond& q_world_from_upperarm, double elbow_flexion_rad,
                const ArmGeometry& geometry) {
  // The paper's equations are for the right arm. The left arm is its mirror image (header):
  // the segments lie along −x of the IMU frame and flexion turns about −z_IMU.
  const double axis_sign = geometry.side == ArmSide::kRight ? 1.0 : -1.0;
  const double theta_rad = axis_sign * elbow_flexion_rad;

  ArmPose pose;
  const Eigen::Quaterniond q_u = q_world_from_upperarm.normalized();
  pose.q_world_from_upperarm = q_u;

  // eq. (5): p_e = q_u ⊗ [l_u 0 0] ⊗ q_u*.
  pose.elbow_world_m = rotate(q_u, Eigen::Vector3d(axis_sign * geometry.upper_arm_length_m, 0.0, 0.0));

  // eq. (8): z_IMU = q_u ⊗ z_G ⊗ q_u*, the elbow hinge in the world frame.
  const Eigen::Vector3d z_imu_world = rotate(q_u, Eigen::Vector3d::UnitZ());

  // eq. (7): q_f = [cos(θ/2), z_IMU sin(θ/2)] ⊗ q_u.
  const double half_theta_rad = 0.5 * theta_rad;
  const Eigen::Vector3d elbow_axis_part = z_imu_world * std::sin(half_theta_rad);
  const Eigen::Quaterniond q_world_elbow_turn(std::cos(half_theta_rad), elbow_axis_part.x(),
                                              elbow_axis_part.y(), elbow_axis_part.z());
  pose.q_world_from_forearm = q_world_elbow_turn * q_u;

  // eq. (6): p_w = p_e + q_f ⊗ [l_f 0 0] ⊗ q_f*.
  pose.wrist_world_m =
      pose.elbow_world_m +
      rotate(pose.q_world_from_forearm, Eigen::Vector3d(axis_sign * geometry.forearm_length_m, 0.0, 0.0));
  return pose;
}

}  // namespace armtracker
