#include "armtracker/eval/consistency.hpp"

#include <cmath>
#include <stdexcept>

#include "armtracker/math/so3.hpp"

namespace armtracker::eval {

Eigen::Vector3d attitudeErrorLeft_rad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_truth) {
  return so3::localCoordinatesLeft(q_est.normalized(), q_truth.normalized());
}

void ConsistencyAccumulator::add(const Eigen::Vector3d& error_G_rad, const AttitudeUncertainty& uncertainty) {
  nees_sum_ += error_G_rad.dot(uncertainty.covariance_G_rad2.ldlt().solve(error_G_rad));
  if (std::abs(error_G_rad.dot(uncertainty.up_G)) <= 2.0 * headingStd_rad(uncertainty)) ++within_;
  ++samples_;
}

AttitudeConsistency ConsistencyAccumulator::result() const {
  AttitudeConsistency c;
  c.samples = samples_;
  if (samples_ == 0) return c;
  const double n = static_cast<double>(samples_);
  c.nees_mean = nees_sum_ / n;
  c.heading_within_2sigma = static_cast<double>(within_) / n;
  return c;
}

AttitudeConsistency attitudeConsistency(const ArmTrack& track, const ArmRecording& recording) {
  if (recording.truth.size() != track.t_s.size()) {
    throw std::invalid_argument("attitudeConsistency: the recording has no truth for every sample");
  }
  ConsistencyAccumulator accumulator;
  for (std::size_t i = 0; i < track.attitude_uncertainty.size(); ++i) {
    const std::optional<AttitudeUncertainty>& u = track.attitude_uncertainty[i];
    const Eigen::Quaterniond& q_truth = recording.truth[i].q_G_from_upperarm;
    if (!u || !q_truth.coeffs().allFinite()) continue;
    accumulator.add(attitudeErrorLeft_rad(track.q_G_from_upperarm[i], q_truth), *u);
  }
  return accumulator.result();
}

void ConsistencyMean::add(const AttitudeConsistency& trial) {
  if (trial.samples == 0) return;
  nees_sum_ += trial.nees_mean;
  within_sum_ += trial.heading_within_2sigma;
  samples_ += trial.samples;
  ++trials_;
}

AttitudeConsistency ConsistencyMean::mean() const {
  AttitudeConsistency c;
  c.samples = samples_;
  if (trials_ == 0) return c;
  c.nees_mean = nees_sum_ / static_cast<double>(trials_);
  c.heading_within_2sigma = within_sum_ / static_cast<double>(trials_);
  return c;
}

}  // namespace armtracker::eval
