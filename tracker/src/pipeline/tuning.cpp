#include "armtracker/pipeline/tuning.hpp"

#include "armtracker/pipeline/live_arm_tracker.hpp"

namespace armtracker::pipeline {

std::uint64_t TuningChannel::submit(const FilterConfig& config) {
  config.robust.validate();
  config.paper.validate();
  config.madgwick.validate();
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ = config;
  return submitted_version_.fetch_add(1) + 1;
}

void TuningChannel::applyTo(LiveArmTracker& tracker, std::uint64_t& seen_version) {
  if (submitted_version_.load() == seen_version) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !pending_) return;  // the UI is submitting right now: next sample
  tracker.setFilterConfig(*pending_);
  seen_version = submitted_version_.load();  // the version of pending_, read under the lock
  applied_version_.store(seen_version);
}

void TuningChannel::publish(const LiveArmTracker& tracker, const ArmState& state, const RawSample& sample,
                            std::uint64_t config_version) {
  FilterDiagnosticsSample d;
  d.sample_counter = state.sample_counter;
  d.t_s = state.t_s;
  tracker.fillFilterDiagnostics(d);
  for (int i = 0; i < 3; ++i) {
    d.gyro_sensor_rad_s[static_cast<std::size_t>(i)] = sample.imu.gyro_sensor_rad_s[i];
    d.accel_sensor_mps2[static_cast<std::size_t>(i)] = sample.imu.accel_sensor_mps2[i];
    d.mag_sensor_ut[static_cast<std::size_t>(i)] = sample.imu.mag_sensor_ut[i];
  }
  if (sample.pot_counts) d.pot_counts = *sample.pot_counts;
  const Eigen::Quaterniond& q = state.q_G_from_upperarm;
  d.q_G_from_upperarm_wxyz = {q.w(), q.x(), q.y(), q.z()};
  d.wrist_G_m = {state.wrist_G_m.x(), state.wrist_G_m.y(), state.wrist_G_m.z()};
  if (sample.truth) {
    const Eigen::Quaterniond& t = sample.truth->q_G_from_upperarm;
    d.has_truth = true;
    d.truth_q_G_from_upperarm_wxyz = {t.w(), t.x(), t.y(), t.z()};
    d.truth_wrist_G_m = {sample.truth->wrist_G_m.x(), sample.truth->wrist_G_m.y(), sample.truth->wrist_G_m.z()};
  }
  d.config_version = config_version;
  ring_.push(d);
}

}  // namespace armtracker::pipeline
