// The Exercise tab's logic without drawing (panels.hpp, viewer_session.hpp): a session started
// from the tab's choices on a replayed recording, paused, stopped, its report; a folder that
// cannot be made; a session that runs out of time; and the patient view's words
// (patient_view.hpp) for each state.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "armtracker/pipeline/shared_exercise_session.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/ui/patient_view.hpp"
#include "armtracker/viewer/viewer_session.hpp"

namespace armtracker {
namespace {

std::filesystem::path exerciseRecording() {
  const std::filesystem::path file = std::filesystem::path(ARMTRACKER_BINARY_DIR) / "viewer-test-exercise-rec.csv";
  sim::MotionSpec motion;
  motion.motion = sim::Motion::kReachForward;
  motion.duration_s = 20.0;
  motion.seed = 3;
  io::writeArmRecording(file, sim::toRecording(sim::simulate(sim::ArmTrajectory(motion), sim::SensorModelParams{}, ArmGeometry{},
                                                             motion.duration_s, 3)));
  return file;
}

std::filesystem::path freshDir(const char* name) {
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_BINARY_DIR) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

template <class Done>
bool waitFor(Done&& done, double seconds = 20.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return done();
}

pipeline::PipelineParams leftArm() {
  pipeline::PipelineParams p;
  p.tracking.geometry.side = ArmSide::kLeft;
  p.tracking.geometry.upper_arm_length_m = 0.31;
  p.tracking.geometry.forearm_length_m = 0.27;
  return p;
}

const ui::ExerciseView& applyAndView(viewer::ViewerSession& session, const ui::PanelEdits& edits) {
  session.apply(edits);
  return session.views().exercise;
}

}  // namespace

TEST_CASE("exercise tab: Start runs the chosen exercise on the tracked arm, Pause holds its clock, Stop writes the report") {
  const auto file = exerciseRecording();
  const auto reports = freshDir("viewer-test-exercise-reports");
  viewer::ViewerSession session(leftArm(), pipeline::SimulatorSourceParams{});
  const std::filesystem::path history_file = reports / "history.sqlite";
  session.setHistoryFile(history_file);
  session.connect({ui::SourceKind::kReplay, file.string()}, true);
  session.setReplaySpeed(4.0);
  CHECK(session.views().exercise.phase == ui::ExercisePhase::kIdle);

  ui::ExercisePanelState tab;
  tab.kind = 0;  // reach
  tab.level = 1;  // level 2
  tab.duration_s = 600;
  std::snprintf(tab.patient_name, sizeof tab.patient_name, "Ann Lee");
  std::snprintf(tab.patient_id, sizeof tab.patient_id, "AL-01");
  std::snprintf(tab.report_folder, sizeof tab.report_folder, "%s", reports.string().c_str());
  ui::PanelEdits start;
  start.exercise.start = ui::exerciseRequest(tab);
  const ui::ExerciseView& running = applyAndView(session, start);
  REQUIRE(running.phase == ui::ExercisePhase::kRunning);
  CHECK(running.sessions == 1);
  CHECK(running.request.config.kind == exercise::ExerciseKind::kReach);
  CHECK(running.request.config.level == 2);
  // The arm is the tracked one, not a default.
  CHECK(running.request.config.geometry.side == ArmSide::kLeft);
  CHECK(running.request.config.geometry.upper_arm_length_m == 0.31);
  CHECK(running.progress.max_score == 800);  // 8 targets of 100
  CHECK_FALSE(running.status_is_error);
  CHECK(running.status.find(reports.string()) != std::string::npos);
  CHECK(running.overlay.markers.size() == 1);  // the first target
  // The session's report folder exists already: a bad one would have been said now.
  REQUIRE(std::filesystem::is_directory(reports));
  CHECK(std::distance(std::filesystem::directory_iterator(reports), std::filesystem::directory_iterator()) == 1);

  REQUIRE(waitFor([&] { return session.views().exercise.elapsed_s > 2.0; }));
  CHECK(session.views().exercise.remaining_s == doctest::Approx(600.0 - session.views().exercise.elapsed_s));

  ui::PanelEdits pause;
  pause.exercise.paused = true;
  const double paused_at_s = applyAndView(session, pause).elapsed_s;
  CHECK(session.views().exercise.phase == ui::ExercisePhase::kPaused);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // 3.2 s of the replay at 4x
  // One sample may have been scored between the view and the pause.
  CHECK(session.views().exercise.elapsed_s - paused_at_s < 0.05);
  ui::PanelEdits resume;
  resume.exercise.paused = false;
  CHECK(applyAndView(session, resume).phase == ui::ExercisePhase::kRunning);
  REQUIRE(waitFor([&] { return session.views().exercise.elapsed_s > paused_at_s + 1.0; }));

  ui::PanelEdits stop;
  stop.exercise.stop = true;
  const ui::ExerciseView& done = applyAndView(session, stop);
  REQUIRE(done.phase == ui::ExercisePhase::kComplete);
  INFO(done.status);
  CHECK_FALSE(done.status_is_error);
  REQUIRE(done.summary.has_value());
  CHECK(done.summary->config.level == 2);
  CHECK(done.summary->samples > 300);
  CHECK(done.overlay.markers.empty());  // nothing left in the scene
  const std::filesystem::path dir = done.report_dir;
  CHECK(dir.parent_path() == reports);
  CHECK(dir.filename().string().rfind("AL-01-reach-", 0) == 0);
  CHECK(done.status.find(dir.string()) != std::string::npos);
  for (const char* name : {"report.html", "report.pdf", "summary.json", "samples.csv", "plot.png"}) {
    INFO(name);
    CHECK(std::filesystem::file_size(dir / name) > 0);
  }
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  CHECK(summary["patient"]["name"] == "Ann Lee");
  CHECK(summary["patient"]["id"] == "AL-01");
  // The session is in AL-01's history, which the tab lists once its patient is AL-01.
  CHECK(done.status.find("recorded in AL-01's history") != std::string::npos);
  session.panelStates().exercise = tab;
  const ui::ExerciseView& listed = session.views().exercise;
  REQUIRE(listed.history.size() == 1);
  CHECK(listed.history[0].find("reach") != std::string::npos);
  CHECK(listed.history_file == history_file.string());
  CHECK(summary["side"] == "left");
  CHECK(summary["upper_arm_m"] == 0.31);
  CHECK(summary["level"] == 2);
  CHECK(summary.dump().find("\"samples\":" + std::to_string(done.summary->samples)) != std::string::npos);

  // The samples stop at Stop: the worker feeds the session no more.
  const int samples = done.summary->samples;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  CHECK(session.views().exercise.progress.t_s == doctest::Approx(done.progress.t_s));
  CHECK(samples == done.summary->samples);

  ui::PanelEdits dismiss;
  dismiss.exercise.dismiss = true;
  CHECK(applyAndView(session, dismiss).phase == ui::ExercisePhase::kIdle);
  CHECK_FALSE(ui::patientScreen(session.views().exercise).shown);
}

TEST_CASE("exercise tab: a report folder that cannot be made is said at once in the status and nothing starts") {
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  ui::ExercisePanelState tab;
  std::snprintf(tab.report_folder, sizeof tab.report_folder, "/proc/no-such-folder/reports");
  ui::PanelEdits start;
  start.exercise.start = ui::exerciseRequest(tab);
  const ui::ExerciseView& v = applyAndView(session, start);
  CHECK(v.phase == ui::ExercisePhase::kIdle);
  CHECK(v.sessions == 0);
  CHECK(v.status_is_error);
  CHECK(v.status.find("/proc/no-such-folder/reports") != std::string::npos);
}

TEST_CASE("exercise tab: a session ends by itself when its time is up, with no report when the folder is empty") {
  const auto file = exerciseRecording();
  viewer::ViewerSession session(pipeline::PipelineParams{}, pipeline::SimulatorSourceParams{});
  session.connect({ui::SourceKind::kReplay, file.string()}, true);
  session.setReplaySpeed(8.0);
  ui::ExercisePanelState tab;
  tab.kind = 1;  // range of motion
  tab.movement = 1;  // shoulder abduction
  tab.duration_s = 5;
  tab.report_folder[0] = '\0';
  ui::PanelEdits start;
  start.exercise.start = ui::exerciseRequest(tab);
  REQUIRE(applyAndView(session, start).phase == ui::ExercisePhase::kRunning);
  CHECK(session.views().exercise.request.config.movement == exercise::RomMovement::kShoulderAbduction);
  CHECK(session.views().exercise.progress.max_score == 100);
  // The frame loop applies (empty) edits after every frame.
  REQUIRE(waitFor([&] { return applyAndView(session, ui::PanelEdits{}).phase == ui::ExercisePhase::kComplete; }));
  const ui::ExerciseView& v = session.views().exercise;
  CHECK(v.elapsed_s >= 5.0);
  CHECK(v.elapsed_s < 5.1);  // stopped at the first frame after the time was up (8x: 80 samples a frame at most)
  CHECK(v.remaining_s == 0.0);
  CHECK(v.report_dir.empty());
  CHECK_FALSE(v.status_is_error);
  const ui::PatientScreen s = ui::patientScreen(v);
  CHECK(s.complete);
  CHECK(s.report.empty());
  CHECK(s.time_left == "0:00");
}

TEST_CASE("exercise pause: the session's clock leaves the pause out, so a target's time limit does not run during it") {
  exercise::ExerciseConfig config;
  config.kind = exercise::ExerciseKind::kReach;
  pipeline::SharedExerciseSession shared(config);
  pipeline::ArmState state;
  state.status = pipeline::TrackingStatus::kTracking;
  state.q_G_from_upperarm = Eigen::Quaterniond::Identity();
  state.wrist_G_m = Eigen::Vector3d(0.0, 0.0, -0.55);  // hanging: far from every target
  const auto feed = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      state.t_s = 0.01 * i;
      shared.update(state);
    }
  };
  feed(0, 500);  // 5 s
  shared.setPaused(true);
  feed(500, 3000);  // 25 s paused: more than two time limits
  shared.setPaused(false);
  feed(3000, 3300);  // 3 s
  const exercise::ExerciseSession s = shared.snapshot();
  REQUIRE(s.samples().size() == 800);
  for (std::size_t i = 1; i < s.samples().size(); ++i) {
    CHECK(s.samples()[i].t_s - s.samples()[i - 1].t_s == doctest::Approx(0.01));  // no gap, no repeat
  }
  const exercise::ExerciseProgress p = shared.progress();
  CHECK(p.t_s - p.start_t_s == doctest::Approx(7.99));
  CHECK(p.missed == 0);  // 8 s of exercise time: the first target (10 s) is still up
  REQUIRE(p.active_target.has_value());
  CHECK(*p.active_target == 0);
  CHECK(p.target_remaining_s == doctest::Approx(10.0 - 7.99));
}

TEST_CASE("patient view: the words for a reach session running, after a touch, paused and complete") {
  ui::ExerciseView v;
  v.phase = ui::ExercisePhase::kRunning;
  v.request.config.kind = exercise::ExerciseKind::kReach;
  v.request.duration_s = 120.0;
  v.remaining_s = 65.2;
  v.progress.t_s = 40.0;
  v.progress.start_t_s = 0.0;
  v.progress.score = 150;
  v.progress.max_score = 800;
  v.progress.target_count = 8;
  v.progress.touched = 2;
  v.progress.active_target = 3;
  v.progress.target_remaining_s = 6.4;
  ui::PatientScreen s = ui::patientScreen(v);
  CHECK(s.shown);
  CHECK(s.instruction == "Reach the green target");
  CHECK(s.score == "150 / 800");
  CHECK(s.time_left == "1:06");  // rounded up: the last second shows "0:01", not "0:00"
  REQUIRE(s.target_left_s.has_value());
  CHECK(*s.target_left_s == doctest::Approx(6.4));
  CHECK(s.confirmation.empty());

  v.progress.inside_target = true;
  CHECK(ui::patientScreen(v).instruction == "Hold your hand in the target");
  v.progress.inside_target = false;
  v.progress.last_touch_t_s = 39.6;
  v.progress.last_touch_points = 87;
  s = ui::patientScreen(v);
  CHECK(s.confirmation == "Well done! +87");
  CHECK(s.confirmation_age == doctest::Approx(0.4));
  v.progress.last_touch_t_s = 40.0 - ui::kConfirmationS;
  CHECK(ui::patientScreen(v).confirmation.empty());  // shown for kConfirmationS only

  v.phase = ui::ExercisePhase::kPaused;
  CHECK(ui::patientScreen(v).instruction.find("Paused") == 0);

  v.phase = ui::ExercisePhase::kComplete;
  exercise::ExerciseSummary summary;
  summary.duration_s = 54.5;
  v.summary = summary;
  v.report_dir = "/data/reports/ann";
  s = ui::patientScreen(v);
  CHECK(s.complete);
  CHECK(s.instruction == "Session complete");
  REQUIRE(s.summary.size() >= 3);
  CHECK(s.summary[0] == "Score 150 / 800");
  CHECK(s.summary[1] == "Targets reached: 2 of 8");
  CHECK(s.summary[2] == "Time: 0:55");
  CHECK(s.report == "Report saved in /data/reports/ann");
  CHECK_FALSE(s.report_error);
  v.status = "report not written: cannot open /data/reports/ann/plot.png";
  v.status_is_error = true;
  s = ui::patientScreen(v);
  CHECK(s.report_error);
  CHECK(s.report == v.status);

  v.phase = ui::ExercisePhase::kIdle;
  CHECK_FALSE(ui::patientScreen(v).shown);
}

TEST_CASE("patient view: range of motion asks for the chosen movement and the summary gives the best angles against normal") {
  ui::ExerciseView v;
  v.phase = ui::ExercisePhase::kRunning;
  v.request.config.kind = exercise::ExerciseKind::kRangeOfMotion;
  v.request.config.movement = exercise::RomMovement::kElbowFlexion;
  v.progress.t_s = 3.0;
  v.progress.start_t_s = 0.0;
  CHECK(ui::patientScreen(v).instruction.find("Bend your elbow") == 0);
  v.progress.t_s = std::nan("");
  CHECK(ui::patientScreen(v).instruction.find("Get ready") == 0);  // no tracked sample yet
  v.phase = ui::ExercisePhase::kComplete;
  v.summary = exercise::ExerciseSummary{};
  v.gauges = {{"shoulder flexion", 10.0, 96.4, 180.0}, {"shoulder adduction", 0.0, 12.0, std::nullopt}};
  const ui::PatientScreen s = ui::patientScreen(v);
  REQUIRE(s.summary.size() == 4);
  CHECK(s.summary[1] == "Repetitions: 0");
  CHECK(s.summary[3] == "Best shoulder flexion: 96\xC2\xB0 (normal 180\xC2\xB0)");
}

}  // namespace armtracker
