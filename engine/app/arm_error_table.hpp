#pragma once
// The table of arm errors that `evaluate` and `bench arm` print: a label, elbow and wrist
// RMSE (cm), upper-arm orientation and elbow-angle RMSE (deg), one row each.
#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::cli {

// The column titles, `label` over the labels' column.
void printArmErrorHeader(const char* label);
void printArmErrors(const char* label, const ArmErrors& e);

}  // namespace armtracker::cli
