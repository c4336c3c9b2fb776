#pragma once
// The words of auto-tune's report and of the consistency statistic, shared by the noise panel,
// the viewer's auto-tune status and `armtracker tune`, so each names a noise by its slider's
// label (filter_knobs.hpp) and prints a NIS mean the same way: %.3g, three significant digits
// at any size (0.00612, not 0.00).
#include <string>

#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/tuning/autotune.hpp"

namespace armtracker::ui {

// "accel direction noise [rad]": the tuned noise's slider label and unit.
std::string tunedNoiseLabel(tuning::TunedNoise noise);
// "accel direction noise [rad] 0.02 -> 0.00531; mag heading noise [rad] 0.1 -> 0.0812; ..." for
// each noise of AutoTuneParams::tuned (`separator` between them).
std::string tunedNoiseChanges(const RobustUkfParams& start, const RobustUkfParams& tuned, const tuning::AutoTuneParams& params,
                              const char* separator = "; ");
// "accel mean 2.01 (dof 2), mag mean 0.00612 (dof 1)"; a sensor without updates "no updates".
std::string nisMeans(const tuning::ConsistencyStats& stats);
// "accel mean 5.21 -> 2.01 (dof 2), mag mean 0.00612 -> 0.981 (dof 1)".
std::string nisMeanChanges(const tuning::ConsistencyStats& before, const tuning::ConsistencyStats& after);

}  // namespace armtracker::ui
