// The viewer's hook: pipeline::SharedExerciseSession fed by the live pipeline
// (worker thread, on_state) from a replayed simulated recording scores the same as the
// headless path (trackRecording), so live, virtual-device and replay sessions agree.
#include <doctest/doctest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "armtracker/pipeline/shared_exercise_session.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "exercise/sim_support.hpp"

namespace ex = armtracker::exercise;
namespace pl = armtracker::pipeline;

TEST_CASE("live pipeline: a session fed per published state matches the headless score") {
  const auto run = armtracker::test::simulateMotion(armtracker::sim::Motion::kElbowFlexionExtension, 16.0, 4);
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kRangeOfMotion;
  config.movement = ex::RomMovement::kElbowFlexion;
  pl::SharedExerciseSession live_session(config);
  pl::PipelineParams params;
  params.on_state = [&live_session](const pl::ArmState& s, const pl::RawSample&) { live_session.update(s); };
  auto control = std::make_shared<pl::ReplayControl>();
  control->setSpeed(100.0);  // the fastest pace: 16 s of recording in 0.16 s
  pl::Pipeline live(params, [&] { return std::make_unique<pl::ReplaySource>(run.recording, "elbow", control); });
  live.start();
  // Generous for a loaded 2-core machine; the run itself takes ~0.2 s.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!live.finished() && std::chrono::steady_clock::now() < give_up) {
    // What a frame reads while the worker updates (the race ThreadSanitizer builds look for).
    live_session.overlay();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  live.stop();
  REQUIRE(live.finished());

  const ex::ExerciseSummary headless = armtracker::test::runTracked(run.recording, config).summary();
  const ex::ExerciseSummary streamed = live_session.snapshot().summary();
  // The pipeline's T-pose window ends on the same 2 s as the headless skip: ±1 sample.
  CHECK(std::abs(streamed.samples - headless.samples) <= 1);
  CHECK(streamed.repetitions == headless.repetitions);
  CHECK(streamed.repetitions >= 4);
  // Same filter on the same samples: the maxima agree to well within the 3° ROM tolerance.
  CHECK(std::abs(streamed.rom.elbow_flexion_max_deg - headless.rom.elbow_flexion_max_deg) < 0.5);
}
