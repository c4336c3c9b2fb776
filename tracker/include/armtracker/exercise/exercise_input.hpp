#pragma once
// What every exercise reads per sample: the tracked arm in the paper's frame G
// (arm_kinematics.hpp, body_model.hpp), as the live pipeline publishes it (pipeline::ArmState,
// fed in by pipeline/shared_exercise_session.hpp) and trackRecording returns it (ArmTrack).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armtracker::exercise {

struct ExerciseInput {
  double t_s = 0.0;  // sample time, s; non-decreasing from one update to the next
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();  // unit
  double elbow_rad = 0.0;                                                 // θ, 0 = straight arm
  Eigen::Vector3d elbow_G_m = Eigen::Vector3d::Zero();                    // eq. (5)
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();                    // eq. (6)
};

// Difficulty levels are 1 (easiest) .. 3. Throws std::invalid_argument naming `what` and
// the value unless level is one of them.
void checkLevel(const char* what, int level);

}  // namespace armtracker::exercise
