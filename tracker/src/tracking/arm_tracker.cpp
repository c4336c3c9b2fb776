#include "armtracker/tracking/arm_tracker.hpp"

#include <cmath>
#include <cstdio>

#include "armtracker/calibration/potentiometer.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/filter/filter_factory.hpp"

namespace armtracker {

namespace {

std::unique_ptr<OrientationFilter> makeTrackingFilter(const ArmTrackingParams& params) {
  // The filter always works in ENU; G is defined by the T-pose reference.
  FilterConfig config = params.filters;
  config.setForTracking();
  return makeFilter(params.filter_name, config);
}

}  // namespace

ArmTracker::ArmTracker(const ArmTrackingParams& params) : params_(params) {
  params_.validate();
  filter_ = makeTrackingFilter(params_);
  if (params_.init == InitMode::kTPose && params_.tpose_alignment_s > 0.0) {
    search_.emplace(params_.tpose_alignment_s, upperArmAxisSensor(params_.geometry), params_.tpose_check);
  }
  reset();
}

void ArmTracker::reset() {
  filter_->reset();
  if (search_) search_->reset();
  reference_set_ = params_.init != InitMode::kTPose;
  // ENU is absolute: as a frame it has no error of its own.
  reference_covariance_enu_rad2_.reset();
  if (reference_set_) reference_covariance_enu_rad2_ = Eigen::Matrix3d::Zero();
  q_imu_tpose_from_enu_.setIdentity();
  m_tilt_arm_from_imu_.setIdentity();
  frame_ = OutputFrame{};
  lever_arm_.reset();
  previous_.reset();
  next_lever_arm_t_s_ = 0.0;
  yaw_resets_ = 0;
  last_yaw_reset_t_s_ = std::numeric_limits<double>::quiet_NaN();
  elbow_rad_ = 0.0;
}

void ArmTracker::fixReference(const Eigen::Quaterniond& q_enu_from_imu) {
  // G is the arm's frame at the end of the window: q_tpose is the filter's estimate there
  // (converged, rather than one raw sample), M the tilt from the window's mean specific force.
  q_imu_tpose_from_enu_ = q_enu_from_imu.conjugate();
  reference_covariance_enu_rad2_ = filter_->attitudeCovariance();
  if (search_) {
    const TPoseMeans means = tposeMeans(search_->window());
    m_tilt_arm_from_imu_ = tiltAlignment(means);
    if (params_.lever_arm_alignment) {
      // The gyro mean is the bias the sensor corrections left; |f| the gravity the IMU reads.
      lever_arm_.emplace(means.gyro_rad_s, means.accel_mps2.norm(), m_tilt_arm_from_imu_, params_.geometry,
                         params_.lever_arm);
    }
  }
  frame_.setReference(q_imu_tpose_from_enu_, m_tilt_arm_from_imu_);
  reference_set_ = true;
}

void ArmTracker::feedLeverArm(const ImuSample& calibrated, const Eigen::Quaterniond& q_enu_from_imu) {
  // Its intervals run from the first sample after the window.
  if (previous_) lever_arm_->add(*previous_, previous_q_enu_from_imu_, calibrated);
  previous_ = calibrated;
  previous_q_enu_from_imu_ = q_enu_from_imu;
  if (calibrated.t_s < next_lever_arm_t_s_) return;
  next_lever_arm_t_s_ = calibrated.t_s + kLeverArmRefresh_s;
  const calibration::LeverArmFit fit = lever_arm_->fit();
  if (!fit.valid) return;
  frame_.setMounting(leverArmMounting(fit, m_tilt_arm_from_imu_));
}

std::optional<calibration::LeverArmFit> ArmTracker::leverArmFit() const {
  if (!lever_arm_) return std::nullopt;
  return lever_arm_->fit();
}

ArmTrackerOutput ArmTracker::update(const ArmTrackerInput& input) {
  const ImuSample calibrated = calibratedSample(input.imu, params_);
  filter_->update(calibrated);
  ArmTrackerOutput out;
  out.t_s = input.imu.t_s;
  out.q_enu_from_imu = filter_->orientation();
  if (!reference_set_ && (!search_ || search_->push(calibrated))) {
    fixReference(out.q_enu_from_imu);
  } else if (lever_arm_) {
    feedLeverArm(calibrated, out.q_enu_from_imu);  // the motion after the window
  }
  out.yaw_reset = input.yaw_reset && reference_set_;
  if (out.yaw_reset) {
    frame_.resetHeading(out.q_enu_from_imu);
    ++yaw_resets_;
    last_yaw_reset_t_s_ = out.t_s;
  }
  out.yaw_resets = yaw_resets_;
  out.last_yaw_reset_t_s = last_yaw_reset_t_s_;
  if (input.elbow_rad) {
    elbow_rad_ = *input.elbow_rad;
  } else if (input.pot_counts) {
    elbow_rad_ = calibration::elbowAngle_rad(params_.pot, *input.pot_counts);
  }
  out.elbow_rad = elbow_rad_;
  out.reference_set = reference_set_;
  if (reference_set_) {
    out.q_G_from_upperarm = frame_.upperArmInG(out.q_enu_from_imu);
    const std::optional<Eigen::Matrix3d> covariance_enu_rad2 = filter_->attitudeCovariance();
    if (covariance_enu_rad2 && reference_covariance_enu_rad2_) {
      out.attitude_uncertainty =
          attitudeUncertaintyInG(frame_.q_G_from_enu(), *covariance_enu_rad2, *reference_covariance_enu_rad2_);
    }
  } else {
    out.tpose_check = search_->lastCheck();
  }
  const ArmPose pose = armPose(out.q_G_from_upperarm, elbow_rad_, params_.geometry);
  out.elbow_G_m = pose.elbow_world_m;
  out.wrist_G_m = pose.wrist_world_m;
  return out;
}

std::string ArmTracker::noTPoseReason() const {
  char text[512];
  const double window_s = params_.tpose_alignment_s;
  const double tilt_deg = params_.tpose_check.max_arm_tilt_rad * kDegPerRad;
  const calibration::TPoseWindowCheck best = search_ ? search_->bestCheck() : calibration::TPoseWindowCheck{};
  const double elevation_deg = best.upper_arm_elevation_rad * kDegPerRad;
  std::string detail;
  switch (best.status) {
    case calibration::TPoseWindowStatus::kNotHorizontal:
      std::snprintf(text, sizeof text, "the arm was held still, but at best %.0f° %s horizontal", std::abs(elevation_deg),
                    elevation_deg < 0.0 ? "below" : "above");
      detail = text;
      break;
    case calibration::TPoseWindowStatus::kMoving:
      std::snprintf(text, sizeof text, "the arm never held still for %.1f s", window_s);
      detail = text;
      break;
    case calibration::TPoseWindowStatus::kTooShort:
    case calibration::TPoseWindowStatus::kOk:
      std::snprintf(text, sizeof text, "the recording has no %.1f s window with enough usable samples", window_s);
      detail = text;
      break;
  }
  std::snprintf(text, sizeof text,
                "no still T-pose to define G (expected %.1f s with the arm still and the upper arm within %.0f° of "
                "horizontal): %s; record again starting in a T-pose, or track with --init accmag",
                window_s, tilt_deg, detail.c_str());
  return text;
}

}  // namespace armtracker
