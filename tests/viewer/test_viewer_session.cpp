// The app side of the panels without drawing: edits as the panels would return them, applied
// to a real pipeline replaying a real file.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <thread>
#include <vector>

#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/ui/config_store.hpp"
#include "armtracker/viewer/viewer_session.hpp"

namespace armtracker {

namespace {

std::filesystem::path writeRecording() {
  const std::filesystem::path file = std::filesystem::path(ARMTRACKER_BINARY_DIR) / "viewer-test-session-rec.csv";
  sim::MotionSpec motion;
  motion.duration_s = 10.0;
  motion.seed = 5;
  io::writeArmRecording(file, sim::toRecording(sim::simulate(sim::ArmTrajectory(motion), sim::SensorModelParams{}, ArmGeometry{},
                                                             motion.duration_s, 5)));
  return file;
}

template <class Done>
bool waitFor(Done&& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return done();
}

}  // namespace

TEST_CASE("session: replay controls, live tuning and truth errors reach the pipeline and come back in the views") {
  const auto file = writeRecording();
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  session.connect({ui::SourceKind::kReplay, file.string()}, true);
  REQUIRE(session.connected());
  REQUIRE(waitFor([&] { return session.pipeline().latest().sample_counter > 400; }));

  const ui::PanelViews& first = session.views();
  REQUIRE(first.recording.replay.has_value());
  CHECK(first.recording.replay->duration_s == doctest::Approx(10.0).epsilon(0.01));
  CHECK_FALSE(first.recording.recorder_available);
  CHECK(first.filter.auto_tune_available);
  // The recording has truth: one error per diagnostics sample.
  CHECK(first.filter.orientation_error_deg.size() == first.filter.diagnostics.size());
  CHECK(first.filter.wrist_error_cm.size() == first.filter.diagnostics.size());
  CHECK(first.device.stats.source.find("replay") != std::string::npos);

  ui::PanelEdits edits;
  edits.recording.speed = 4.0;
  edits.recording.paused = true;
  FilterConfig config;
  config.robust.mag_heading_noise_rad = 0.2;
  edits.filter.submit = config;
  session.apply(edits);
  const ui::PanelViews& after = session.views();
  CHECK(after.recording.replay->speed == 4.0);
  CHECK(after.recording.replay->paused);
  CHECK(after.filter.submitted_version == 1);
  CHECK(after.filter.config.robust.mag_heading_noise_rad == 0.2);
  // Paused: the worker idles between samples, where it takes the new config.
  CHECK(waitFor([&] { return session.pipeline().appliedFilterConfigVersion() == 1; }));

  // Auto-tune runs off the frame thread; its result is submitted like a slider's.
  ui::PanelEdits tune;
  tune.filter.auto_tune = true;
  session.apply(tune);
  CHECK_FALSE(session.views().filter.auto_tune_available);  // one at a time
  REQUIRE(waitFor([&] { return session.views().filter.status.find("auto-tune on the recording: ") == 0; }));
  INFO(session.views().filter.status);
  // The report names each noise by its slider's label, and gives the meter's statistic.
  CHECK(session.views().filter.status.find("mag heading noise [rad] 0.2 -> ") != std::string::npos);
  CHECK(session.views().filter.status.find("NIS over the last 10 s (as the meter): accel mean ") != std::string::npos);
  CHECK(session.views().filter.status.find("truth (not used by the fit): orientation RMSE") != std::string::npos);
  CHECK(session.views().filter.submitted_version == 2);
  const double tuned_heading_noise = session.views().filter.config.robust.mag_heading_noise_rad;
  CHECK(tuned_heading_noise != 0.2);

  SUBCASE("a reconnect keeps the tuned config") {
    ui::PanelEdits reconnect;
    reconnect.device.connect = ui::SourceRequest{ui::SourceKind::kReplay, file.string()};
    session.apply(reconnect);
    REQUIRE(session.connected());
    CHECK(session.views().filter.config.robust.mag_heading_noise_rad == tuned_heading_noise);
    CHECK(waitFor([&] { return session.pipeline().appliedFilterConfigVersion() == 1; }));
  }
  SUBCASE("disconnect, then a missing file: the device panel names it, nothing runs") {
    ui::PanelEdits off;
    off.device.disconnect = true;
    session.apply(off);
    CHECK_FALSE(session.connected());
    ui::PanelEdits bad;
    bad.device.connect = ui::SourceRequest{ui::SourceKind::kReplay, "/nonexistent/rec.csv"};
    session.apply(bad);
    CHECK_FALSE(session.connected());
    CHECK(session.views().device.error.find("/nonexistent/rec.csv") != std::string::npos);
  }
}

TEST_CASE("session: auto-tune's recording from the diagnostics ring is its last 30 s of raw readings, the pot where all have it") {
  // 41 s at 100 Hz, as the ring holds at most: each sample's readings carry its index.
  std::vector<pipeline::FilterDiagnosticsSample> ring(4100);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    pipeline::FilterDiagnosticsSample& d = ring[i];
    d.t_s = 100.0 + 0.01 * static_cast<double>(i);
    d.gyro_sensor_rad_s = {0.001 * static_cast<double>(i), 0.0, 0.0};
    d.accel_sensor_mps2 = {0.0, 9.8, static_cast<double>(i)};
    d.mag_sensor_ut = {20.0, 0.0, -static_cast<double>(i)};
    d.pot_counts = static_cast<double>(i % 4096);
    d.has_truth = true;
  }
  const ArmRecording window = viewer::recordingFromDiagnostics(ring, viewer::kAutoTuneWindow_s);
  REQUIRE(window.samples.size() == 3000);  // t in (newest - 30 s, newest]
  CHECK(window.samples.front().t_s == doctest::Approx(ring[1100].t_s));
  CHECK(window.samples.back().t_s == ring.back().t_s);
  CHECK(window.samples.front().accel_sensor_mps2.z() == 1100.0);
  CHECK(window.samples.back().mag_sensor_ut.z() == -4099.0);
  CHECK(window.samples.back().gyro_sensor_rad_s.x() == doctest::Approx(4.099));
  REQUIRE(window.pot_raw.size() == 3000);
  CHECK(window.pot_raw.back() == 4099 % 4096);
  CHECK(window.truth.empty());  // the live run's G is not this window's: no truth, and the fit reads none
  ring[2000].pot_counts = NAN;  // one sample without its pot: none of them has one then
  CHECK(viewer::recordingFromDiagnostics(ring, viewer::kAutoTuneWindow_s).pot_raw.empty());
  CHECK(viewer::recordingFromDiagnostics({}, viewer::kAutoTuneWindow_s).samples.empty());
}

TEST_CASE("session: auto-tune on the simulator just after connecting refuses, saying how many seconds it has and needs") {
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  session.connect({ui::SourceKind::kSimulator, {}}, true);
  REQUIRE(waitFor([&] { return session.pipeline().latest().sample_counter > 10; }));
  CHECK(session.views().filter.auto_tune_available);
  CHECK(session.views().filter.auto_tune_on == "the last 30 s");
  ui::PanelEdits tune;
  tune.filter.auto_tune = true;
  session.apply(tune);
  const std::string status = session.views().filter.status;
  INFO(status);
  CHECK(status.find("auto-tune needs 13 s of samples from the simulator and has ") == 0);
  CHECK(session.views().filter.submitted_version == 0);  // nothing tuned, nothing submitted
}

TEST_CASE("session: presets and profiles saved and loaded through the panels' edits, the recorder hook") {
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_BINARY_DIR) / "viewer-test-session-config";
  std::filesystem::remove_all(dir);
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "";
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  std::string started;
  int stops = 0;
  viewer::RecorderHooks hooks;
  hooks.start = [&](const std::string& f) { started = f; };
  hooks.stop = [&] {
    ++stops;
    return viewer::RecordingResult{true, "wrote 3 rows to take1.csv"};
  };
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{}, hooks);

  ui::PanelEdits tune;
  FilterConfig config;
  config.robust.accel_direction_noise = 0.05;
  tune.filter.submit = config;
  tune.filter.save_preset = "steady";
  session.apply(tune);
  CHECK(std::filesystem::exists(dir / "armtracker" / "presets" / "steady.json"));
  CHECK(session.views().filter.presets == std::vector<std::string>{"steady"});
  ui::PanelEdits reset;
  reset.filter.reset_defaults = true;
  session.apply(reset);
  CHECK(session.views().filter.config.robust.accel_direction_noise == FilterConfig{}.robust.accel_direction_noise);
  ui::PanelEdits load;
  load.filter.load_preset = "steady";
  session.apply(load);
  CHECK(session.views().filter.config.robust.accel_direction_noise == 0.05);

  ui::PanelEdits calibrate;
  calibrate.calibration.side = ArmSide::kLeft;
  calibrate.calibration.save_profile = "bob";
  session.apply(calibrate);
  CHECK(ui::loadProfile(ui::profilePath("bob")).geometry.side == ArmSide::kLeft);
  ui::PanelEdits bad_name;
  bad_name.calibration.save_profile = "../bob";
  session.apply(bad_name);
  CHECK(session.views().calibration.status.find("user name '../bob'") != std::string::npos);

  CHECK(session.views().recording.recorder_available);
  ui::PanelEdits record;
  record.recording.start_recording = "take1.csv";
  session.apply(record);
  CHECK(started == "take1.csv");
  CHECK(session.views().recording.recording);
  ui::PanelEdits stop;
  stop.recording.stop_recording = true;
  session.apply(stop);
  CHECK(stops == 1);
  CHECK_FALSE(session.views().recording.recording);
  CHECK(session.views().recording.status == "wrote 3 rows to take1.csv");
  CHECK_FALSE(session.views().recording.status_is_error);
  if (old_xdg) {
    ::setenv("XDG_CONFIG_HOME", saved_xdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_CONFIG_HOME");
  }
}

TEST_CASE("session: using a left-arm profile tracks (and, on the simulator, simulates) the left arm") {
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  session.connect({ui::SourceKind::kSimulator, {}}, true);
  REQUIRE(session.connected());
  CHECK(session.geometry().side == ArmSide::kRight);
  ui::PanelEdits left;
  left.calibration.side = ArmSide::kLeft;
  session.apply(left);
  ui::PanelEdits use;
  use.calibration.use_profile = true;
  session.apply(use);
  CHECK(session.geometry().side == ArmSide::kLeft);
  // The restarted tracking puts the elbow on the left (−x in G) once the T-pose is measured.
  REQUIRE(waitFor([&] { return session.pipeline().latest().status == pipeline::TrackingStatus::kTracking; }));
  const pipeline::ArmState state = session.pipeline().latest();
  CHECK(state.elbow_G_m.x() < -0.2);
  session.disconnect();
}

TEST_CASE("session: the wizard starts from the arm on the command line (--side left, its lengths)") {
  pipeline::PipelineParams params;
  params.tracking.geometry.side = ArmSide::kLeft;
  params.tracking.geometry.upper_arm_length_m = 0.33;
  viewer::ViewerSession session(params, pipeline::SimulatorSourceParams{});
  const calibration::CalibrationWizard* wizard = session.views().calibration.wizard;
  REQUIRE(wizard != nullptr);
  CHECK(wizard->profile().geometry.side == ArmSide::kLeft);
  CHECK(wizard->profile().geometry.upper_arm_length_m == doctest::Approx(0.33));
}

TEST_CASE("session: on the simulator the errors vs truth are the filter's real ones, and the wizard cues the person") {
  pipeline::SimulatorSourceParams sim;
  sim.motion.seed = 4;
  sim.speed = 10.0;  // 1000 samples per wall second
  viewer::ViewerSession session(pipeline::PipelineParams{}, sim);
  session.connect({ui::SourceKind::kSimulator, {}}, true);
  REQUIRE(session.connected());
  // 15-25 s of source time: tracking since the 5 s T-pose, in the first loop (30 s).
  REQUIRE(waitFor([&] { return session.pipeline().latest().sample_counter > 2500; }));
  const ui::FilterView& f = session.views().filter;
  REQUIRE_FALSE(f.diagnostics.empty());
  CHECK(f.diagnostics.back().has_truth);
  REQUIRE(f.orientation_error_deg.size() == f.diagnostics.size());
  std::vector<float> errors = f.orientation_error_deg;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  const double median_deg = errors[errors.size() / 2];
  std::vector<float> wrist = f.wrist_error_cm;
  std::nth_element(wrist.begin(), wrist.begin() + wrist.size() / 2, wrist.end());
  MESSAGE("simulator, seed 4: median orientation error " << median_deg << " deg, wrist " << wrist[wrist.size() / 2] << " cm over "
                                                         << errors.size() << " samples");
  // The robust filter tracks the simulator to about 1 deg (`armtracker evaluate`: 1.3 deg RMSE
  // on reach_forward); a truth in another frame, or the estimate compared with itself, would
  // miss this band.
  CHECK(median_deg < 5.0);
  CHECK(median_deg > 0.05);
  CHECK(wrist[wrist.size() / 2] < 5.0);

  // The wizard's step reaches the simulated person through views(): the T-pose step asks for
  // the T-pose, and the person takes it up.
  ui::PanelEdits go;
  go.calibration.go_to = calibration::WizardStep::kTPose;
  session.apply(go);
  session.views();
  CHECK(session.simulatedPerson().cue() == sim::PersonCue::kTPose);
  CHECK(waitFor([&] {
    session.views();
    return session.simulatedPerson().following() == sim::PersonCue::kTPose;
  }));
  ui::PanelEdits done;
  done.calibration.go_to = calibration::WizardStep::kDone;
  session.apply(done);
  session.views();
  CHECK(session.simulatedPerson().cue() == sim::PersonCue::kFreeMotion);
  session.disconnect();
}

TEST_CASE("session: a recording that cannot be started is an error at once, in red, a failed stop says so") {
  viewer::RecorderHooks hooks;
  hooks.start = [](const std::string& f) {
    if (f.find("missing/") != std::string::npos) throw std::runtime_error("cannot open for writing '" + f + "': No such file or directory");
  };
  hooks.stop = [] { return viewer::RecordingResult{false, "recording ok.csv failed: cannot write 'ok.csv': No space left on device"}; };
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{}, hooks);
  ui::PanelEdits bad;
  bad.recording.start_recording = "missing/take.csv";
  session.apply(bad);
  CHECK_FALSE(session.views().recording.recording);
  CHECK(session.views().recording.status == "cannot open for writing 'missing/take.csv': No such file or directory");
  CHECK(session.views().recording.status_is_error);
  ui::PanelEdits good;
  good.recording.start_recording = "ok.csv";
  session.apply(good);
  CHECK(session.views().recording.recording);
  CHECK(session.views().recording.status.empty());
  ui::PanelEdits stop;
  stop.recording.stop_recording = true;
  session.apply(stop);
  CHECK_FALSE(session.views().recording.recording);
  CHECK(session.views().recording.status.find("failed: cannot write 'ok.csv'") != std::string::npos);
  CHECK(session.views().recording.status_is_error);
}

TEST_CASE("session: the virtual device as a UM7 connected directly, the device view shows its setup and health") {
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  ui::SourceRequest request{ui::SourceKind::kVirtualDevice, {}};
  request.device.protocol = device::WireProtocol::kUm7;
  session.connect(request, true);
  REQUIRE(session.connected());
  // Health comes at 1 Hz.
  REQUIRE(waitFor([&] {
    const auto& um7 = session.views().device.stats.link.um7;
    return um7 && um7->health_packets >= 1 && session.pipeline().latest().sample_counter > 150;
  }));
  const device::Um7Status um7 = *session.views().device.stats.link.um7;
  CHECK(um7.state == "configured");
  CHECK(um7.setup == "firmware U71C, all-raw at 100 Hz, health 1 Hz, 115200 baud");
  REQUIRE(um7.health);
  CHECK(um7.health->sensorsOk());
  // The device panel's choices show what runs: the virtual device, as a UM7.
  const ui::DeviceView& view = session.views().device;
  CHECK(view.connects == 1);
  CHECK(view.source.kind == ui::SourceKind::kVirtualDevice);
  CHECK(view.source.device.protocol == device::WireProtocol::kUm7);
  session.disconnect();
}

}  // namespace armtracker
