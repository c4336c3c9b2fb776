#pragma once
// A recording of the arm tracker: per sample the IMU's readings, the elbow's (potentiometer
// counts or a measured angle), what really happened where it is known (the simulator), and the
// yaw resets asked for. What trackRecording (arm_tracking.hpp) tracks and the simulator makes;
// its file format is io/arm_recording.hpp.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker {

struct ArmTruth {
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();
  double elbow_rad = 0.0;
  Eigen::Vector3d elbow_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();
};

struct ArmRecording {
  std::vector<ImuSample> samples;
  std::vector<int> pot_raw;          // one per sample, or empty
  std::vector<double> elbow_rad;     // measured flexion, one per sample, or empty
  std::vector<ArmTruth> truth;       // one per sample, or empty (all truth columns or none)
  // Times of the yaw resets, s on the t column's clock, in file order; empty = none.
  std::vector<double> yaw_reset_t_s;
};

// The samples at which the recording's yaw resets apply, ascending, each once: for each time,
// the first sample with t ≥ it; a time after the last sample applies to none.
std::vector<std::size_t> yawResetSamples(const ArmRecording& recording);

}  // namespace armtracker
