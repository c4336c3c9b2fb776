#include "armtracker/sim/arm_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/sim/range_check.hpp"

namespace armtracker::sim {

namespace {

constexpr int kSwivelSteps = 72;  // 5° apart (header)

// The pose with the humerus along elbow_G_m / l_u and the forearm from there to the wrist.
JointPose poseFromElbow(const Eigen::Vector3d& elbow_G_m, const Eigen::Vector3d& wrist_G_m, double elbow_rad) {
  const Eigen::Vector3d humerus = elbow_G_m.normalized();
  JointPose pose;
  pose.elevation_rad = std::acos(std::clamp(-humerus.z(), -1.0, 1.0));
  pose.plane_rad = std::atan2(humerus.y(), humerus.x());
  pose.elbow_rad = elbow_rad;
  // γ: the hinge z_upperarm = Rx(γ)'s image of z, −sin γ·y0 + cos γ·z0 with (y0, z0) the
  // untwisted pose's y and z axes (arm_motion.hpp's q = swing ⊗ q_hanging ⊗ Rx(γ)).
  const Eigen::Vector3d hinge = humerus.cross(wrist_G_m - elbow_G_m);
  if (hinge.norm() < 1e-9) return pose;  // a straight arm: any twist, none taken
  const Eigen::Quaterniond untwisted = shoulderRotation(pose);
  const Eigen::Vector3d z = hinge.normalized();
  pose.axial_rad = std::atan2(-z.dot(untwisted * Eigen::Vector3d::UnitY()), z.dot(untwisted * Eigen::Vector3d::UnitZ()));
  return pose;
}

}  // namespace

void JointLimits::validate() const {
  requireFiniteIn("JointLimits", "elevation_max_rad", elevation_max_rad, 0.0, kElevationMaxRad, "rad", true);
  requireFiniteIn("JointLimits", "axial_max_rad", axial_max_rad, 0.0, kAxialMaxRad, "rad");
  requireFiniteIn("JointLimits", "elbow_max_rad", elbow_max_rad, kElbowMinRad, kElbowMaxRad, "rad");
  requireFiniteIn("JointLimits", "elbow_min_rad", elbow_min_rad, kElbowMinRad, elbow_max_rad, "rad");
}

JointPose JointLimits::clamp(const JointPose& pose) const {
  JointPose out = pose;
  out.elevation_rad = std::clamp(pose.elevation_rad, 0.0, elevation_max_rad);
  out.axial_rad = std::clamp(pose.axial_rad, -axial_max_rad, axial_max_rad);
  out.elbow_rad = std::clamp(pose.elbow_rad, elbow_min_rad, elbow_max_rad);
  return out;
}

Eigen::Vector3d wristOf(const JointPose& pose, const ArmGeometry& geometry) {
  return armPose(shoulderRotation(pose), pose.elbow_rad, geometry).wrist_world_m;
}

WristPoseSolution poseForWrist(const Eigen::Vector3d& wrist_G_m, const ArmGeometry& geometry, const JointLimits& limits) {
  geometry.validate();
  limits.validate();
  if (geometry.side != ArmSide::kRight) {
    throw std::invalid_argument("ArmGeometry.side = left, expected right: the simulator's arm is a right arm");
  }
  const double lu = geometry.upper_arm_length_m, lf = geometry.forearm_length_m;
  const double d_m = wrist_G_m.norm();
  const Eigen::Vector3d axis = d_m > 1e-9 ? Eigen::Vector3d(wrist_G_m / d_m) : Eigen::Vector3d(0.0, 0.0, -1.0);
  const double needed_rad = std::acos(std::clamp((d_m * d_m - lu * lu - lf * lf) / (2.0 * lu * lf), -1.0, 1.0));
  const double elbow_rad = std::clamp(needed_rad, limits.elbow_min_rad, limits.elbow_max_rad);
  const double reach_m = std::sqrt(lu * lu + lf * lf + 2.0 * lu * lf * std::cos(elbow_rad));
  const Eigen::Vector3d aim_G_m = reach_m * axis;
  // Angle at the shoulder between the humerus and the shoulder–wrist axis.
  const double alpha_rad = std::acos(std::clamp((lu * lu + reach_m * reach_m - lf * lf) / (2.0 * lu * reach_m), -1.0, 1.0));
  // ψ = 0 points the elbow down: the part of −z normal to the axis (or forward, reaching
  // straight up or down).
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() - axis * (-axis.z());
  if (down.norm() < 1e-6) down = Eigen::Vector3d::UnitY() - axis * axis.y();
  down.normalize();
  const Eigen::Vector3d side = axis.cross(down);

  JointPose best;
  double best_violation_rad = std::numeric_limits<double>::infinity();
  double best_cost_rad = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSwivelSteps; ++k) {
    const double psi_rad = 2.0 * kPi * (k < kSwivelSteps / 2 ? k : k - kSwivelSteps) / kSwivelSteps;
    const Eigen::Vector3d elbow_G_m =
        lu * (std::cos(alpha_rad) * axis + std::sin(alpha_rad) * (std::cos(psi_rad) * down + std::sin(psi_rad) * side));
    const JointPose pose = poseFromElbow(elbow_G_m, aim_G_m, elbow_rad);
    const double violation_rad = std::max(0.0, pose.elevation_rad - limits.elevation_max_rad) +
                                 std::max(0.0, std::abs(pose.axial_rad) - limits.axial_max_rad);
    const double cost_rad = std::abs(psi_rad) + std::abs(pose.axial_rad);
    if (violation_rad < best_violation_rad || (violation_rad == best_violation_rad && cost_rad < best_cost_rad)) {
      best = pose;
      best_violation_rad = violation_rad;
      best_cost_rad = cost_rad;
    }
  }
  WristPoseSolution solution;
  solution.pose = limits.clamp(best);
  solution.reached = best_violation_rad == 0.0 && elbow_rad == needed_rad && std::abs(d_m - reach_m) < 1e-9;
  return solution;
}

}  // namespace armtracker::sim
