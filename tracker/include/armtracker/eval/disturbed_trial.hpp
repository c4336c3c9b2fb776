#pragma once
// One trial of the disturbed suite (sim/bench_suites.hpp), tracked as `track` tracks a
// recording, and what its magnetic disturbance did to the heading.
//
// The heading is also wrong without any disturbance: an uncalibrated hard iron turns the
// magnetometer's north with the sensor's attitude until the online fit has learned it, and the
// estimate follows that slowly. Measured against the truth from the second before the onset,
// that wandering would count as the disturbance's. So the trial is tracked twice, with the
// disturbance and without it (its twin: the same seed, hence the same noise, motion and hard
// iron), and the deflection is the heading of the one against the other
// (eval/heading_deflection.hpp with the twin as its reference): what the disturbance alone
// did. The twin's own heading against the truth over the same window is kept beside it, so
// the wandering is reported, not hidden.
#include "armtracker/eval/consistency.hpp"
#include "armtracker/eval/heading_deflection.hpp"
#include "armtracker/sim/bench_suites.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"

namespace armtracker::eval {

struct DisturbedTrialResult {
  ArmErrors errors;                 // of the disturbed run against the truth
  AttitudeConsistency consistency;  // of the disturbed run's covariance against the truth
  HeadingDeflection deflection;     // the disturbed run against its undisturbed twin
  HeadingDeflection twin_wander;    // the twin against the truth, from the second before the onset
};

// Throws std::invalid_argument when the trial has no disturbance.
DisturbedTrialResult evaluateDisturbedTrial(const sim::BenchTrial& trial, const ArmTrackingParams& params);

}  // namespace armtracker::eval
