// The threaded pipeline: the live tracker equals the batch tracker, the seqlock and history
// ring hand over intact states under concurrent readers, the supervisor restarts a failing
// worker, and states published without a sample (link lost, failed) reach on_status.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>
#include <thread>

#include "armtracker/math/so3.hpp"
#include "armtracker/pipeline/live_arm_tracker.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/tpose_window_search.hpp"

using namespace armtracker;
using namespace armtracker::pipeline;

namespace {

ArmRecording simulatedRecording(double seconds, unsigned seed) {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kReachForward;
  spec.duration_s = seconds;
  spec.seed = seed;
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, ArmGeometry{}, seconds, seed));
}

RawSample rawFromRecording(const ArmRecording& recording, std::size_t i) {
  RawSample s;
  s.index = i;
  s.imu = recording.samples[i];
  s.pot_counts = static_cast<double>(recording.pot_raw[i]);
  return s;
}

// A state whose every field is derived from k, so a torn copy (fields of two writes) is
// detectable.
ArmState stateFor(std::uint64_t k) {
  ArmState s;
  const double x = static_cast<double>(k);
  s.sample_counter = k;
  s.t_s = x * 0.01;
  s.status = TrackingStatus::kTracking;
  s.q_G_from_upperarm = Eigen::Quaterniond(x, x + 1, x + 2, x + 3);
  s.q_enu_from_imu = Eigen::Quaterniond(x + 4, x + 5, x + 6, x + 7);
  s.elbow_rad = x + 8;
  s.elbow_G_m = Eigen::Vector3d(x + 9, x + 10, x + 11);
  s.wrist_G_m = Eigen::Vector3d(x + 12, x + 13, x + 14);
  s.arrival_time = Clock::time_point(Clock::duration(static_cast<Clock::rep>(k)));
  s.publish_time = Clock::time_point(Clock::duration(static_cast<Clock::rep>(k + 15)));
  return s;
}

bool consistent(const ArmState& s) {
  const double x = static_cast<double>(s.sample_counter);
  return s.t_s == x * 0.01 && s.q_G_from_upperarm.w() == x && s.q_G_from_upperarm.z() == x + 3 &&
         s.q_enu_from_imu.w() == x + 4 && s.q_enu_from_imu.z() == x + 7 && s.elbow_rad == x + 8 &&
         s.elbow_G_m.z() == x + 11 && s.wrist_G_m.x() == x + 12 && s.wrist_G_m.z() == x + 14 &&
         s.arrival_time.time_since_epoch().count() == static_cast<Clock::rep>(s.sample_counter) &&
         s.publish_time.time_since_epoch().count() == static_cast<Clock::rep>(s.sample_counter + 15);
}

}  // namespace

TEST_CASE("LiveArmTracker gives trackRecording's states once the T-pose window is over") {
  const ArmRecording recording = simulatedRecording(8.0, 3);
  // The batch run to match is the live tracker's pass alone, without what hindsight adds.
  ArmTrackingParams params;
  params.hindsight = false;
  const ArmTrack batch = trackRecording(recording, params);
  LiveArmTracker live(params);
  std::size_t initialising = 0;
  double worst_rad = 0.0, worst_m = 0.0;
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const ArmState s = live.update(rawFromRecording(recording, i));
    if (s.status == TrackingStatus::kInitialising) {
      ++initialising;
      continue;
    }
    REQUIRE(s.status == TrackingStatus::kTracking);
    worst_rad = std::max(worst_rad, so3::angleBetween(s.q_G_from_upperarm, batch.q_G_from_upperarm[i]));
    worst_m = std::max(worst_m, (s.wrist_G_m - batch.wrist_G_m[i]).norm());
    CHECK(s.elbow_rad == batch.elbow_rad[i]);
  }
  // The window is 2 s at 100 Hz: samples 0..199 are initialising, 200 (t = 2 s) fixes G.
  CHECK(initialising == 200);
  // Same operations in the same order: only the last bits may differ (angleBetween's acos).
  CHECK(worst_rad < 1e-7);
  CHECK(worst_m < 1e-12);

  // reset() is a new run: the same samples again give the same states.
  live.reset();
  ArmState last;
  for (std::size_t i = 0; i < recording.samples.size(); ++i) last = live.update(rawFromRecording(recording, i));
  CHECK(so3::angleBetween(last.q_G_from_upperarm, batch.q_G_from_upperarm.back()) < 1e-7);
}

TEST_CASE("a live run joined 1 s into the 3 s T-pose finds it, and its elbow is within 2 mm of tracking the whole recording") {
  // The case of a tracker streaming while the viewer connects late: shoulder abduction, seed 2,
  // 30 s. Live sees the samples from 1 s on: 2 s of T-pose, just the window. Batch tracks the
  // whole recording as `armtracker track` does, hindsight included.
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kShoulderAbduction;
  spec.duration_s = 30.0;
  spec.seed = 2;
  const ArmRecording recording =
      sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, ArmGeometry{}, spec.duration_s, spec.seed));
  const ArmTrackingParams params;
  const ArmTrack batch = trackRecording(recording, params);
  LiveArmTracker live(params);
  std::size_t first = 0;
  while (recording.samples[first].t_s < 1.0) ++first;
  double sum_m = 0.0, worst_m = 0.0;
  std::size_t tracked = 0;
  double reference_t_s = -1.0;
  for (std::size_t i = first; i < recording.samples.size(); ++i) {
    const ArmState s = live.update(rawFromRecording(recording, i));
    if (s.status != TrackingStatus::kTracking) continue;
    if (reference_t_s < 0.0) reference_t_s = s.t_s;
    const double d = (s.elbow_G_m - batch.elbow_G_m[i]).norm();
    sum_m += d;
    worst_m = std::max(worst_m, d);
    ++tracked;
  }
  REQUIRE(tracked > 2500);
  const double mean_m = sum_m / static_cast<double>(tracked);
  MESSAGE("late join: G at " << reference_t_s << " s, elbow vs batch mean " << mean_m * 1e3 << " mm, worst "
                             << worst_m * 1e3 << " mm");
  CHECK(reference_t_s <= 3.05);  // the T-pose's own window, not a later one
  CHECK(mean_m < 2e-3);
  CHECK(worst_m < 6e-3);
}

TEST_CASE("LiveArmTracker with accmag init tracks from the first sample, in ENU") {
  const ArmRecording recording = simulatedRecording(3.0, 4);
  ArmTrackingParams params;
  params.init = InitMode::kAccMag;
  const ArmTrack batch = trackRecording(recording, params);
  LiveArmTracker live(params);
  const ArmState first = live.update(rawFromRecording(recording, 0));
  CHECK(first.status == TrackingStatus::kTracking);
  CHECK(so3::angleBetween(first.q_G_from_upperarm, batch.q_G_from_upperarm[0]) < 1e-7);
}

// The T-pose guard (tracking/tpose_window_search.hpp, TPoseWindowSearch): G comes from the first still,
// near-horizontal window, live and batch alike, and a run without one is never tracked.
namespace {

constexpr double kDeg = kRadPerDeg;

ArmRecording viaPoseRecording(std::vector<sim::ViaPose> via, double seconds, unsigned seed) {
  return sim::toRecording(
      sim::simulate(sim::ArmTrajectory(std::move(via)), sim::SensorModelParams{}, ArmGeometry{}, seconds, seed));
}

// 4 s of arm motion (a forward swing up and down and out), the still T-pose from 4 s to 8 s,
// then a forward flexion to 97° held from 9.5 s to 11 s: the clinic's case, where a G taken from
// the first 2 s read that reach as about 0°.
ArmRecording motionThenTPose(unsigned seed) {
  const sim::JointPose tpose{0.0, 90.0 * kDeg, 0.0, 5.0 * kDeg};
  const sim::JointPose reach{90.0 * kDeg, 97.0 * kDeg, 0.0, 5.0 * kDeg};
  return viaPoseRecording({{0.0, {90.0 * kDeg, 30.0 * kDeg, 0.0, 20.0 * kDeg}},
                           {1.3, {90.0 * kDeg, 110.0 * kDeg, 0.0, 40.0 * kDeg}},
                           {2.6, {30.0 * kDeg, 50.0 * kDeg, 10.0 * kDeg, 10.0 * kDeg}},
                           {4.0, tpose},
                           {8.0, tpose},
                           {9.5, reach},
                           {11.0, reach}},
                          12.0, seed);
}

}  // namespace

TEST_CASE("after a moving start, live and batch take G from the still T-pose at 4 s and agree sample by sample") {
  const ArmRecording recording = motionThenTPose(11);
  ArmTrackingParams params;
  params.hindsight = false;  // the live tracker's pass alone, as live
  const ArmTrack batch = trackRecording(recording, params);
  // The T-pose is reached at rest at 4 s, so the first still window ends near 6 s: up to
  // 0.3 s sooner, as the minimum-jerk approach's last tenths move less than the tremor limits
  // allow, and never before the swing's end at 2.6 s + 2 s.
  const double reference_t_s = batch.t_s[batch.reference_index];
  CHECK(reference_t_s >= 5.7);
  CHECK(reference_t_s <= 6.3);

  LiveArmTracker live(params);
  std::size_t moving = 0;
  double worst_rad = 0.0, worst_m = 0.0;
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const ArmState s = live.update(rawFromRecording(recording, i));
    if (i < batch.reference_index) {
      REQUIRE(s.status == TrackingStatus::kInitialising);
      if (s.tpose_status == calibration::TPoseWindowStatus::kMoving) ++moving;
      continue;
    }
    REQUIRE(s.status == TrackingStatus::kTracking);
    CHECK(s.tpose_status == calibration::TPoseWindowStatus::kOk);
    worst_rad = std::max(worst_rad, so3::angleBetween(s.q_G_from_upperarm, batch.q_G_from_upperarm[i]));
    worst_m = std::max(worst_m, (s.wrist_G_m - batch.wrist_G_m[i]).norm());
  }
  // Windows ending 2.5–6.5 s hold the swing: the live states said "moving" through them.
  CHECK(moving > 300);
  // As the still-start equality test: the same operations, only the last bits may differ.
  CHECK(worst_rad < 1e-7);
  CHECK(worst_m < 1e-12);

  // And G is the T-pose's: against the truth the upper arm's RMSE is under 4° from the reference on
  // (the 2° mounting error's part about the vertical is left without the lever-arm fit), and
  // the reach at 10 s is 97° of forward elevation, not the 0° a G from the swing gave.
  double sum_sq_deg2 = 0.0;
  std::size_t at_10_s = 0;
  for (std::size_t i = batch.reference_index; i < batch.t_s.size(); ++i) {
    const double error_deg = so3::angleBetween(batch.q_G_from_upperarm[i], recording.truth[i].q_G_from_upperarm) * kDegPerRad;
    sum_sq_deg2 += error_deg * error_deg;
    if (batch.t_s[i] <= 10.0) at_10_s = i;
  }
  const double rmse_deg = std::sqrt(sum_sq_deg2 / static_cast<double>(batch.t_s.size() - batch.reference_index));
  MESSAGE("upper arm RMSE from the reference on: " << rmse_deg << " deg");
  CHECK(rmse_deg < 4.0);
  const Eigen::Vector3d humerus_G = batch.q_G_from_upperarm[at_10_s] * Eigen::Vector3d::UnitX();
  const double elevation_deg = std::acos(std::clamp(-humerus_G.z(), -1.0, 1.0)) * kDegPerRad;  // 0 = hanging
  MESSAGE("elevation at 10 s: " << elevation_deg << " deg");
  CHECK(std::abs(elevation_deg - 97.0) < 5.0);
}

TEST_CASE("an arm held still but hanging is no T-pose: live keeps waiting with the reason, batch refuses it") {
  const sim::JointPose hanging{0.0, 0.0, 0.0, 5.0 * kDeg};
  const ArmRecording recording = viaPoseRecording({{0.0, hanging}, {8.0, hanging}}, 8.0, 5);
  ArmTrackingParams params;
  try {
    (void)trackRecording(recording, params);
    FAIL("a recording without a T-pose was tracked");
  } catch (const NoTPoseError& e) {
    const std::string what = e.what();
    CHECK(what.find("no still T-pose") != std::string::npos);
    CHECK(what.find("held still") != std::string::npos);
    CHECK(what.find("below horizontal") != std::string::npos);
  }
  LiveArmTracker live(params);
  ArmState last;
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    last = live.update(rawFromRecording(recording, i));
    REQUIRE(last.status == TrackingStatus::kInitialising);
  }
  CHECK(last.tpose_status == calibration::TPoseWindowStatus::kNotHorizontal);
  // Hanging is 90° below horizontal; the strap's 2° mounting error tilts it a little.
  CHECK(std::abs(last.upper_arm_elevation_rad * kDegPerRad + 90.0) < 4.0);
  const std::string reason = calibration::tposeWindowReason(last.tpose_status, last.upper_arm_elevation_rad);
  CHECK(reason.find("Raise the arm to the side, horizontal (now ") == 0);
  CHECK(reason.find("° below).") != std::string::npos);

  // accmag does not need a T-pose: the same recording tracks in ENU.
  params.init = InitMode::kAccMag;
  CHECK(trackRecording(recording, params).t_s.size() == recording.samples.size());
}

TEST_CASE("StateSlot: concurrent readers never see a torn state") {
  StateSlot slot;
  slot.write(stateFor(1));
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> reads{0}, torn{0}, backwards{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r) {
    readers.emplace_back([&] {
      std::uint64_t previous = 0;
      ArmState s;
      while (!stop.load()) {
        if (!slot.read(s)) continue;
        reads.fetch_add(1);
        if (!consistent(s)) torn.fetch_add(1);
        if (s.sample_counter < previous) backwards.fetch_add(1);
        previous = s.sample_counter;
      }
    });
  }
  // Write until the readers have done enough reads to matter (on a loaded machine they may
  // start late), with a bound so a broken reader cannot hang the test.
  for (std::uint64_t k = 2; (k < 200000 || reads.load() < 10000) && k < 100'000'000; ++k) slot.write(stateFor(k));
  stop.store(true);
  for (auto& t : readers) t.join();
  CHECK(reads.load() >= 10000);
  CHECK(torn.load() == 0);
  CHECK(backwards.load() == 0);
}

TEST_CASE("HistoryRing: snapshots are intact runs in push order, the newest last") {
  HistoryRing ring(64);
  std::vector<ArmState> out;
  CHECK(ring.snapshot(out, 10) == 0);
  for (std::uint64_t k = 1; k <= 10; ++k) ring.push(stateFor(k));
  REQUIRE(ring.snapshot(out, 4) == 4);
  CHECK(out.front().sample_counter == 7);
  CHECK(out.back().sample_counter == 10);
  for (std::uint64_t k = 11; k <= 100; ++k) ring.push(stateFor(k));  // wrapped
  REQUIRE(ring.snapshot(out, 1000) == 64);
  CHECK(out.front().sample_counter == 37);
  CHECK(out.back().sample_counter == 100);
  // 0.1 s at 0.01 s per state: the newest and the 10 before it.
  CHECK(ring.snapshotSeconds(out, 0.1 + 1e-9) == 11);

  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> snapshots{0}, bad{0};
  std::thread reader([&] {
    std::vector<ArmState> snap;
    while (!stop.load()) {
      ring.snapshot(snap, 64);
      snapshots.fetch_add(1);
      for (std::size_t i = 0; i < snap.size(); ++i) {
        if (!consistent(snap[i])) bad.fetch_add(1);
        if (i > 0 && snap[i].sample_counter <= snap[i - 1].sample_counter) bad.fetch_add(1);
      }
    }
  });
  for (std::uint64_t k = 101; (k < 300000 || snapshots.load() < 200) && k < 100'000'000; ++k) ring.push(stateFor(k));
  stop.store(true);
  reader.join();
  CHECK(snapshots.load() >= 200);
  CHECK(bad.load() == 0);
}

TEST_CASE("Pipeline over the simulator: states published, history consistent with latest") {
  PipelineParams params;
  params.history_capacity = 1000;
  SimulatorSourceParams sim_params;
  sim_params.motion.motion = sim::Motion::kShoulderAbduction;
  sim_params.seconds = 4.0;
  sim_params.speed = 20.0;  // 4 s of motion in 0.2 s of wall time
  Pipeline pipeline(params, [&] { return std::make_unique<SimulatorSource>(sim_params); });
  pipeline.start();
  std::vector<ArmState> history;
  std::uint64_t checks = 0;
  while (!pipeline.finished()) {
    const ArmState newest = pipeline.latest();
    pipeline.history(history, 1000);
    if (!history.empty() && newest.sample_counter > 0) {
      // The history, read after latest(), ends at or after the state latest() gave.
      CHECK(history.back().sample_counter >= newest.sample_counter);
      ++checks;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  pipeline.stop();
  const PipelineStats stats = pipeline.stats();
  CHECK(checks > 0);
  CHECK(stats.samples == 401);  // t = 0, 0.01, …, 4.00
  CHECK(pipeline.latest().sample_counter == 401);
  CHECK(pipeline.latest().status == TrackingStatus::kTracking);
  CHECK(stats.latency_p50_us > 0.0);
  CHECK(stats.latency_p99_us >= stats.latency_p50_us);
  pipeline.history(history, 1000);
  CHECK(history.size() == 401);
  for (std::size_t i = 1; i < history.size(); ++i) CHECK(history[i].sample_counter == history[i - 1].sample_counter + 1);
}

namespace {

// Sample k of an arm lying still, 100 Hz, as the test sources below deliver them.
RawSample stillSample(std::uint64_t k) {
  RawSample out;
  out.index = k;
  out.imu.t_s = 0.01 * static_cast<double>(k);
  out.imu.accel_sensor_mps2 = Eigen::Vector3d(0, 0, 9.81);
  out.imu.mag_sensor_ut = Eigen::Vector3d(0, 20, -40);
  out.pot_counts = 300.0;
  out.arrival_time = Clock::now();
  return out;
}

// A source that fails after a few samples, to exercise the supervisor.
class FailingSource final : public SampleSource {
 public:
  explicit FailingSource(std::atomic<int>& opened) { opened.fetch_add(1); }
  SourceResult next(RawSample& out, std::chrono::milliseconds) override {
    if (count_ == 5) throw std::runtime_error("simulated link failure");
    out = stillSample(count_++);
    return SourceResult::kSample;
  }
  LinkStats linkStats() const override { return LinkStats{}; }
  std::string describe() const override { return "failing test source"; }

 private:
  std::uint64_t count_ = 0;
};

}  // namespace

TEST_CASE("Pipeline supervisor restarts a failing worker, then gives up and reports it") {
  PipelineParams params;
  params.max_restarts = 2;
  params.restart_delay = std::chrono::milliseconds(1);
  std::atomic<int> failed_reports{0}, other_reports{0};
  params.on_status = [&](const ArmState& s) { (s.status == TrackingStatus::kFailed ? failed_reports : other_reports).fetch_add(1); };
  std::atomic<int> opened{0};
  Pipeline pipeline(params, [&] { return std::make_unique<FailingSource>(opened); });
  pipeline.start();
  for (int i = 0; i < 400 && pipeline.stats().status != TrackingStatus::kFailed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const PipelineStats stats = pipeline.stats();
  pipeline.stop();
  CHECK(opened.load() == 3);  // the first run and two restarts
  CHECK(stats.worker_restarts == 2);
  CHECK(stats.samples == 15);
  CHECK(stats.status == TrackingStatus::kFailed);
  CHECK(pipeline.latest().status == TrackingStatus::kFailed);
  CHECK(stats.last_error == "simulated link failure");
  CHECK(failed_reports.load() == 1);  // on_status, once, after the last worker
  CHECK(other_reports.load() == 0);
}

namespace {

// A tracker that sends a few samples, then falls silent (unplugged, out of range).
class FallsSilentSource final : public SampleSource {
 public:
  SourceResult next(RawSample& out, std::chrono::milliseconds timeout) override {
    if (count_ == 3) {
      std::this_thread::sleep_for(timeout);
      return SourceResult::kTimeout;
    }
    out = stillSample(count_++);
    return SourceResult::kSample;
  }
  LinkStats linkStats() const override { return LinkStats{}; }
  std::string describe() const override { return "silent test source"; }

 private:
  std::uint64_t count_ = 0;
};

}  // namespace

TEST_CASE("Pipeline on_status: the lost link is reported at every source timeout while no sample comes") {
  PipelineParams params;
  params.link_lost_after = std::chrono::milliseconds(50);
  std::atomic<int> samples{0}, lost_reports{0}, other_reports{0};
  std::atomic<std::uint64_t> last_counter{0};
  params.on_state = [&](const ArmState&, const RawSample&) { samples.fetch_add(1); };
  params.on_status = [&](const ArmState& s) {
    (s.status == TrackingStatus::kLinkLost ? lost_reports : other_reports).fetch_add(1);
    last_counter.store(s.sample_counter);
  };
  Pipeline pipeline(params, [] { return std::make_unique<FallsSilentSource>(); });
  pipeline.start();
  for (int i = 0; i < 400 && lost_reports.load() < 4; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  pipeline.stop();
  CHECK(samples.load() == 3);
  CHECK(lost_reports.load() >= 4);  // not once: a receiver learns it whenever it listens
  CHECK(other_reports.load() == 0);
  CHECK(last_counter.load() == 3);  // the last sample's state, frozen
  CHECK(pipeline.latest().status == TrackingStatus::kLinkLost);
}
