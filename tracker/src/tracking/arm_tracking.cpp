#include "armtracker/tracking/arm_tracking.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/param_checks.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/tracking/arm_tracker.hpp"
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

TPoseMeans tposeMeans(std::span<const ImuSample> window) {
  TPoseMeans means;
  std::size_t accel_count = 0, gyro_count = 0;
  for (const ImuSample& s : window) {
    if (s.accel_sensor_mps2.allFinite()) {
      means.accel_mps2 += s.accel_sensor_mps2;
      ++accel_count;
    }
    if (s.gyro_sensor_rad_s.allFinite()) {
      means.gyro_rad_s += s.gyro_sensor_rad_s;
      ++gyro_count;
    }
  }
  if (accel_count > 0) means.accel_mps2 /= static_cast<double>(accel_count);
  if (gyro_count > 0) means.gyro_rad_s /= static_cast<double>(gyro_count);
  return means;
}

Eigen::Quaterniond tiltAlignment(const TPoseMeans& means) {
  if (!(means.accel_mps2.norm() > 0.0)) return Eigen::Quaterniond::Identity();
  return so3::fromTwoVectors(means.accel_mps2.normalized(), Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d upperArmAxisSensor(const ArmGeometry& geometry) {
  return geometry.side == ArmSide::kLeft ? Eigen::Vector3d(-1.0, 0.0, 0.0) : Eigen::Vector3d(1.0, 0.0, 0.0);
}

TPoseWindowSearch::TPoseWindowSearch(double window_s, const Eigen::Vector3d& upper_arm_axis_sensor,
                                     const calibration::TPoseWindowParams& params)
    : window_s_(window_s), upper_arm_axis_sensor_(upper_arm_axis_sensor), params_(params) {
  params_.validate();
}

void TPoseWindowSearch::reset() {
  pending_.clear();
  window_samples_.clear();
  last_check_ = {};
  best_check_ = {};
}

namespace {

// How much a failed check tells a person: held still but not horizontal says the most (raise
// the arm), then moving; a window too short for the stillness test says nothing.
int checkRank(const calibration::TPoseWindowCheck& check) {
  switch (check.status) {
    case calibration::TPoseWindowStatus::kOk: return 4;
    case calibration::TPoseWindowStatus::kNotHorizontal: return 3;
    case calibration::TPoseWindowStatus::kMoving: return 2;
    case calibration::TPoseWindowStatus::kTooShort: return 1;
  }
  return 0;
}

}  // namespace

bool TPoseWindowSearch::push(const ImuSample& sample) {
  pending_.push_back(sample);
  const double t_s = sample.t_s;
  // The latest start that still leaves a full window: drop the front while the next sample
  // would do too.
  while (pending_.size() >= 2 && t_s - pending_[1].t_s >= window_s_) pending_.pop_front();
  if (!(t_s - pending_.front().t_s >= window_s_)) return false;
  window_samples_.clear();
  const double start_s = pending_.front().t_s;
  for (const ImuSample& s : pending_) {
    if (s.t_s - start_s > window_s_) break;
    window_samples_.push_back(s);
  }
  last_check_ = calibration::checkTPoseWindow(window(), upper_arm_axis_sensor_, params_);
  const int rank = checkRank(last_check_), best_rank = checkRank(best_check_);
  // Among still windows that are not horizontal, the one closest to horizontal.
  if (rank > best_rank ||
      (rank == best_rank && last_check_.status == calibration::TPoseWindowStatus::kNotHorizontal &&
       std::abs(last_check_.upper_arm_elevation_rad) < std::abs(best_check_.upper_arm_elevation_rad))) {
    best_check_ = last_check_;
  }
  return last_check_.status == calibration::TPoseWindowStatus::kOk;
}

ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params) {
  ImuSample out = sample;
  if (params.gyro_bias_sensor_rad_s) out.gyro_sensor_rad_s -= *params.gyro_bias_sensor_rad_s;
  if (params.magnetometer) out.mag_sensor_ut = calibration::applyMagCalibration(*params.magnetometer, sample.mag_sensor_ut);
  return out;
}

double headingAboutVertical_rad(const Eigen::Quaterniond& q) {
  if (q.w() == 0.0 && q.z() == 0.0) return 0.0;
  // q and −q are one rotation: the twist of −q is the same turn, so fold into (−π, π].
  const double heading_rad = 2.0 * std::atan2(q.z(), q.w());
  if (heading_rad > kPi) return heading_rad - 2.0 * kPi;
  if (heading_rad <= -kPi) return heading_rad + 2.0 * kPi;
  return heading_rad;
}

void OutputFrame::setReference(const Eigen::Quaterniond& q_imu_tpose_from_enu, const Eigen::Quaterniond& m_arm_from_imu) {
  q_imu_tpose_from_enu_ = q_imu_tpose_from_enu;
  m_arm_from_imu_ = m_arm_from_imu;
  q_G_from_G0_.setIdentity();
}

Eigen::Quaterniond OutputFrame::upperArmInG(const Eigen::Quaterniond& q_enu_from_imu) const {
  return (q_G_from_G0_ * m_arm_from_imu_ * q_imu_tpose_from_enu_ * q_enu_from_imu * m_arm_from_imu_.conjugate())
      .normalized();
}

void OutputFrame::resetHeading(const Eigen::Quaterniond& q_enu_from_imu) {
  // In G0 the arm's heading is h0; the reset's G is G0 turned by h0 about the vertical, so
  // Y = R_z(−h0) whatever earlier resets made it (a heading about z adds under R_z).
  const Eigen::Quaterniond q_G0_from_upperarm =
      (m_arm_from_imu_ * q_imu_tpose_from_enu_ * q_enu_from_imu * m_arm_from_imu_.conjugate()).normalized();
  // A twist too small to normalise (a half turn about a horizontal axis) has no heading.
  if (std::hypot(q_G0_from_upperarm.w(), q_G0_from_upperarm.z()) < 1e-9) return;
  q_G_from_G0_ = Eigen::AngleAxisd(-headingAboutVertical_rad(q_G0_from_upperarm), Eigen::Vector3d::UnitZ());
}

Eigen::Quaterniond leverArmMounting(const calibration::LeverArmFit& fit, const Eigen::Quaterniond& q_arm_from_imu_tilt) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-fit.yaw_applied_rad, Eigen::Vector3d::UnitZ())) * q_arm_from_imu_tilt;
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

ArmErrors armErrors(const ArmTrack& track, const ArmRecording& recording) {
  if (recording.truth.size() != track.t_s.size()) {
    throw std::invalid_argument("armErrors: the recording has no truth for every sample");
  }
  ArmErrors e;
  double elbow_sq = 0.0, wrist_sq = 0.0, orientation_sq = 0.0, angle_sq = 0.0;
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    const ArmTruth& truth = recording.truth[i];
    if (!truth.q_G_from_upperarm.coeffs().allFinite()) continue;
    elbow_sq += (track.elbow_G_m[i] - truth.elbow_G_m).squaredNorm();
    wrist_sq += (track.wrist_G_m[i] - truth.wrist_G_m).squaredNorm();
    const double orientation_deg = so3::angleBetween(track.q_G_from_upperarm[i], truth.q_G_from_upperarm) * kDegPerRad;
    orientation_sq += orientation_deg * orientation_deg;
    const double angle_deg = (track.elbow_rad[i] - truth.elbow_rad) * kDegPerRad;
    angle_sq += angle_deg * angle_deg;
    ++e.samples;
  }
  if (e.samples > 0) {
    const double n = static_cast<double>(e.samples);
    e.elbow_rmse_m = std::sqrt(elbow_sq / n);
    e.wrist_rmse_m = std::sqrt(wrist_sq / n);
    e.orientation_rmse_deg = std::sqrt(orientation_sq / n);
    e.elbow_angle_rmse_deg = std::sqrt(angle_sq / n);
  }
  return e;
}

}  // namespace armtracker
