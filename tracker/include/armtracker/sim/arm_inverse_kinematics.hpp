#pragma once
// Inverse kinematics of the simulated right arm: the joint pose (sim/arm_motion.hpp's φ, β, γ,
// θ) that puts the wrist at a point of G, inverting the forward eqs. (5)–(6) of
// kinematics/arm_kinematics.hpp, within joint limits. A simulated patient aims its reaches and
// traces its paths with it (sim/patient.hpp).
//
// The elbow angle follows from the shoulder–wrist distance d alone (law of cosines,
// d² = l_u² + l_f² + 2 l_u l_f cos θ); the elbow then lies on a circle about the
// shoulder–wrist axis (the swivel angle ψ, Tolani, Goswami & Badler 2000), and γ turns the
// hinge (z of the upper arm) normal to the plane of humerus and forearm. Of the swivel angles,
// sampled every 5°, the one within the limits is taken that keeps the elbow lowest (ψ = 0:
// the elbow straight below the shoulder–wrist axis, as people reach) with the least twist.
// A point beyond what the limited elbow allows is aimed at as far as it allows, along the
// same direction; where no swivel angle respects the shoulder limits, the least-violating
// pose is clamped to them. Either way `reached` is false and the wrist stops short.
#include <Eigen/Core>

#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"

namespace armtracker::sim {

// Joint ranges of a simulated arm, rad. The defaults are the simulator's limits
// (arm_motion.hpp): elevation [0, π], axial rotation ±π/2, elbow [0, 150°].
struct JointLimits {
  double elevation_max_rad = kElevationMaxRad;  // β ≤ this; (0, π]
  double axial_max_rad = kAxialMaxRad;          // |γ| ≤ this; [0, π/2]
  double elbow_min_rad = kElbowMinRad;          // θ ≥ this; [0, elbow_max_rad]
  double elbow_max_rad = kElbowMaxRad;          // θ ≤ this; [elbow_min_rad, 150°]
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
  // The pose with each coordinate moved into its range (the swing radially, keeping φ).
  JointPose clamp(const JointPose& pose) const;
};

// The wrist of a pose in G, m (eqs. 5–6 through armPose; a right arm).
Eigen::Vector3d wristOf(const JointPose& pose, const ArmGeometry& geometry);

struct WristPoseSolution {
  JointPose pose;        // within the limits
  bool reached = false;  // the pose's wrist is the target (to rounding)
};

// The pose for a wrist at wrist_G_m (header). Throws std::invalid_argument for a left arm
// (the simulator's arm is a right arm) or bad limits or geometry.
WristPoseSolution poseForWrist(const Eigen::Vector3d& wrist_G_m, const ArmGeometry& geometry,
                               const JointLimits& limits = JointLimits{});

}  // namespace armtracker::sim
