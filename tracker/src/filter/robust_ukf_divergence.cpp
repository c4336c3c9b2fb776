// RobustUkf's divergence monitor and its recovery (robust_ukf.hpp, RobustUkfParams).
//
// Why the NIS: for a consistent filter the normalised innovation squared of an m-dimensional
// update is χ²_m, mean m. Averaged over divergence_window_s (200 updates at 100 Hz) the mean
// of NIS/m has a standard deviation of about sqrt(2/m/200) ≈ 0.1, so a mean of 10 sustained for
// 3 s is no bad luck: the state or its covariance is wrong. The adaptive accel noise already
// absorbs rapid motion (|‖a‖ − g|), and a disturbed field never reaches the heading update,
// so neither raises these means in normal use.
//
// Why re-initialise rather than inflate P: the divergence this catches — a heading half a
// turn off, whose every heading innovation the gate then rejects — is one the filter cannot
// leave on its own, whatever its covariance. The acc+mag initialisation gives an absolute
// attitude; the output frame is kept, so a tracker working in G continues in the same G.
#include "armtracker/filter/robust_ukf.hpp"

namespace armtracker {

void RobustUkf::monitorDivergence(double dt_s) {
  const double k = firstOrderLowpassGain(dt_s, params_.divergence_window_s);
  if (diagnostics_.accel_used) state_.accel_nis_ratio_lp += k * (diagnostics_.accel_nis / 3.0 - state_.accel_nis_ratio_lp);
  // A heading NIS is computed whether the gate then accepts it or not (0 when it was not).
  if (diagnostics_.mag_nis > 0.0) state_.mag_nis_ratio_lp += k * (diagnostics_.mag_nis - state_.mag_nis_ratio_lp);
  const double bound = params_.divergence_nis_ratio;
  const bool beyond = state_.accel_nis_ratio_lp > bound || state_.mag_nis_ratio_lp > bound;
  state_.diverged_s = beyond ? state_.diverged_s + dt_s : 0.0;
  if (state_.diverged_s < params_.divergence_hold_s || state_.reinit_pending) return;
  state_.reinit_pending = true;
  diagnostics_.divergence_detected = true;
}

void RobustUkf::reinitialiseAfterDivergence(const ImuSample& sample) {
  const Eigen::Quaterniond q_output_from_world = state_.q_output_from_world;
  const std::uint64_t covariance_repairs = state_.covariance_repairs;
  state_.accel_inertial_lp = ButterworthLowpass3{};  // it held gravity in the old, wrong frame
  state_.initialized = false;
  initialize(sample);
  if (!state_.initialized) {  // no attitude from this acc+mag pair: try the next sample
    state_.initialized = true;
    return;
  }
  state_.q_output_from_world = q_output_from_world;
  state_.covariance_repairs = covariance_repairs;
  state_.accel_nis_ratio_lp = 1.0;
  state_.mag_nis_ratio_lp = 1.0;
  state_.diverged_s = 0.0;
  state_.reinit_pending = false;
  ++state_.divergence_resets;
  diagnostics_.reinitialised = true;
}

}  // namespace armtracker
