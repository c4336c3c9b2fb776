#pragma once
// Whole-arm tracking from a recording: orientation filter + elbow angle + kinematics
// (eqs. (5)–(8)) per sample, and the errors against a recording's truth.
#include <Eigen/Geometry>
#include <cstddef>
#include <deque>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/calibration/lever_arm.hpp"
#include "armtracker/calibration/magnetometer.hpp"
#include "armtracker/calibration/potentiometer.hpp"
#include "armtracker/calibration/tpose.hpp"
#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/tracking/arm_recording.hpp"
#include "armtracker/tracking/attitude_uncertainty.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker {

struct ArmTrackingParams {
  ArmGeometry geometry{};
  // kTPose: the paper's frame G (the arm's frame in the initial T-pose); kAccMag: ENU.
  InitMode init = InitMode::kTPose;
  std::string filter_name = "robust";
  FilterConfig filters{};
  // Potentiometer counts → elbow flexion, used when the recording has no elbow_deg. The
  // default is the two-point calibration of the simulated potentiometer's nominal part
  // (300 counts extended, 391 counts/rad).
  calibration::PotentiometerCalibration pot{300.0, 1.0 / 391.0};
  // With kTPose: the length of the still T-pose window, s; the first window of this length
  // that passes tpose_check defines G (a run that starts with motion waits for it). Its mean
  // gravity direction gives the IMU's tilt on the arm (a strap never sits exactly along the
  // bone), which is removed so that G is level with z up, as the paper's Fig. 1 draws it; 0
  // leaves the IMU frame at the first sample as G, unchecked. Default 2 (long enough for the
  // stillness test and a mean tilt to 0.01°; short enough that a live run joined a second into
  // a 3 s T-pose still finds one), range [0, 60].
  double tpose_alignment_s = 2.0;
  // With kTPose and tpose_alignment_s > 0: what makes a window a still T-pose (tpose.hpp).
  calibration::TPoseWindowParams tpose_check{};
  // With the T-pose alignment: also turn G about its vertical so that x runs along the bone
  // as the accelerometer's lever arm shows it over the motion so far (lever_arm.hpp, fitted
  // online), by as much as the fit's confidence allows. false keeps the tilt alignment alone.
  bool lever_arm_alignment = true;
  calibration::LeverArmParams lever_arm{};
  // trackRecording only: after the live tracker's pass (tracking/arm_tracker.hpp), what only
  // hindsight can do: apply the lever-arm fit over the whole recording to every sample, and
  // map the samples before G was fixed into it. false gives exactly what the live tracker
  // gave on the same samples.
  bool hindsight = true;
  // Sensor corrections the calibration wizard measured (calibration/profile.hpp), applied to
  // every sample before the filter: the gyro bias (rad/s, sensor frame) is subtracted, the
  // magnetometer's hard and soft iron removed. Unset (default): the readings go in as they are.
  std::optional<Eigen::Vector3d> gyro_bias_sensor_rad_s;
  std::optional<calibration::MagCalibration> magnetometer;
  void validate() const;
};

struct ArmTrack {
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> q_G_from_upperarm;
  std::vector<double> elbow_rad;
  std::vector<Eigen::Vector3d> elbow_G_m;
  std::vector<Eigen::Vector3d> wrist_G_m;
  // The lever-arm fit, when the alignment asked for one.
  std::optional<calibration::LeverArmFit> lever_arm;
  // The sample at which G was fixed (the end of the T-pose window; 0 with kAccMag): the
  // samples before it are the T-pose and whatever preceded it, not part of an exercise.
  std::size_t reference_index = 0;
  // The samples at which a yaw reset re-aligned G's heading (each at or after reference_index).
  std::vector<std::size_t> yaw_reset_indices;
  // Per sample, how uncertain q_G_from_upperarm is (tracking/attitude_uncertainty.hpp): unset
  // before G was fixed (reference_index) and for a filter that keeps no covariance; the vector
  // is empty for a track made elsewhere (from the live states).
  std::vector<std::optional<AttitudeUncertainty>> attitude_uncertainty;
};

// A recording with no still T-pose window anywhere (trackRecording with kTPose). what()
// gives the reason for a person, without the file's name (the caller adds it).
class NoTPoseError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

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

// The mounting alignment with a valid lever-arm fit's turn: R_z(−yaw_applied) ⊗ q_tilt.
Eigen::Quaterniond leverArmMounting(const calibration::LeverArmFit& fit, const Eigen::Quaterniond& q_arm_from_imu_tilt);

// The upper arm's long axis (shoulder to elbow) in the sensor frame: +x on a right arm, −x
// on a left one (arm_kinematics.hpp).
Eigen::Vector3d upperArmAxisSensor(const ArmGeometry& geometry);

// The sample with params' sensor corrections applied (the same sample when none is set).
ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params);

// The heading of q_G_from_x: its turn about G's vertical z, rad in (−π, π], from the
// decomposition q = R_z(heading) ⊗ q_swing with q_swing about a horizontal axis (the twist
// about z: heading = 2·atan2(q_z, q_w)). The T-pose reference has heading 0. Undefined for a
// half turn about a horizontal axis (q_w = q_z = 0): 0 there.
double headingAboutVertical_rad(const Eigen::Quaterniond& q);

// The frame G the outputs are in, and how the filter's estimate is mapped into it; the batch
// (trackRecording) and the live tracker (pipeline/live_arm_tracker.hpp) both map through it, so
// they honour the T-pose reference and the yaw resets identically:
//   q_G_from_upperarm(t) = Y ⊗ M ⊗ q_tpose⁻¹ ⊗ q_enu_from_imu(t) ⊗ M⁻¹
// with q_tpose the filter's estimate at the end of the T-pose window, M = q_arm_from_imu the
// mounting alignment (tilt, and the lever-arm fit's turn in a batch) and Y = q_G_from_G0 the
// turn about the vertical that the last yaw reset made (identity before any).
//
// A yaw reset says "the arm is in the T-pose now" (docs/tracking.md, "Yaw reset"): Y is chosen
// so that the heading of q_G_from_upperarm at that sample is the T-pose's, 0. It turns G about
// its vertical only: every output's tilt (q⁻¹ ⊗ z, the gravity direction in the arm), the elbow
// angle, the filter's state and the calibration are unchanged, and positions turn with G.
class OutputFrame {
 public:
  // G0: the T-pose reference and the mounting alignment; clears any yaw reset.
  void setReference(const Eigen::Quaterniond& q_imu_tpose_from_enu, const Eigen::Quaterniond& m_arm_from_imu);
  // A better mounting alignment (the lever-arm fit sharpened): the T-pose reference and the
  // yaw resets' turn are kept.
  void setMounting(const Eigen::Quaterniond& m_arm_from_imu) { m_arm_from_imu_ = m_arm_from_imu; }
  Eigen::Quaterniond upperArmInG(const Eigen::Quaterniond& q_enu_from_imu) const;
  // The yaw reset at a sample whose estimate is q_enu_from_imu: afterwards
  // headingAboutVertical_rad(upperArmInG(q_enu_from_imu)) = 0. Where that heading is undefined
  // (the arm turned upside down: no T-pose) G is left as it is.
  void resetHeading(const Eigen::Quaterniond& q_enu_from_imu);
  const Eigen::Quaterniond& q_G_from_G0() const { return q_G_from_G0_; }
  // Y ⊗ M ⊗ q_tpose⁻¹: what turns the filter's ENU into G (its covariance too:
  // tracking/attitude_uncertainty.hpp).
  Eigen::Quaterniond q_G_from_enu() const { return (q_G_from_G0_ * m_arm_from_imu_ * q_imu_tpose_from_enu_).normalized(); }

 private:
  Eigen::Quaterniond q_imu_tpose_from_enu_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond m_arm_from_imu_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_G_from_G0_ = Eigen::Quaterniond::Identity();
};

// Throws std::invalid_argument if the recording has neither elbow_deg nor pot_raw, and
// NoTPoseError when, with kTPose, no window of tpose_alignment_s is a still T-pose. The
// recording's yaw resets (yawResetSamples) re-align G's heading from their sample on
// (OutputFrame::resetHeading); one before the sample that fixes G does nothing, as live.
ArmTrack trackRecording(const ArmRecording& recording, const ArmTrackingParams& params);

struct ArmErrors {
  double elbow_rmse_m = 0.0;
  double wrist_rmse_m = 0.0;
  double orientation_rmse_deg = 0.0;  // geodesic angle of the upper-arm orientation
  double elbow_angle_rmse_deg = 0.0;
  std::size_t samples = 0;
};

// Over every sample with truth. Throws std::invalid_argument if the recording has no truth.
ArmErrors armErrors(const ArmTrack& track, const ArmRecording& recording);

}  // namespace armtracker
