#pragma once
// Finding the still T-pose that fixes G: the sliding window search, the window's means and the
// tilt alignment they give (docs/tracking.md, "The T-pose").
#include <Eigen/Geometry>
#include <deque>
#include <span>
#include <vector>

#include "armtracker/calibration/tpose.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker {

// The sliding search for the T-pose window, one sample at a time; trackRecording and the live
// tracker (pipeline/live_arm_tracker.hpp) share it, so both pick the same window. The window
// ending at sample i starts at the latest sample s with t_i − t_s ≥ window_s, and holds the
// samples from s with t − t_s ≤ window_s (with a still start: samples 0..i, i the first at
// window_s, as before the check existed). It is accepted when checkTPoseWindow passes.
class TPoseWindowSearch {
 public:
  TPoseWindowSearch(double window_s, const Eigen::Vector3d& upper_arm_axis_sensor,
                    const calibration::TPoseWindowParams& params);
  // Adds the next sample (as the filter sees it). True when the window ending at it is a still
  // T-pose; then window() is that window.
  bool push(const ImuSample& sample);
  void reset();
  // The last full window's check (status kTooShort while the first window is still filling).
  const calibration::TPoseWindowCheck& lastCheck() const { return last_check_; }
  // The most telling check of all full windows so far, for the error when none passes: a still
  // window's (the arm was held but not horizontal) before a moving one's.
  const calibration::TPoseWindowCheck& bestCheck() const { return best_check_; }
  std::span<const ImuSample> window() const { return {window_samples_.data(), window_samples_.size()}; }

 private:
  double window_s_;
  Eigen::Vector3d upper_arm_axis_sensor_;
  calibration::TPoseWindowParams params_;
  std::deque<ImuSample> pending_;
  std::vector<ImuSample> window_samples_;
  calibration::TPoseWindowCheck last_check_{};
  calibration::TPoseWindowCheck best_check_{};
};

// The T-pose window's means over its samples with finite readings: specific force (its
// direction is the tilt alignment's "up") and gyro (the bias the sensor corrections left).
struct TPoseMeans {
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
};
TPoseMeans tposeMeans(std::span<const ImuSample> window);

// q_arm_from_imu from the T-pose's mean specific force: the rotation that turns the measured
// "up" onto the arm frame's +z by the shortest arc (the tilt part of the mounting; its part
// about the vertical is not observable in one still pose). Identity for a zero mean.
Eigen::Quaterniond tiltAlignment(const TPoseMeans& means);

// The upper arm's long axis (shoulder to elbow) in the sensor frame: +x on a right arm, −x
// on a left one (arm_kinematics.hpp).
Eigen::Vector3d upperArmAxisSensor(const ArmGeometry& geometry);

}  // namespace armtracker
