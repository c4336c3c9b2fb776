#include "armtracker/pipeline/live_arm_tracker.hpp"

#include "armtracker/calibration/potentiometer.hpp"
#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker::pipeline {

namespace {

std::unique_ptr<OrientationFilter> makeTrackingFilter(const ArmTrackingParams& params) {
  // As trackRecording: the filter always works in ENU; G is defined by the T-pose reference.
  FilterConfig config = params.filters;
  config.setForTracking();
  return makeFilter(params.filter_name, config);
}

}  // namespace

LiveArmTracker::LiveArmTracker(const ArmTrackingParams& params) : params_(params) {
  params_.validate();
  filter_ = makeTrackingFilter(params_);
  if (params_.init == InitMode::kTPose && params_.tpose_alignment_s > 0.0) {
    search_.emplace(params_.tpose_alignment_s, upperArmAxisSensor(params_.geometry), params_.tpose_check);
  }
  reset();
}

void LiveArmTracker::reset() {
  filter_->reset();
  reference_set_ = params_.init != InitMode::kTPose;
  if (search_) search_->reset();
  frame_ = OutputFrame{};
  yaw_resets_ = 0;
  last_yaw_reset_t_s_ = std::numeric_limits<double>::quiet_NaN();
  elbow_rad_ = 0.0;
}

ArmState LiveArmTracker::update(const RawSample& sample) {
  const double t_s = sample.imu.t_s;
  const ImuSample calibrated = calibratedSample(sample.imu, params_);
  filter_->update(calibrated);
  const Eigen::Quaterniond q_enu_from_imu = filter_->orientation();
  if (!reference_set_ && (!search_ || search_->push(calibrated))) {
    // M from the accepted window's mean specific force, as trackRecording takes it.
    frame_.setReference(q_enu_from_imu.conjugate(),
                        search_ ? tiltAlignment(tposeMeans(search_->window())) : Eigen::Quaterniond::Identity());
    reference_set_ = true;
  }
  const bool yaw_reset = sample.yaw_reset && reference_set_;
  if (yaw_reset) {
    frame_.resetHeading(q_enu_from_imu);
    ++yaw_resets_;
    last_yaw_reset_t_s_ = t_s;
  }
  if (sample.elbow_rad) {
    elbow_rad_ = *sample.elbow_rad;
  } else if (sample.pot_counts) {
    elbow_rad_ = calibration::elbowAngle_rad(params_.pot, *sample.pot_counts);
  }
  ArmState state;
  state.t_s = t_s;
  state.q_enu_from_imu = q_enu_from_imu;
  state.elbow_rad = elbow_rad_;
  state.yaw_resets = yaw_resets_;
  state.yaw_reset = yaw_reset;
  state.last_yaw_reset_t_s = last_yaw_reset_t_s_;
  if (reference_set_) {
    state.status = TrackingStatus::kTracking;
    state.q_G_from_upperarm = frame_.upperArmInG(q_enu_from_imu);
  } else {
    state.status = TrackingStatus::kInitialising;
    state.q_G_from_upperarm = Eigen::Quaterniond::Identity();
    state.tpose_status = search_->lastCheck().status;
    state.upper_arm_elevation_rad = search_->lastCheck().upper_arm_elevation_rad;
  }
  const ArmPose pose = armPose(state.q_G_from_upperarm, elbow_rad_, params_.geometry);
  state.elbow_G_m = pose.elbow_world_m;
  state.wrist_G_m = pose.wrist_world_m;
  return state;
}

}  // namespace armtracker::pipeline
