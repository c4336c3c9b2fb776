#pragma once
// The table of arm errors that `evaluate` and `bench arm` print: a label, elbow and wrist
// RMSE (cm), upper-arm orientation and elbow-angle RMSE (deg), one row each, and beside them
// whether the covariance is honest (eval/consistency.hpp): the attitude NEES mean (3 dof,
// 3 when honest) and the percentage of samples whose heading error is within ±2σ (95.4 %
// when honest); "-" for a filter that keeps no covariance.
#include "armtracker/eval/consistency.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"

namespace armtracker::cli {

// The column titles, `label` over the labels' column.
void printArmErrorHeader(const char* label);
void printArmErrors(const char* label, const ArmErrors& e, const eval::AttitudeConsistency& consistency);

}  // namespace armtracker::cli
