// The yaw reset live (docs/tracking.md, "Yaw reset"): a sample marked yaw_reset turns G in the
// live tracker exactly as the recording's reset does in trackRecording; the pipeline marks the
// next sample when asked; the recorder writes the reset so that the recording tracks the same.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/recorder.hpp"
#include "armtracker/pipeline/live_arm_tracker.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/record_row.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/tracking/output_frame.hpp"
#include "support/turned_tpose.hpp"

using namespace armtracker;
using namespace armtracker::pipeline;

namespace {

RawSample rawSample(const ArmRecording& recording, std::size_t i, bool yaw_reset) {
  RawSample s;
  s.index = i;
  s.imu = recording.samples[i];
  s.pot_counts = static_cast<double>(recording.pot_raw[i]);
  s.yaw_reset = yaw_reset;
  return s;
}

}  // namespace

TEST_CASE("yaw reset live: LiveArmTracker and trackRecording agree sample by sample with a reset, and its state says so") {
  ArmRecording recording = test::turnedTPoseRecording(8);
  ArmTrackingParams params;
  params.hindsight = false;  // the live tracker's pass alone, as live
  recording.yaw_reset_t_s = {test::kTurnedTPoseResetS};
  const std::size_t k = yawResetSamples(recording).front();
  const ArmTrack batch = trackRecording(recording, params);
  REQUIRE(batch.yaw_reset_indices == std::vector<std::size_t>{k});

  LiveArmTracker live(params);
  double worst_rad = 0.0, worst_m = 0.0;
  // A reset asked for while the T-pose is still being measured does nothing (batch: the same).
  const std::size_t early = 100;
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const ArmState s = live.update(rawSample(recording, i, i == k || i == early));
    if (i < batch.reference_index) {
      REQUIRE(s.status == TrackingStatus::kInitialising);
      CHECK(s.yaw_resets == 0);
      CHECK_FALSE(s.yaw_reset);
      continue;
    }
    REQUIRE(s.status == TrackingStatus::kTracking);
    CHECK(s.yaw_reset == (i == k));
    CHECK(s.yaw_resets == (i >= k ? 1u : 0u));
    if (i >= k) CHECK(s.last_yaw_reset_t_s == recording.samples[k].t_s);
    worst_rad = std::max(worst_rad, so3::angleBetween(s.q_G_from_upperarm, batch.q_G_from_upperarm[i]));
    worst_m = std::max(worst_m, (s.wrist_G_m - batch.wrist_G_m[i]).norm());
  }
  // Same operations in the same order (OutputFrame): only the last bits, angleBetween's acos.
  CHECK(worst_rad < 1e-7);
  CHECK(worst_m < 1e-12);
  CHECK(std::abs(headingAboutVertical_rad(batch.q_G_from_upperarm[k])) < 1e-12);  // rounding only
}

TEST_CASE("yaw reset live: recorded by the recorder, read back and tracked, the recording gives the live states") {
  const ArmRecording source = test::turnedTPoseRecording(9);
  ArmTrackingParams params;
  params.hindsight = false;  // the live tracker's pass alone, as live
  const std::size_t k = static_cast<std::size_t>(test::kTurnedTPoseResetS * 100.0) + 7;  // any sample after G
  const auto file = std::filesystem::temp_directory_path() / "armtracker-yaw-reset-recorder.csv";
  std::vector<ArmState> states;
  {
    io::Recorder recorder(io::RecorderParams{.file = file});
    LiveArmTracker live(params);
    for (std::size_t i = 0; i < source.samples.size(); ++i) {
      const RawSample sample = rawSample(source, i, i == k);
      states.push_back(live.update(sample));
      recorder.append(recordRow(states.back(), sample));
    }
    recorder.close();
    REQUIRE_FALSE(recorder.status().failed);
  }
  const ArmRecording back = io::readArmRecording(file);
  std::filesystem::remove(file);
  REQUIRE(back.yaw_reset_t_s == std::vector<double>{source.samples[k].t_s});  // exactly
  const ArmTrack replayed = trackRecording(back, params);
  REQUIRE(replayed.yaw_reset_indices == std::vector<std::size_t>{k});
  double worst_rad = 0.0;
  for (std::size_t i = replayed.reference_index; i < states.size(); ++i) {
    worst_rad = std::max(worst_rad, so3::angleBetween(states[i].q_G_from_upperarm, replayed.q_G_from_upperarm[i]));
  }
  CHECK(worst_rad < 1e-7);  // as live against batch: the last bits only
}

TEST_CASE("yaw reset live: Pipeline::requestYawReset marks the next sample once, and the tracker re-aligns there") {
  ArmRecording recording = test::turnedTPoseRecording(10);
  PipelineParams params;
  params.tracking.lever_arm_alignment = false;
  std::vector<ArmState> published;
  std::mutex mutex;
  std::vector<bool> marked;
  params.on_state = [&](const ArmState& state, const RawSample& sample) {
    const std::lock_guard<std::mutex> lock(mutex);
    published.push_back(state);
    marked.push_back(sample.yaw_reset);
  };
  auto control = std::make_shared<ReplayControl>();
  control->setSpeed(4.0);
  Pipeline pipeline(params, [recording, control] { return std::make_unique<ReplaySource>(recording, "turned", control); });
  pipeline.start();
  // Into the turned T-pose (7 s of recording time), then a reset asked for twice before a sample.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (pipeline.latest().t_s < 8.5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  pipeline.requestYawReset();
  pipeline.requestYawReset();
  while (!pipeline.finished() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pipeline.stop();
  REQUIRE(pipeline.finished());
  const std::lock_guard<std::mutex> lock(mutex);
  REQUIRE(published.size() == recording.samples.size());
  std::size_t resets = 0, at = 0;
  for (std::size_t i = 0; i < published.size(); ++i) {
    CHECK(published[i].yaw_reset == marked[i]);
    if (published[i].yaw_reset) {
      ++resets;
      at = i;
    }
  }
  REQUIRE(resets == 1);
  CHECK(published[at].t_s > 8.5);
  CHECK(std::abs(headingAboutVertical_rad(published[at].q_G_from_upperarm)) < 1e-12);  // rounding only
  CHECK(published.back().yaw_resets == 1);
  // The same reset, given to the batch tracker at that sample's time, gives the same states.
  recording.yaw_reset_t_s = {published[at].t_s};
  const ArmTrack batch = trackRecording(recording, params.tracking);
  CHECK(so3::angleBetween(published.back().q_G_from_upperarm, batch.q_G_from_upperarm.back()) < 1e-7);
}
