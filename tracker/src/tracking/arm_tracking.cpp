#include "armtracker/tracking/arm_tracking.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/param_checks.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/tracking/arm_tracker.hpp"
#include "armtracker/tracking/output_frame.hpp"
#include "armtracker/tracking/track_progress.hpp"

namespace armtracker {

void ArmTrackingParams::validate() const {
  geometry.validate();
  requireInRange("tpose_alignment_s", tpose_alignment_s, 0.0, 60.0);
  tpose_check.validate();
  lever_arm.validate();
  if (!(pot.rad_per_count != 0.0) || !std::isfinite(pot.rad_per_count) || !std::isfinite(pot.offset_counts)) {
    throw std::invalid_argument("pot: the potentiometer calibration is not set (rad_per_count = 0)");
  }
}

ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params) {
  ImuSample out = sample;
  if (params.gyro_bias_sensor_rad_s) out.gyro_sensor_rad_s -= *params.gyro_bias_sensor_rad_s;
  if (params.magnetometer) out.mag_sensor_ut = calibration::applyMagCalibration(*params.magnetometer, sample.mag_sensor_ut);
  return out;
}

ArmTrack trackRecording(const ArmRecording& recording, const ArmTrackingParams& params) {
  return trackRecording(recording, params, {});
}

ArmTrack trackRecording(const ArmRecording& recording, const ArmTrackingParams& params,
                        const std::function<void(std::size_t samples_done)>& on_progress) {
  const bool measured_angle = !recording.elbow_rad.empty();
  if (!measured_angle && recording.pot_raw.empty()) {
    throw std::invalid_argument("the recording has neither elbow_deg nor pot_raw: no elbow angle to track");
  }
  // The live tracker over the samples: what a viewer connected from the first sample shows.
  ArmTracker tracker(params);
  const std::size_t n = recording.samples.size();
  const std::vector<std::size_t> resets = yawResetSamples(recording);
  auto next_reset = resets.begin();
  ArmTrack track;
  track.t_s.reserve(n);
  track.q_G_from_upperarm.reserve(n);
  std::vector<Eigen::Quaterniond> q_enu_from_imu;
  q_enu_from_imu.reserve(n);
  std::vector<std::optional<Eigen::Matrix3d>> covariance_enu_rad2;  // for hindsight's frame
  covariance_enu_rad2.reserve(n);
  track.attitude_uncertainty.reserve(n);
  bool reference_set = false;
  for (std::size_t i = 0; i < n; ++i) {
    ArmTrackerInput input;
    input.imu = recording.samples[i];
    if (measured_angle) {
      input.elbow_rad = recording.elbow_rad[i];
    } else {
      input.pot_counts = static_cast<double>(recording.pot_raw[i]);
    }
    input.yaw_reset = next_reset != resets.end() && *next_reset == i;
    if (input.yaw_reset) ++next_reset;
    const ArmTrackerOutput out = tracker.update(input);
    if (out.reference_set && !reference_set) {
      track.reference_index = i;
      reference_set = true;
    }
    if (out.yaw_reset) track.yaw_reset_indices.push_back(i);
    q_enu_from_imu.push_back(out.q_enu_from_imu);
    covariance_enu_rad2.push_back(out.attitude_uncertainty ? tracker.filter().attitudeCovariance() : std::nullopt);
    track.attitude_uncertainty.push_back(out.attitude_uncertainty);
    track.t_s.push_back(out.t_s);
    track.q_G_from_upperarm.push_back(out.q_G_from_upperarm);
    track.elbow_rad.push_back(out.elbow_rad);
    track.elbow_G_m.push_back(out.elbow_G_m);
    track.wrist_G_m.push_back(out.wrist_G_m);
    if (on_progress && ((i + 1) % kTrackProgressSamples == 0 || i + 1 == n)) on_progress(i + 1);
  }
  if (!reference_set && n > 0) throw NoTPoseError(tracker.noTPoseReason());
  track.lever_arm = tracker.leverArmFit();
  if (!params.hindsight) return track;

  // Hindsight: the lever-arm fit over the whole motion (live, it sharpens as the motion comes),
  // and G for the samples before it was fixed too (live, those show the T-pose). The frame is
  // rebuilt with the final mounting and the same resets at the same samples.
  const Eigen::Quaterniond m_arm_from_imu = track.lever_arm && track.lever_arm->valid
                                                ? leverArmMounting(*track.lever_arm, tracker.mountingTilt())
                                                : tracker.mountingTilt();
  OutputFrame frame;
  frame.setReference(tracker.qImuTposeFromEnu(), m_arm_from_imu);
  auto reset = track.yaw_reset_indices.begin();
  for (std::size_t i = 0; i < n; ++i) {
    if (reset != track.yaw_reset_indices.end() && *reset == i) {
      ++reset;
      frame.resetHeading(q_enu_from_imu[i]);
    }
    const Eigen::Quaterniond q = frame.upperArmInG(q_enu_from_imu[i]);
    const ArmPose pose = armPose(q, track.elbow_rad[i], params.geometry);
    track.q_G_from_upperarm[i] = q;
    // The samples before G was fixed keep none: they are mapped into a G not yet measured.
    if (covariance_enu_rad2[i]) {
      track.attitude_uncertainty[i] =
          attitudeUncertaintyInG(frame.q_G_from_enu(), *covariance_enu_rad2[i], *tracker.referenceCovarianceEnu());
    }
    track.elbow_G_m[i] = pose.elbow_world_m;
    track.wrist_G_m[i] = pose.wrist_world_m;
  }
  return track;
}

}  // namespace armtracker
