// Filter params submitted while the pipeline runs: applied between two samples, effective at
// once, and without a jump in the estimate.
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "armtracker/math/so3.hpp"
#include "armtracker/pipeline/live_arm_tracker.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tuning/nis.hpp"
#include "support/test_support.hpp"

namespace armtracker {

namespace {

std::vector<sim::SimSample> simulated(unsigned seed) {
  sim::MotionSpec motion;
  motion.duration_s = 12.0;
  motion.seed = seed;
  return sim::simulate(sim::ArmTrajectory(motion), sim::SensorModelParams{}, ArmGeometry{}, motion.duration_s, seed);
}

pipeline::RawSample raw(const sim::SimSample& s) {
  pipeline::RawSample r;
  r.imu = s.imu;
  r.pot_counts = s.pot_raw;
  return r;
}

}  // namespace

TEST_CASE("setFilterConfig keeps the estimate: the re-tuned run starts exactly where the old one was") {
  for (const char* filter : {"robust", "paper", "madgwick"}) {
    CAPTURE(filter);
    ArmTrackingParams params;
    params.filter_name = filter;
    pipeline::LiveArmTracker untouched(params), retuned(params);
    const auto samples = simulated(2);
    const std::size_t change = 600;  // 6 s: well after the T-pose window
    FilterConfig config = params.filters;
    config.robust.mag_heading_noise_rad *= 0.2;
    config.robust.accel_direction_noise *= 3.0;
    config.paper.accel_noise_mps2 *= 0.5;
    config.madgwick.beta_rad_s *= 2.0;
    double max_step_deg = 0.0, diff_after_change_deg = 0.0, diff_later_deg = 0.0;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i == change) retuned.setFilterConfig(config);
      const auto a = untouched.update(raw(samples[i]));
      const auto b = retuned.update(raw(samples[i]));
      if (i == change) diff_after_change_deg = test::angleDeg(a.q_G_from_upperarm, b.q_G_from_upperarm);
      if (i == samples.size() - 1) diff_later_deg = test::angleDeg(a.q_G_from_upperarm, b.q_G_from_upperarm);
      if (i > change - 50 && i < change + 50) max_step_deg = std::max(max_step_deg, test::angleDeg(previous, b.q_G_from_upperarm));
      previous = b.q_G_from_upperarm;
    }
    // One sample under the new params moves the estimate by a small fraction of a degree; a
    // filter restarted from scratch would be off by the whole initialisation error.
    CHECK(diff_after_change_deg < 0.2);
    // The motion turns the arm by up to ~2°/sample at 100 Hz; no extra jump at the change.
    CHECK(max_step_deg < 3.0);
    // And the new params do act: the two runs part afterwards.
    CHECK(diff_later_deg > 1e-6);
  }
}

TEST_CASE("submitFilterConfig while the pipeline runs: applied between samples, NIS responds, no jump") {
  pipeline::PipelineParams params;
  pipeline::SimulatorSourceParams sim;
  sim.motion.duration_s = 20.0;
  sim.motion.seed = 4;
  sim.speed = 5.0;  // 500 samples/s of source time: the test takes a few seconds
  pipeline::Pipeline pipe(params, [sim] { return std::make_unique<pipeline::SimulatorSource>(sim); });
  pipe.start();
  const auto wait_for = [&](auto&& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!done() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return done();
  };
  REQUIRE(wait_for([&] { return pipe.latest().sample_counter > 800; }));
  FilterConfig config;
  config.robust.mag_heading_noise_rad = 0.6 / 5.0;  // 25× the heading NIS
  const std::uint64_t version = pipe.submitFilterConfig(config);
  CHECK(version == 1);
  REQUIRE(wait_for([&] { return pipe.appliedFilterConfigVersion() == version; }));
  const std::uint64_t applied_at = pipe.latest().sample_counter;
  REQUIRE(wait_for([&] { return pipe.latest().sample_counter > applied_at + 600; }));
  pipe.stop();

  std::vector<pipeline::FilterDiagnosticsSample> diag;
  pipe.diagnostics(diag, 4096);
  std::vector<pipeline::ArmState> states;
  pipe.history(states, 4096);
  REQUIRE(diag.size() > 1000);
  std::vector<double> mag_before, mag_after;
  std::size_t switches = 0;
  for (std::size_t i = 1; i < diag.size(); ++i) {
    // Consecutive samples: the ring holds a run without gaps.
    CHECK(diag[i].sample_counter == diag[i - 1].sample_counter + 1);
    if (diag[i].config_version != diag[i - 1].config_version) ++switches;
    (diag[i].config_version == 0 ? mag_before : mag_after).push_back(diag[i].mag_nis);
  }
  CHECK(switches == 1);
  const double before = tuning::nisWindowStats(mag_before, 1).mean, after = tuning::nisWindowStats(mag_after, 1).mean;
  MESSAGE("mag NIS mean before " << before << ", after " << after);
  CHECK(after > 5.0 * before);  // 25× in theory; the gate and the estimate's response take some
  // No jump in q at the change: the largest step between consecutive states near the switch
  // stays below what the motion itself produces (≤ ~2°/sample at 100 Hz, medium speed).
  double max_step_deg = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (states[i].sample_counter != states[i - 1].sample_counter + 1 || states[i].status != pipeline::TrackingStatus::kTracking ||
        states[i - 1].status != pipeline::TrackingStatus::kTracking) {
      continue;
    }
    max_step_deg = std::max(max_step_deg, test::angleDeg(states[i - 1].q_G_from_upperarm, states[i].q_G_from_upperarm));
  }
  CHECK(max_step_deg < 3.0);
}

TEST_CASE("a bad submitted config is rejected at once, naming the field, the running one stays") {
  pipeline::PipelineParams params;
  pipeline::Pipeline pipe(params, [] { return std::make_unique<pipeline::SimulatorSource>(pipeline::SimulatorSourceParams{}); });
  FilterConfig config;
  config.robust.mag_heading_noise_rad = -1.0;
  CHECK_THROWS_WITH_AS(pipe.submitFilterConfig(config), doctest::Contains("mag_heading_noise_rad"), std::invalid_argument);
  CHECK(pipe.appliedFilterConfigVersion() == 0);
}

}  // namespace armtracker
