// NIS statistics against known χ² quantiles, and auto-tune on simulated recordings whose
// noise is known.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tuning/autotune.hpp"
#include "armtracker/tuning/nis.hpp"

namespace armtracker {

TEST_CASE("chi-square quantiles match the tables for 1..3 degrees of freedom") {
  // Abramowitz & Stegun Table 26.8 (5 significant figures).
  struct Row {
    int dof;
    double p, x;
  };
  for (const Row& r : {Row{1, 0.025, 0.00098207}, Row{1, 0.975, 5.0239}, Row{1, 0.95, 3.8415}, Row{2, 0.025, 0.050636},
                       Row{2, 0.975, 7.3778}, Row{3, 0.025, 0.21580}, Row{3, 0.975, 9.3484}, Row{3, 0.5, 2.3660}}) {
    CAPTURE(r.dof);
    CAPTURE(r.p);
    CHECK(tuning::chiSquareQuantile(r.dof, r.p) == doctest::Approx(r.x).epsilon(1e-4));  // the table's 5 figures
    CHECK(tuning::chiSquareCdf(r.dof, r.x) == doctest::Approx(r.p).epsilon(1e-4));
  }
  CHECK_THROWS_WITH_AS(tuning::chiSquareQuantile(4, 0.5), doctest::Contains("degrees of freedom = 4"), std::invalid_argument);
  CHECK_THROWS_AS(tuning::chiSquareQuantile(1, 1.0), std::invalid_argument);
}

TEST_CASE("windowed NIS of true chi-square samples is consistent, scaled ones are not") {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int dof = 1; dof <= 3; ++dof) {
    std::vector<double> nis;
    for (int i = 0; i < 20000; ++i) {
      double s = 0.0;
      for (int k = 0; k < dof; ++k) s += std::pow(n(rng), 2);
      nis.push_back(s);
    }
    nis.push_back(std::nan(""));  // an update that did not run is skipped
    const auto stats = tuning::nisWindowStats(nis, dof);
    CHECK(stats.count == 20000);
    CHECK(stats.mean == doctest::Approx(dof).epsilon(0.03));          // σ of the mean ≈ 0.7 % of k
    CHECK(stats.fraction_inside == doctest::Approx(0.95).epsilon(0.01));  // σ ≈ 0.15 %
    CHECK(stats.verdict == tuning::NisVerdict::kConsistent);
    std::vector<double> overconfident = nis;
    for (double& v : overconfident) v *= 4.0;  // the noise set to half its true std
    CHECK(tuning::nisWindowStats(overconfident, dof).verdict == tuning::NisVerdict::kNoiseTooSmall);
    std::vector<double> underconfident = nis;
    for (double& v : underconfident) v /= 4.0;
    CHECK(tuning::nisWindowStats(underconfident, dof).verdict == tuning::NisVerdict::kNoiseTooLarge);
  }
  CHECK(tuning::nisWindowStats(std::vector<double>{}, 2).verdict == tuning::NisVerdict::kNoData);
}

namespace {

ArmRecording simulatedRecording(double mag_noise_ut, unsigned seed) {
  sim::MotionSpec motion;
  motion.motion = sim::Motion::kReachForward;
  motion.duration_s = 20.0;
  motion.seed = seed;
  sim::SensorModelParams sensors;
  sensors.mag_noise_ut = mag_noise_ut;
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(motion), sensors, ArmGeometry{}, motion.duration_s, seed));
}

}  // namespace

TEST_CASE("the consistency statistic takes the last 10 s before the newest sample, after the skipped start") {
  // 30 s at 100 Hz: NIS 1 until 20 s, then 4 (accel) and 0.25 (mag); every other mag update
  // missing (NaN), as a gated-off heading is.
  std::vector<tuning::NisSample> samples;
  for (int i = 0; i < 3000; ++i) {
    const double t_s = 0.01 * i;
    const bool late = t_s >= 20.0 - 1e-9;
    samples.push_back({t_s, late ? 4.0 : 1.0, i % 2 == 0 ? (late ? 0.25 : 1.0) : NAN});
  }
  const tuning::ConsistencyStats window = tuning::consistencyStats(samples);
  CHECK(tuning::kNisWindow_s == 10.0);
  CHECK(window.accel.count == 1000);  // t in (19.99, 29.99]: exactly the samples from 20 s on
  CHECK(window.accel.mean == 4.0);
  CHECK(window.accel.mean_over_dof == 2.0);
  CHECK(window.mag.count == 500);
  CHECK(window.mag.mean == 0.25);
  CHECK(window.mag.verdict == tuning::NisVerdict::kNoiseTooLarge);
  CHECK(window.from_t_s == doctest::Approx(20.0));
  CHECK(window.to_t_s == doctest::Approx(29.99));
  // The whole run, from 25 s on: the skip bounds it even inside the window.
  const tuning::ConsistencyStats late = tuning::consistencyStats(samples, INFINITY, 25.0);
  CHECK(late.accel.count == 500);
  const tuning::ConsistencyStats all = tuning::consistencyStats(samples, INFINITY);
  CHECK(all.accel.count == 3000);
  CHECK(all.accel.mean == doctest::Approx((2000.0 * 1.0 + 1000.0 * 4.0) / 3000.0));  // rounding of 3000 sums only
  const tuning::ConsistencyStats empty = tuning::consistencyStats({});
  CHECK(empty.accel.verdict == tuning::NisVerdict::kNoData);
  CHECK(empty.to_t_s == 0.0);
}

TEST_CASE("auto-tune's evaluation is the live meter's statistic: the pipeline's NIS rule over the same window") {
  // The live meter gets each sample's NIS through pipeline::reportedNis (what the diagnostics
  // ring holds) and takes consistencyStats over the last 10 s; evaluateNis must give exactly
  // that for the same filter run, or the meter and the auto-tune report disagree.
  const ArmRecording recording = [] {
    sim::MotionSpec motion;
    motion.motion = sim::Motion::kReachForward;
    motion.duration_s = 20.0;
    motion.seed = 5;
    return sim::toRecording(sim::simulate(sim::ArmTrajectory(motion), sim::SensorModelParams{}, ArmGeometry{}, 20.0, 5));
  }();
  RobustUkfParams params;
  params.accel_direction_noise *= 0.1;  // off its default, so the means are not all near dof
  const tuning::NisSummary summary = tuning::evaluateNis(recording, params, 3.0);
  RobustUkfParams run = params;
  run.init_mode = InitMode::kAccMag;
  RobustUkf filter(run);
  std::vector<tuning::NisSample> meter;
  for (const ImuSample& sample : recording.samples) {
    filter.update(sample);
    const pipeline::ReportedNis nis = pipeline::reportedNis(filter.diagnostics());
    meter.push_back({sample.t_s, nis.accel_nis, nis.mag_nis});
  }
  const tuning::ConsistencyStats live = tuning::consistencyStats(meter);
  CHECK(summary.window.accel.count == live.accel.count);
  CHECK(summary.window.accel.mean == live.accel.mean);
  CHECK(summary.window.mag.count == live.mag.count);
  CHECK(summary.window.mag.mean == live.mag.mean);
  CHECK(summary.window.accel.count > 900);  // 10 s at 100 Hz, the accel update nearly always runs
  CHECK(summary.whole.accel.count > summary.window.accel.count);  // 17 s after the 3 s skip
  const double expected_cost = std::pow(std::log(summary.whole.accel.mean / 2.0), 2) + std::pow(std::log(summary.whole.mag.mean), 2);
  CHECK(summary.cost == doctest::Approx(expected_cost));
}

TEST_CASE("auto-tune moves the heading noise toward the recording's magnetometer noise, deterministically") {
  tuning::AutoTuneParams params;
  params.passes = 1;
  params.tuned = {tuning::TunedNoise::kMagHeadingNoise, tuning::TunedNoise::kAccelDirectionNoise};
  ArmTrackingParams tracking;
  const ArmRecording quiet = simulatedRecording(0.2, 3);
  const ArmRecording noisy = simulatedRecording(1.5, 3);
  const auto fit_quiet = tuning::autoTune(quiet, tracking, params);
  const auto fit_noisy = tuning::autoTune(noisy, tracking, params);
  std::printf("auto-tune (seed 3): quiet mag 0.2 uT -> heading noise %.4f rad, cost %.3f -> %.3f, rmse %.2f -> %.2f deg\n",
              fit_quiet.params.mag_heading_noise_rad, fit_quiet.before.cost, fit_quiet.after.cost,
              *fit_quiet.orientation_rmse_before_deg, *fit_quiet.orientation_rmse_after_deg);
  std::printf("auto-tune (seed 3): noisy mag 1.5 uT -> heading noise %.4f rad, cost %.3f -> %.3f, rmse %.2f -> %.2f deg\n",
              fit_noisy.params.mag_heading_noise_rad, fit_noisy.before.cost, fit_noisy.after.cost,
              *fit_noisy.orientation_rmse_before_deg, *fit_noisy.orientation_rmse_after_deg);
  CHECK(fit_quiet.after.cost < fit_quiet.before.cost);
  CHECK(fit_noisy.after.cost < fit_noisy.before.cost);
  // The field's own noise is no longer the tuned floor's to carry: the filter learns it
  // (RobustUkf learnTurnNoise; test_mag_model.cpp checks it follows the sensor) and adds it to
  // the heading noise. What the fit must give is consistency: mean mag NIS near its 1 dof.
  CHECK(fit_noisy.after.whole.mag.mean == doctest::Approx(1.0).epsilon(0.3));
  CHECK(tuning::tunedNoiseValue(fit_noisy.params, tuning::TunedNoise::kMagHeadingNoise) == fit_noisy.params.mag_heading_noise_rad);
  CHECK(std::string(tuning::tunedNoiseName(tuning::TunedNoise::kMagHeadingNoise)) == "mag_heading_noise_rad");
  const auto again = tuning::autoTune(noisy, tracking, params);
  CHECK(again.params.mag_heading_noise_rad == fit_noisy.params.mag_heading_noise_rad);
  CHECK(again.params.accel_direction_noise == fit_noisy.params.accel_direction_noise);
  CHECK(again.evaluations == fit_noisy.evaluations);
}

TEST_CASE("auto-tune rejects bad params and a recording that is too short, naming them") {
  ArmTrackingParams tracking;
  tuning::AutoTuneParams params;
  params.range_factor = 1.0;
  CHECK_THROWS_WITH_AS(tuning::autoTune(simulatedRecording(0.2, 1), tracking, params), doctest::Contains("range_factor"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(tuning::autoTune(ArmRecording{}, tracking, {}), doctest::Contains("0 samples"), std::invalid_argument);
}

}  // namespace armtracker
