#include "armtracker/tracking/arm_tracking.hpp"

#include <cmath>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/param_checks.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker {

void ArmTrackingParams::validate() const {
  geometry.validate();
  requireInRange("tpose_alignment_s", tpose_alignment_s, 0.0, 60.0);
  lever_arm.validate();
  if (!(pot.rad_per_count != 0.0) || !std::isfinite(pot.rad_per_count) || !std::isfinite(pot.offset_counts)) {
    throw std::invalid_argument("pot: the potentiometer calibration is not set (rad_per_count = 0)");
  }
}

namespace {

// The still T-pose's means: specific force and gyro (its bias), over the window.
struct TPoseMeans {
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
};

TPoseMeans tposeMeans(const std::vector<ImuSample>& samples, double window_s) {
  TPoseMeans means;
  std::size_t accel_count = 0, gyro_count = 0;
  const double t0 = samples.empty() ? 0.0 : samples.front().t_s;
  for (const ImuSample& s : samples) {
    if (s.t_s - t0 > window_s) break;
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

// q_arm_from_imu from the mean specific force of the still T-pose: the rotation that turns
// the measured "up" onto the arm frame's +z by the shortest arc (the tilt part of the
// mounting; its part about the vertical is not observable in one still pose).
Eigen::Quaterniond tiltAlignment(const TPoseMeans& means) {
  if (!(means.accel_mps2.norm() > 0.0)) return Eigen::Quaterniond::Identity();
  return so3::fromTwoVectors(means.accel_mps2.normalized(), Eigen::Vector3d::UnitZ());
}

}  // namespace

ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params) {
  ImuSample out = sample;
  if (params.gyro_bias_sensor_rad_s) out.gyro_sensor_rad_s -= *params.gyro_bias_sensor_rad_s;
  if (params.magnetometer) out.mag_sensor_ut = calibration::applyMagCalibration(*params.magnetometer, sample.mag_sensor_ut);
  return out;
}

ArmTrack trackRecording(const io::ArmRecording& recording, const ArmTrackingParams& params) {
  params.validate();
  const bool measured_angle = !recording.elbow_rad.empty();
  if (!measured_angle && recording.pot_raw.empty()) {
    throw std::invalid_argument("the recording has neither elbow_deg nor pot_raw: no elbow angle to track");
  }
  // The filter always works in ENU; G is defined here. With kTPose, G is the arm's frame in
  // the initial T-pose: q_G_from_arm(t) = M ⊗ q_tpose⁻¹ ⊗ q_enu_from_imu(t) ⊗ M⁻¹, where
  // q_tpose is the filter's estimate at the end of the T-pose window (converged, rather than
  // one raw sample) and M = q_arm_from_imu the tilt alignment. Samples of the window are
  // output once the window is over: it is the calibration phase.
  FilterConfig config = params.filters;
  config.setInitMode(InitMode::kAccMag);
  auto filter = makeFilter(params.filter_name, config);
  const bool tpose = params.init == InitMode::kTPose;
  const std::size_t n = recording.samples.size();
  std::vector<ImuSample> samples;
  samples.reserve(n);
  std::vector<Eigen::Quaterniond> q_enu_from_imu;
  q_enu_from_imu.reserve(n);
  Eigen::Quaterniond q_imu_tpose_from_enu = Eigen::Quaterniond::Identity();
  std::size_t tpose_end = 0;
  bool reference_set = !tpose;
  const double t0 = n > 0 ? recording.samples.front().t_s : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    samples.push_back(calibratedSample(recording.samples[i], params));
    filter->update(samples.back());
    q_enu_from_imu.push_back(filter->orientation());
    if (!reference_set && (recording.samples[i].t_s - t0 >= params.tpose_alignment_s || i + 1 == n)) {
      q_imu_tpose_from_enu = filter->orientation().conjugate();
      tpose_end = i + 1;
      reference_set = true;
    }
  }
  // The T-pose's means over the samples as the filter saw them (sensor corrections applied),
  // so the gyro mean is the bias the corrections left.
  const bool align = tpose && params.tpose_alignment_s > 0.0;
  const TPoseMeans means = align ? tposeMeans(samples, params.tpose_alignment_s) : TPoseMeans{};
  Eigen::Quaterniond m_arm_from_imu = align ? tiltAlignment(means) : Eigen::Quaterniond::Identity();
  ArmTrack track;
  if (align && params.lever_arm_alignment) {
    // The mounting's turn about the vertical, from the motion that followed (lever_arm.hpp).
    track.lever_arm = calibration::fitLeverArm(samples, q_enu_from_imu, tpose_end, means.gyro_rad_s,
                                               means.accel_mps2.norm(), m_arm_from_imu, params.geometry,
                                               params.lever_arm);
    if (track.lever_arm->valid) {
      m_arm_from_imu =
          Eigen::Quaterniond(Eigen::AngleAxisd(-track.lever_arm->yaw_applied_rad, Eigen::Vector3d::UnitZ())) *
          m_arm_from_imu;
    }
  }
  track.t_s.reserve(n);
  track.q_G_from_upperarm.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond q =
        (m_arm_from_imu * q_imu_tpose_from_enu * q_enu_from_imu[i] * m_arm_from_imu.conjugate()).normalized();
    const double elbow = measured_angle ? recording.elbow_rad[i]
                                        : calibration::elbowAngle_rad(params.pot, static_cast<double>(recording.pot_raw[i]));
    const ArmPose pose = armPose(q, elbow, params.geometry);
    track.t_s.push_back(recording.samples[i].t_s);
    track.q_G_from_upperarm.push_back(q);
    track.elbow_rad.push_back(elbow);
    track.elbow_G_m.push_back(pose.elbow_world_m);
    track.wrist_G_m.push_back(pose.wrist_world_m);
  }
  return track;
}

ArmErrors armErrors(const ArmTrack& track, const io::ArmRecording& recording) {
  if (recording.truth.size() != track.t_s.size()) {
    throw std::invalid_argument("armErrors: the recording has no truth for every sample");
  }
  ArmErrors e;
  double elbow_sq = 0.0, wrist_sq = 0.0, orientation_sq = 0.0, angle_sq = 0.0;
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    const io::ArmTruth& truth = recording.truth[i];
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
