#include "armtracker/ui/tune_report.hpp"

#include <cstdio>

#include "armtracker/ui/filter_knobs.hpp"

namespace armtracker::ui {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string mean(const tuning::NisWindowStats& stats) { return stats.count > 0 ? number(stats.mean) : "no updates"; }

}  // namespace

std::string tunedNoiseLabel(tuning::TunedNoise noise) {
  const std::string key = std::string("robust.") + tuning::tunedNoiseName(noise);
  const FilterKnob* knob = findFilterKnob(key);
  if (knob == nullptr) return key;  // every tuned noise has a slider (test_tuning.cpp checks it)
  return std::string(knob->label) + (knob->unit.empty() ? "" : " [" + std::string(knob->unit) + "]");
}

std::string tunedNoiseChanges(const RobustUkfParams& start, const RobustUkfParams& tuned, const tuning::AutoTuneParams& params,
                              const char* separator) {
  std::string text;
  for (const tuning::TunedNoise noise : params.tuned) {
    if (!text.empty()) text += separator;
    text += tunedNoiseLabel(noise) + " " + number(tuning::tunedNoiseValue(start, noise)) + " -> " +
            number(tuning::tunedNoiseValue(tuned, noise));
  }
  return text;
}

std::string nisMeans(const tuning::ConsistencyStats& stats) {
  return "accel mean " + mean(stats.accel) + " (dof " + std::to_string(tuning::kAccelNisDof) + "), mag mean " + mean(stats.mag) +
         " (dof " + std::to_string(tuning::kMagNisDof) + ")";
}

std::string nisMeanChanges(const tuning::ConsistencyStats& before, const tuning::ConsistencyStats& after) {
  return "accel mean " + mean(before.accel) + " -> " + mean(after.accel) + " (dof " + std::to_string(tuning::kAccelNisDof) +
         "), mag mean " + mean(before.mag) + " -> " + mean(after.mag) + " (dof " + std::to_string(tuning::kMagNisDof) + ")";
}

}  // namespace armtracker::ui
