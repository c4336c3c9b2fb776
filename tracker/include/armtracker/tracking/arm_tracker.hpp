#pragma once
// Whole-arm tracking one sample at a time: the one tracking path. The live pipeline
// (pipeline/live_arm_tracker.hpp) runs it on the samples as they come, and trackRecording
// (arm_tracking.hpp) runs it over a recording, then adds what only hindsight can do.
//
// Per sample: the sensor corrections, the orientation filter (in ENU), the search for the
// first still T-pose window (TPoseWindowSearch), which fixes G with its tilt alignment; after
// that the online lever-arm fit (calibration/lever_arm.hpp), which turns the mounting about
// the vertical as far as its confidence allows, refreshed every kLeverArmRefresh_s; the yaw
// resets (OutputFrame); the elbow angle and the kinematics (eqs. (5)–(8)). Until G is fixed
// the output is the T-pose itself (the arm is held still in it) and says what the last
// window lacked.
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "armtracker/calibration/lever_arm.hpp"
#include "armtracker/calibration/tpose.hpp"
#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/sensors/imu_sample.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/output_frame.hpp"
#include "armtracker/tracking/tpose_window_search.hpp"

namespace armtracker {

// One sample as the tracker takes it: the IMU's readings and the elbow's, and whether a yaw
// reset was asked for at it.
struct ArmTrackerInput {
  ImuSample imu;
  std::optional<double> pot_counts;  // elbow potentiometer, ADC counts
  std::optional<double> elbow_rad;   // a measured elbow angle (takes precedence)
  bool yaw_reset = false;
};

struct ArmTrackerOutput {
  double t_s = 0.0;
  bool reference_set = false;  // G is fixed: the pose below is in it
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_enu_from_imu = Eigen::Quaterniond::Identity();  // the filter's estimate
  double elbow_rad = 0.0;
  Eigen::Vector3d elbow_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();
  // Before G is fixed: the last T-pose window's check (kTooShort while it fills).
  calibration::TPoseWindowCheck tpose_check{};
  std::uint64_t yaw_resets = 0;  // resets applied since the last reset()
  bool yaw_reset = false;        // this sample was one
  double last_yaw_reset_t_s = std::numeric_limits<double>::quiet_NaN();
  // How uncertain q_G_from_upperarm is, G's own uncertainty included
  // (tracking/attitude_uncertainty.hpp); empty before G is fixed and for a filter that keeps
  // no covariance (OrientationFilter::attitudeCovariance).
  std::optional<AttitudeUncertainty> attitude_uncertainty;
};

class ArmTracker {
 public:
  // How often the online lever-arm fit is solved and applied, s of sample time.
  static constexpr double kLeverArmRefresh_s = 0.25;

  // Validates params (throws std::invalid_argument naming the field).
  explicit ArmTracker(const ArmTrackingParams& params);
  // A sample with neither pot_counts nor elbow_rad keeps the previous elbow angle. A yaw reset
  // before G is fixed does nothing: the T-pose about to be measured defines the heading anyway.
  ArmTrackerOutput update(const ArmTrackerInput& input);
  void reset();  // a new run: new filter state, new T-pose window, no lever-arm fit

  // Why no window has been a still T-pose so far, for a person (NoTPoseError's text).
  std::string noTPoseReason() const;
  // The filter's estimate at the end of the T-pose window, inverted, and the mounting's tilt
  // alignment (identity without a window), once G is fixed.
  const Eigen::Quaterniond& qImuTposeFromEnu() const { return q_imu_tpose_from_enu_; }
  const Eigen::Quaterniond& mountingTilt() const { return m_tilt_arm_from_imu_; }
  // The filter's attitude covariance in ENU (rad²) at the estimate G was fixed from: zero where
  // G is ENU itself (kAccMag), empty before G is fixed or for a filter that keeps none.
  const std::optional<Eigen::Matrix3d>& referenceCovarianceEnu() const { return reference_covariance_enu_rad2_; }
  // The lever-arm fit over the motion so far (empty until G is fixed, or with the alignment off).
  std::optional<calibration::LeverArmFit> leverArmFit() const;

  // The filter, for live tuning (pipeline/live_arm_tracker.hpp) and its diagnostics.
  const OrientationFilter& filter() const { return *filter_; }
  void replaceFilter(std::unique_ptr<OrientationFilter> filter) { filter_ = std::move(filter); }

 private:
  void fixReference(const Eigen::Quaterniond& q_enu_from_imu);
  void feedLeverArm(const ImuSample& calibrated, const Eigen::Quaterniond& q_enu_from_imu);

  ArmTrackingParams params_;
  std::unique_ptr<OrientationFilter> filter_;
  std::optional<TPoseWindowSearch> search_;  // with kTPose and tpose_alignment_s > 0
  bool reference_set_ = false;
  Eigen::Quaterniond q_imu_tpose_from_enu_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond m_tilt_arm_from_imu_ = Eigen::Quaterniond::Identity();
  std::optional<Eigen::Matrix3d> reference_covariance_enu_rad2_;
  OutputFrame frame_;
  std::optional<calibration::LeverArmEstimator> lever_arm_;
  std::optional<ImuSample> previous_;  // the lever-arm fit's interval starts at it
  Eigen::Quaterniond previous_q_enu_from_imu_ = Eigen::Quaterniond::Identity();
  double next_lever_arm_t_s_ = 0.0;
  std::uint64_t yaw_resets_ = 0;
  double last_yaw_reset_t_s_ = std::numeric_limits<double>::quiet_NaN();
  double elbow_rad_ = 0.0;
};

}  // namespace armtracker
