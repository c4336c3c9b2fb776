// The paced sources: the simulator loops with a restart per loop, its person follows the
// calibration wizard's cues (continuously) until every step passes, a replay follows speed,
// pause and seek (a seek replays from the start unpaced), and a replay through the pipeline
// gives the batch tracker's states.
#include <doctest/doctest.h>

#include <algorithm>
#include <thread>

#include "armtracker/calibration/wizard.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/sample_source.hpp"

using namespace armtracker;
using namespace armtracker::pipeline;
using namespace std::chrono_literals;

namespace {

ArmRecording recordingOf(double seconds, unsigned seed) {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kGivingDirections;
  spec.duration_s = seconds;
  spec.seed = seed;
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, ArmGeometry{}, seconds, seed));
}

// The next sample, skipping kIdle (not yet due); fails the test after `limit`.
RawSample nextSample(SampleSource& source, std::chrono::milliseconds limit = 2000ms) {
  RawSample s;
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline) {
    if (source.next(s, 20ms) == SourceResult::kSample) return s;
  }
  FAIL("no sample within the limit");
  return s;
}

}  // namespace

TEST_CASE("SimulatorSource with seconds = 0 loops: a restart per loop, time keeps increasing") {
  SimulatorSourceParams params;
  params.motion.duration_s = 1.0;  // loops of 101 samples
  params.seconds = 0.0;
  params.speed = 100.0;
  SimulatorSource source(params);
  double previous_t_s = -1.0;
  std::vector<std::uint64_t> restarts;
  for (int i = 0; i < 250; ++i) {
    const RawSample s = nextSample(source);
    CHECK(s.index == static_cast<std::uint64_t>(i));
    CHECK(s.imu.t_s > previous_t_s);
    CHECK(s.pot_counts.has_value());
    previous_t_s = s.imu.t_s;
    if (s.restart) restarts.push_back(s.index);
  }
  CHECK(restarts == std::vector<std::uint64_t>{0, 101, 202});
  SimulatorSourceParams bad = params;
  bad.speed = 0.0;
  CHECK_THROWS_WITH_AS(SimulatorSource{bad}, doctest::Contains("speed"), std::invalid_argument);
}

TEST_CASE("SimulatorSource: the person follows the wizard's instructions until every sensor step passes (seeds 1-3)") {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    SimulatorSourceParams params;
    params.motion.seed = seed;
    params.speed = 100.0;
    auto person = std::make_shared<SimulatedPersonControl>();
    SimulatorSource source(params, person);
    calibration::CalibrationWizard wizard;
    // The user opens the wizard while the arm is in the free motion (after its T-pose, mid-move
    // for these seeds' start times), picks the arm and the lengths, then on each sensor step
    // presses Begin once the figure stands still in the asked pose, and Next once it passed.
    const double open_s = 5.0 + 1.7 * seed;
    double t_s = 0.0;
    while (t_s < open_s) t_s = nextSample(source).imu.t_s;
    wizard.setSide(ArmSide::kRight);
    wizard.next();
    wizard.setMeasuredSegments(0.30, 0.25);
    wizard.next();
    std::vector<std::string> failures;
    double mag_begin_s = 0.0, mag_s = 0.0, mag_coverage = 0.0;
    while (wizard.step() != calibration::WizardStep::kDone && t_s < open_s + 120.0) {
      const RawSample s = nextSample(source);
      t_s = s.imu.t_s;
      REQUIRE(s.truth.has_value());
      wizard.feed(s.imu, s.pot_counts);  // what ViewerSession::feedWizard hands it
      const sim::PersonCue cue = sim::cueForWizard(wizard);
      person->setCue(cue);               // what ViewerSession::views sets every frame
      if (wizard.phase() == calibration::StepPhase::kWaiting && person->following() == cue && person->settled()) {
        wizard.begin();
        if (wizard.step() == calibration::WizardStep::kMagnetometer) mag_begin_s = t_s;
      } else if (wizard.phase() == calibration::StepPhase::kPassed) {
        if (wizard.step() == calibration::WizardStep::kMagnetometer) {
          mag_s = t_s - mag_begin_s;
          mag_coverage = wizard.magFit()->coverage_fraction;
        }
        wizard.next();
      } else if (wizard.phase() == calibration::StepPhase::kFailed) {
        failures.push_back(std::string(calibration::wizardStepName(wizard.step())) + ": " + wizard.message());
        wizard.begin();
      }
    }
    MESSAGE("seed " << seed << ": the whole wizard took " << t_s - open_s << " s of source time; the magnetometer "
                    << mag_s << " s to " << 100.0 * mag_coverage << " % coverage");
    CHECK(failures.empty());
    for (const std::string& f : failures) MESSAGE(f);
    CHECK(wizard.complete());
    // The steps' own lengths: pot 2 x 1 s, gyro 3 s, T-pose 3 s, the turns until 60 % coverage,
    // plus the moves between poses; 60 s is the magnetometer step's own limit alone.
    CHECK(t_s - open_s < 60.0);
    // The results are the simulated sensor's: its pot maps 0 and 90 degrees, the field is 48 uT.
    REQUIRE(wizard.profile().potentiometer);
    REQUIRE(wizard.profile().magnetometer);
    CHECK(wizard.profile().magnetometer->field_norm_ut == doctest::Approx(48.0).epsilon(0.05));  // noise, soft iron 1 %
  }
}

TEST_CASE("SimulatorSource: cue changes keep the truth continuous and suspend the loops (seed 2)") {
  SimulatorSourceParams params;
  params.motion.seed = 2;
  params.motion.duration_s = 8.0;  // loops of 8 s: a cue held longer must not be cut by one
  params.speed = 100.0;
  auto person = std::make_shared<SimulatedPersonControl>();
  SimulatorSource source(params, person);
  // Cues given mid-move (6.3 s: the motion runs from 5 s on) and mid-turn.
  const std::vector<std::pair<double, sim::PersonCue>> script = {
      {6.3, sim::PersonCue::kTPose},      {9.0, sim::PersonCue::kTurnEveryWay}, {14.1, sim::PersonCue::kElbowFlexed},
      {17.0, sim::PersonCue::kHoldStill}, {18.0, sim::PersonCue::kTurnEveryWay}, {21.7, sim::PersonCue::kFreeMotion}};
  std::size_t next_cue = 0;
  std::optional<RawSample> previous;
  double max_step_deg = 0.0, max_elbow_step_deg = 0.0, max_accel_mps2 = 0.0;
  std::vector<double> restarts_s;
  while (true) {
    const RawSample s = nextSample(source);
    if (s.imu.t_s > 40.0) break;
    if (next_cue < script.size() && s.imu.t_s >= script[next_cue].first) person->setCue(script[next_cue++].second);
    if (s.restart) restarts_s.push_back(s.imu.t_s);
    max_accel_mps2 = std::max(max_accel_mps2, s.imu.accel_sensor_mps2.norm());
    if (previous && !s.restart) {
      max_step_deg = std::max(max_step_deg, so3::angleBetween(previous->truth->q_G_from_upperarm, s.truth->q_G_from_upperarm) * kDegPerRad);
      max_elbow_step_deg = std::max(max_elbow_step_deg, std::abs(s.truth->elbow_rad - previous->truth->elbow_rad) * kDegPerRad);
    }
    previous = s;
  }
  MESSAGE("largest step between samples: upper arm " << max_step_deg << " deg, elbow " << max_elbow_step_deg
                                                     << " deg; largest |accel| " << max_accel_mps2 << " m/s^2");
  // A person's arm turns at most a few hundred deg/s: <= 3 deg per 10 ms sample. A jump to a
  // cue's pose would be tens of degrees, and a move cut short (a step in velocity) a spike in
  // the accelerometer far above 3 g (the free motion's own peaks are below 1.5 g).
  CHECK(max_step_deg < 3.0);
  CHECK(max_elbow_step_deg < 3.0);
  CHECK(max_accel_mps2 < 3.0 * kStandardGravityMps2);
  // Restarts: the start; none while the cues ran (from at most 9 s to 21.7 s, longer than a
  // loop); one once the free motion starts again from its T-pose after the last cue (the
  // reaction, the move under way, the move to the T-pose: a few s), then a loop (8 s) later.
  REQUIRE(restarts_s.size() >= 3);
  CHECK(restarts_s[0] == 0.0);
  const auto after_cues = std::find_if(restarts_s.begin(), restarts_s.end(), [](double t) { return t > 9.0; });
  REQUIRE(after_cues + 1 < restarts_s.end());
  CHECK(*after_cues > 22.2);
  CHECK(*after_cues < 28.0);
  CHECK(*(after_cues + 1) - *after_cues == doctest::Approx(8.01));  // 801 samples per loop
  CHECK(person->following() == sim::PersonCue::kFreeMotion);
}

TEST_CASE("ReplaySource: real-time pace, pause, seek and the end of the recording") {
  const ArmRecording recording = recordingOf(3.0, 1);
  auto control = std::make_shared<ReplayControl>();
  ReplaySource source(recording, "reach.csv", control);
  CHECK(control->duration_s() == doctest::Approx(3.0));
  RawSample s = nextSample(source);
  CHECK(s.restart);
  CHECK(s.imu.t_s == recording.samples[0].t_s);
  // Real time: 10 samples of 10 ms take about 100 ms (at least 80: sleeping never returns
  // early; the bound below only says it is paced at all).
  const auto start = Clock::now();
  for (int i = 0; i < 10; ++i) s = nextSample(source);
  CHECK(Clock::now() - start >= 80ms);
  CHECK_FALSE(s.restart);

  control->setPaused(true);
  CHECK(source.next(s, 30ms) == SourceResult::kIdle);
  control->setPaused(false);

  // Seek to 2 s: the replay starts again (restart) and delivers 0 … 2 s at once.
  control->seek(2.0);
  const auto seek_start = Clock::now();
  s = nextSample(source);
  CHECK(s.restart);
  CHECK(s.imu.t_s == recording.samples[0].t_s);
  for (int i = 0; i < 200; ++i) s = nextSample(source);
  CHECK(s.imu.t_s == doctest::Approx(2.0));
  CHECK(Clock::now() - seek_start < 1500ms);  // unpaced, not the 2 s of real time
  CHECK(control->position_s() == doctest::Approx(2.0));

  control->setSpeed(100.0);
  std::size_t rest = 0;
  for (SourceResult r; (r = source.next(s, 50ms)) != SourceResult::kEnd;) rest += r == SourceResult::kSample;
  CHECK(rest == 100);  // 2.01 … 3.00
}

TEST_CASE("ReplaySource: a seek while paused is carried out (the state at the target shows), then it waits") {
  const ArmRecording recording = recordingOf(3.0, 1);
  auto control = std::make_shared<ReplayControl>();
  ReplaySource source(recording, "reach.csv", control);
  RawSample s = nextSample(source);
  control->setPaused(true);
  CHECK(source.next(s, 30ms) == SourceResult::kIdle);
  control->seek(1.5);
  std::size_t delivered = 0;
  for (SourceResult r; (r = source.next(s, 30ms)) == SourceResult::kSample;) ++delivered;
  CHECK(delivered == 151);  // 0 … 1.5 s, unpaced, while paused
  CHECK(s.imu.t_s == doctest::Approx(1.5));
  CHECK(control->position_s() == doctest::Approx(1.5));
  CHECK(source.next(s, 30ms) == SourceResult::kIdle);  // and then it waits at the target
  // A second seek while still paused, back to 0.5 s: carried out as well.
  control->seek(0.5);
  delivered = 0;
  for (SourceResult r; (r = source.next(s, 30ms)) == SourceResult::kSample;) ++delivered;
  CHECK(delivered == 51);
  CHECK(control->position_s() == doctest::Approx(0.5));
  // Play: it continues from the target at real time.
  control->setPaused(false);
  s = nextSample(source);
  CHECK(s.imu.t_s == doctest::Approx(0.51));
  CHECK_FALSE(s.restart);
}

TEST_CASE("Pipeline over a replay gives trackRecording's states, and a looping replay restarts the tracking") {
  const ArmRecording recording = recordingOf(4.0, 2);
  // The batch run to match is the live tracker's pass alone, without what hindsight adds.
  ArmTrackingParams causal;
  causal.hindsight = false;
  const ArmTrack batch = trackRecording(recording, causal);
  auto control = std::make_shared<ReplayControl>();
  control->setSpeed(50.0);
  std::vector<ArmState> states;
  PipelineParams params;
  params.on_state = [&](const ArmState& st, const RawSample&) { states.push_back(st); };
  Pipeline pipe(params, [&] { return std::make_unique<ReplaySource>(recording, "rec", control); });
  pipe.start();
  for (int i = 0; i < 500 && !pipe.finished(); ++i) std::this_thread::sleep_for(5ms);
  pipe.stop();
  REQUIRE(pipe.finished());
  REQUIRE(states.size() == recording.samples.size());
  std::size_t tracked = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].status != TrackingStatus::kTracking) continue;
    ++tracked;
    CHECK(so3::angleBetween(states[i].q_G_from_upperarm, batch.q_G_from_upperarm[i]) < 1e-7);
  }
  CHECK(tracked == states.size() - 200);  // the 2 s T-pose window at 100 Hz

  // Looping: the second pass starts a new T-pose window (initialising again).
  states.clear();
  Pipeline looping(params, [&] { return std::make_unique<ReplaySource>(recording, "rec", control, true); });
  looping.start();
  for (int i = 0; i < 1000 && looping.stats().samples < 2 * recording.samples.size() + 10; ++i) std::this_thread::sleep_for(5ms);
  looping.stop();
  REQUIRE(states.size() > recording.samples.size() + 10);
  const std::size_t n = recording.samples.size();
  CHECK(states[n - 1].status == TrackingStatus::kTracking);
  CHECK(states[n].status == TrackingStatus::kInitialising);
  CHECK(states[n].t_s > states[n - 1].t_s);
}

TEST_CASE("ReplaySource: a missing or unusable recording is refused with its name") {
  CHECK_THROWS_WITH(ReplaySource("/nonexistent/rec.csv", nullptr), doctest::Contains("/nonexistent/rec.csv"));
  ArmRecording no_elbow = recordingOf(1.0, 1);
  no_elbow.pot_raw.clear();
  CHECK_THROWS_WITH_AS(ReplaySource(no_elbow, "imu-only.csv", nullptr), doctest::Contains("imu-only.csv: no elbow_deg or pot_raw"),
                       std::invalid_argument);
}
