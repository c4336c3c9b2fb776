#include "armtracker/eval/disturbed_trial.hpp"

#include <stdexcept>
#include <vector>

namespace armtracker::eval {

namespace {

struct TrackedTrial {
  ArmRecording recording;
  ArmTrack track;
};

TrackedTrial trackTrial(const sim::BenchTrial& trial, const ArmTrackingParams& params) {
  TrackedTrial out{sim::toRecording(sim::simulateTrial(trial, params.geometry)), {}};
  out.track = trackRecording(out.recording, params);
  return out;
}

}  // namespace

DisturbedTrialResult evaluateDisturbedTrial(const sim::BenchTrial& trial, const ArmTrackingParams& params) {
  if (trial.sensors.mag_disturbances.empty()) {
    throw std::invalid_argument("evaluateDisturbedTrial: the trial has no magnetic disturbance, expected one");
  }
  const sim::MagDisturbance& d = trial.sensors.mag_disturbances.front();
  sim::BenchTrial twin_trial = trial;
  twin_trial.sensors.mag_disturbances.clear();
  const TrackedTrial disturbed = trackTrial(trial, params);
  const TrackedTrial twin = trackTrial(twin_trial, params);
  if (twin.track.t_s != disturbed.track.t_s) {
    throw std::logic_error("evaluateDisturbedTrial: the twin's samples are not the disturbed run's");
  }
  std::vector<Eigen::Quaterniond> q_true;
  q_true.reserve(disturbed.recording.truth.size());
  for (const ArmTruth& truth : disturbed.recording.truth) q_true.push_back(truth.q_G_from_upperarm);
  DisturbedTrialResult out;
  out.errors = armErrors(disturbed.track, disturbed.recording);
  out.consistency = attitudeConsistency(disturbed.track, disturbed.recording);
  out.deflection = headingDeflection(disturbed.track.t_s, disturbed.track.q_G_from_upperarm,
                                     twin.track.q_G_from_upperarm, d.start_s, d.end_s());
  out.twin_wander = headingDeflection(twin.track.t_s, twin.track.q_G_from_upperarm, q_true, d.start_s, d.end_s());
  return out;
}

}  // namespace armtracker::eval
