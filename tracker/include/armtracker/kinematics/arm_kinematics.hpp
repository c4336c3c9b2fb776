#pragma once
// Elbow and wrist from the upper-arm orientation and the elbow angle: the paper's
// Section II.B, eqs. (5)–(8).
//
// Frames (paper, Fig. 1). G is the IMU frame during the initial T-pose; the shoulder is the
// origin; positions are in metres, in G (or whichever world frame q_world_from_upperarm
// maps into). The IMU frame, carried by the upper arm:
//   - z along the elbow hinge (the potentiometer's axis z_Θ is z_IMU at all times);
//   - right arm: x runs along the upper arm from the shoulder to the elbow, and elbow
//     flexion θ > 0 turns the forearm from +x toward +y, a rotation by +θ about z_IMU.
//   - left arm: the mirror image, with the IMU mounted the same way relative to the body,
//     so its +x points from the elbow back toward the shoulder. The upper arm then runs
//     along −x, and flexion turns the forearm from −x toward +y: a rotation by −θ about
//     z_IMU. (Chosen so that one IMU firmware and one T-pose initialisation serve both arms;
//     only the sign of the segment axis and of θ change.)
// The forearm frame is the IMU frame turned by the elbow: q_world_from_forearm equals
// q_world_from_upperarm at θ = 0, and the forearm runs along its +x (right) or −x (left).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armtracker {

enum class ArmSide { kRight, kLeft };

struct ArmGeometry {
  // l_u: shoulder joint centre to elbow joint centre, m. Default 0.30 (adult). (0, 1.5].
  double upper_arm_length_m = 0.30;
  // l_f: elbow joint centre to wrist joint centre, m. Default 0.25 (adult). (0, 1.5].
  double forearm_length_m = 0.25;
  // Which arm carries the IMU; decides the axis signs above. Default right.
  ArmSide side = ArmSide::kRight;

  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

struct ArmPose {
  Eigen::Quaterniond q_world_from_upperarm = Eigen::Quaterniond::Identity();  // q_u, unit
  Eigen::Quaterniond q_world_from_forearm = Eigen::Quaterniond::Identity();   // q_f, eq. (7)
  Eigen::Vector3d elbow_world_m = Eigen::Vector3d::Zero();                    // p_e, eq. (5)
  Eigen::Vector3d wrist_world_m = Eigen::Vector3d::Zero();                    // p_w, eq. (6)
};

// The arm's pose for upper-arm orientation q_u (normalised here, so that a filter's rounding
// drift cannot stretch the segments) and elbow flexion θ (rad; 0 = straight arm). The
// geometry must have passed validate() (checked once where it is set, not per sample).
// Non-finite inputs give a non-finite pose; no exceptions.
ArmPose armPose(const Eigen::Quaterniond& q_world_from_upperarm, double elbow_flexion_rad,
                const ArmGeometry& geometry);

}  // namespace armtracker
