#include "armtracker/pipeline/live_arm_tracker.hpp"

namespace armtracker::pipeline {

ArmState LiveArmTracker::update(const RawSample& sample) {
  const ArmTrackerOutput out =
      tracker_.update(ArmTrackerInput{sample.imu, sample.pot_counts, sample.elbow_rad, sample.yaw_reset});
  ArmState state;
  state.t_s = out.t_s;
  state.status = out.reference_set ? TrackingStatus::kTracking : TrackingStatus::kInitialising;
  state.q_G_from_upperarm = out.q_G_from_upperarm;
  state.q_enu_from_imu = out.q_enu_from_imu;
  state.elbow_rad = out.elbow_rad;
  state.elbow_G_m = out.elbow_G_m;
  state.wrist_G_m = out.wrist_G_m;
  if (!out.reference_set) {
    state.tpose_status = out.tpose_check.status;
    state.upper_arm_elevation_rad = out.tpose_check.upper_arm_elevation_rad;
  }
  state.yaw_resets = out.yaw_resets;
  state.yaw_reset = out.yaw_reset;
  state.last_yaw_reset_t_s = out.last_yaw_reset_t_s;
  if (out.attitude_uncertainty) {
    state.heading_std_rad = headingStd_rad(*out.attitude_uncertainty);
    state.tilt_std_rad = tiltStd_rad(*out.attitude_uncertainty);
  }
  return state;
}

}  // namespace armtracker::pipeline
