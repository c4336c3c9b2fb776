#include "armtracker/tuning/autotune.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/tracking/arm_errors.hpp"

namespace armtracker::tuning {

namespace {

template <class Params>
auto& field(Params& params, TunedNoise noise) {
  switch (noise) {
    case TunedNoise::kGyroNoise: return params.gyro_noise_rad_per_sqrt_s;
    case TunedNoise::kAccelDirectionNoise: return params.accel_direction_noise;
    case TunedNoise::kMagHeadingNoise: return params.mag_heading_noise_rad;
  }
  throw std::invalid_argument("unknown TunedNoise");
}

std::optional<double> orientationRmse(const ArmRecording& recording, ArmTrackingParams tracking,
                                      const RobustUkfParams& robust) {
  if (recording.truth.empty() || tracking.filter_name != "robust") return std::nullopt;
  tracking.filters.robust = robust;
  try {
    return armErrors(trackRecording(recording, tracking), recording).orientation_rmse_deg;
  } catch (const NoTPoseError&) {
    return std::nullopt;  // information only: a recording without a T-pose is still tuned
  }
}

}  // namespace

const char* tunedNoiseName(TunedNoise noise) {
  switch (noise) {
    case TunedNoise::kGyroNoise: return "gyro_noise_rad_per_sqrt_s";
    case TunedNoise::kAccelDirectionNoise: return "accel_direction_noise";
    case TunedNoise::kMagHeadingNoise: return "mag_heading_noise_rad";
  }
  return "?";
}

double tunedNoiseValue(const RobustUkfParams& params, TunedNoise noise) { return field(params, noise); }

void AutoTuneParams::validate() const {
  if (tuned.empty()) throw std::invalid_argument("AutoTuneParams.tuned is empty: nothing to tune");
  if (!(range_factor > 1.0 && range_factor <= 1e6)) {
    throw std::invalid_argument("AutoTuneParams.range_factor = " + std::to_string(range_factor) + ", expected (1, 1e6]");
  }
  if (passes < 1 || passes > 20) throw std::invalid_argument("AutoTuneParams.passes = " + std::to_string(passes) + ", expected [1, 20]");
  if (golden_iterations < 4 || golden_iterations > 60) {
    throw std::invalid_argument("AutoTuneParams.golden_iterations = " + std::to_string(golden_iterations) + ", expected [4, 60]");
  }
  if (!(skip_initial_s >= 0.0)) {
    throw std::invalid_argument("AutoTuneParams.skip_initial_s = " + std::to_string(skip_initial_s) + ", expected >= 0 s");
  }
}

NisSummary evaluateNis(const ArmRecording& recording, const RobustUkfParams& params, double skip_initial_s) {
  RobustUkfParams run = params;
  run.init_mode = InitMode::kAccMag;
  RobustUkf filter(run);
  std::vector<NisSample> nis;
  nis.reserve(recording.samples.size());
  for (const ImuSample& sample : recording.samples) {
    filter.update(sample);
    // What the live meter reads from the pipeline, chosen by the same rule: a gated heading
    // update counts too (its NIS is above the gate), or a noise so small that every update is
    // gated away would look consistent.
    const pipeline::ReportedNis reported = pipeline::reportedNis(filter.diagnostics());
    nis.push_back({sample.t_s, reported.accel_nis, reported.mag_nis});
  }
  NisSummary s;
  const double not_before_t_s = recording.samples.empty() ? 0.0 : recording.samples.front().t_s + skip_initial_s;
  s.whole = consistencyStats(nis, std::numeric_limits<double>::infinity(), not_before_t_s);
  s.window = consistencyStats(nis, kNisWindow_s, not_before_t_s);
  // A NIS mean of 0 (a degenerate run) would make ln() −∞: floor it far below any real value.
  constexpr double kFloor = 1e-9;
  if (s.whole.accel.count > 0) s.cost += std::pow(std::log(std::max(s.whole.accel.mean, kFloor) / kAccelNisDof), 2);
  if (s.whole.mag.count > 0) s.cost += std::pow(std::log(std::max(s.whole.mag.mean, kFloor) / kMagNisDof), 2);
  return s;
}

AutoTuneResult autoTune(const ArmRecording& recording, const ArmTrackingParams& tracking, const AutoTuneParams& params,
                        const AutoTuneProgress& progress) {
  params.validate();
  tracking.filters.robust.validate();
  if (recording.samples.size() < 2) {
    throw std::invalid_argument("autoTune: the recording has " + std::to_string(recording.samples.size()) +
                                " samples, expected at least 2");
  }
  AutoTuneResult result;
  result.params = tracking.filters.robust;
  result.before = evaluateNis(recording, result.params, params.skip_initial_s);
  result.orientation_rmse_before_deg = orientationRmse(recording, tracking, result.params);
  double best_cost = result.before.cost;
  const int evaluations_total = params.passes * static_cast<int>(params.tuned.size()) * (params.golden_iterations + 2);
  const auto cost_at = [&](TunedNoise noise, double log_value) {
    RobustUkfParams trial = result.params;
    field(trial, noise) = std::exp(log_value);
    const double cost = evaluateNis(recording, trial, params.skip_initial_s).cost;
    ++result.evaluations;
    if (progress) progress(result.evaluations, evaluations_total);
    return cost;
  };
  constexpr double kInvPhi = 0.6180339887498949;  // (√5 − 1) / 2
  for (int pass = 0; pass < params.passes; ++pass) {
    for (const TunedNoise noise : params.tuned) {
      const double start = std::log(field(tracking.filters.robust, noise));
      double a = start - std::log(params.range_factor), b = start + std::log(params.range_factor);
      double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
      double fc = cost_at(noise, c), fd = cost_at(noise, d);
      for (int i = 0; i < params.golden_iterations; ++i) {
        if (fc < fd) {
          b = d, d = c, fd = fc;
          c = b - kInvPhi * (b - a);
          fc = cost_at(noise, c);
        } else {
          a = c, c = d, fc = fd;
          d = a + kInvPhi * (b - a);
          fd = cost_at(noise, d);
        }
      }
      const double candidate = fc < fd ? c : d;
      // Keep the current value unless the search found a strictly better one.
      if (std::min(fc, fd) < best_cost) {
        best_cost = std::min(fc, fd);
        field(result.params, noise) = std::exp(candidate);
      }
    }
  }
  result.after = evaluateNis(recording, result.params, params.skip_initial_s);
  result.orientation_rmse_after_deg = orientationRmse(recording, tracking, result.params);
  return result;
}

}  // namespace armtracker::tuning
