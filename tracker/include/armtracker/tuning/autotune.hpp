#pragma once
// Auto-tuning of the default (robust) filter's noise on a recording, by NIS consistency: the
// noise scales are chosen so that the mean NIS of each measurement equals its degrees of
// freedom (accelerometer direction 2, magnetometer heading 1; nis.hpp), which is what a filter
// whose noise model matches the data shows. The cost
//
//   J = Σ_sensors ln²(mean NIS / dof)
//
// is minimised over a few log-scaled parameters by coordinate descent, each coordinate a
// golden-section search on [p₀ / range, p₀ · range] (log scale: the noises span decades, and
// NIS scales with 1/σ², so J is close to a parabola in ln σ). Deterministic: the same
// recording and params give the same result.
//
// Truth is never used by the fit: a recording's truth columns, where it has them, give only the
// orientation RMSE reported beside it for information.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tuning/nis.hpp"

namespace armtracker::tuning {

// The parameters the search may move (RobustUkfParams fields).
enum class TunedNoise { kGyroNoise, kAccelDirectionNoise, kMagHeadingNoise };
const char* tunedNoiseName(TunedNoise noise);  // the RobustUkfParams field name
double tunedNoiseValue(const RobustUkfParams& params, TunedNoise noise);

struct AutoTuneParams {
  std::vector<TunedNoise> tuned{TunedNoise::kAccelDirectionNoise, TunedNoise::kMagHeadingNoise,
                                TunedNoise::kGyroNoise};
  // Each parameter stays within [start / range_factor, start · range_factor]. Default 100
  // (four decades in all: the defaults are set for disturbed, real data, and a clean
  // recording can ask for a noise 50× smaller). Range (1, 1e6].
  double range_factor = 100.0;
  int passes = 2;               // coordinate-descent sweeps; [1, 20]
  int golden_iterations = 16;   // per coordinate: the bracket shrinks by 0.618^n; [4, 60]
  // NIS of the first seconds is left out: the initial covariance, not the noise, sets it.
  // Default 3 s. Range [0, ∞).
  double skip_initial_s = 3.0;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct NisSummary {
  // Both the one statistic of nis.hpp (consistencyStats), after the skipped first seconds:
  ConsistencyStats whole;   // over the rest of the run: what the cost J is made of
  ConsistencyStats window;  // over its last kNisWindow_s: what the live meter shows
  double cost = 0.0;        // J above, of `whole`; a sensor without samples adds nothing
};
// Runs the robust filter (east-north-up initialisation) over the recording's IMU samples.
NisSummary evaluateNis(const ArmRecording& recording, const RobustUkfParams& params, double skip_initial_s);

struct AutoTuneResult {
  RobustUkfParams params;     // the start params with the tuned noises replaced
  NisSummary before, after;
  // With truth in the recording, for information only (the fit never reads truth): the
  // upper-arm orientation RMSE of the whole tracking (trackRecording, the given tracking params
  // with these filter params), degrees. Unset without truth, or where the tracking cannot run
  // (a recording with no still T-pose for the kTPose init).
  std::optional<double> orientation_rmse_before_deg, orientation_rmse_after_deg;
  int evaluations = 0;        // filter runs of the search
};
// Called after each filter run of the search: runs done so far and the total the search makes.
using AutoTuneProgress = std::function<void(int evaluations_done, int evaluations_total)>;
// Throws std::invalid_argument for bad params or a recording with fewer than 2 samples.
AutoTuneResult autoTune(const ArmRecording& recording, const ArmTrackingParams& tracking,
                        const AutoTuneParams& params = {}, const AutoTuneProgress& progress = {});

}  // namespace armtracker::tuning
