#pragma once
// Whole-arm tracking from a recording: orientation filter + elbow angle + kinematics
// (eqs. (5)–(8)) per sample (the tracker itself: arm_tracker.hpp), and what it is told.
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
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

// The sample with params' sensor corrections applied (the same sample when none is set).
ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params);

// Throws std::invalid_argument if the recording has neither elbow_deg nor pot_raw, and
// NoTPoseError when, with kTPose, no window of tpose_alignment_s is a still T-pose. The
// recording's yaw resets (yawResetSamples) re-align G's heading from their sample on
// (OutputFrame::resetHeading); one before the sample that fixes G does nothing, as live.
ArmTrack trackRecording(const ArmRecording& recording, const ArmTrackingParams& params);

}  // namespace armtracker
