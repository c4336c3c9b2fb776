// armtracker exercise reach|rom|path: scores a recording with one rehabilitation exercise
// (tracker/exercise) without a window and writes the session report (engine/exercise_report).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/exercise/session.hpp"
#include "armtracker/exercise_report/report.hpp"
#include "armtracker/history/history.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "exercise_options.hpp"
#include "history_options.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

void printSummary(const exercise::ExerciseSummary& s) {
  using namespace exercise;
  std::printf("exercise %s, level %d: %d samples over %.1f s, %d repetitions, score %d of %d\n",
              exerciseKindName(s.config.kind), s.config.level, s.samples, s.duration_s, s.repetitions, s.score,
              s.score_max);
  std::printf("%-22s %8s %8s\n", "range of motion", "max deg", "normal");
  std::printf("%-22s %8.1f %8.0f\n", "shoulder flexion", s.rom.flexion_max_deg, kNormalFlexionDeg);
  std::printf("%-22s %8.1f %8.0f\n", "shoulder extension", s.rom.extension_max_deg, kNormalExtensionDeg);
  std::printf("%-22s %8.1f %8.0f\n", "shoulder abduction", s.rom.abduction_max_deg, kNormalAbductionDeg);
  std::printf("%-22s %8.1f %8s\n", "shoulder adduction", s.rom.adduction_max_deg, "-");
  std::printf("%-22s %8.1f %8.0f   (least %.1f)\n", "elbow flexion", s.rom.elbow_flexion_max_deg, kNormalElbowFlexionDeg,
              s.rom.elbow_flexion_min_deg);
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const ReachTargetResult& r = s.targets[i];
    const auto& p = r.target.position_G_m;
    if (r.touched_t_s) {
      std::printf("target %2zu (%+.2f, %+.2f, %+.2f) m: touched, reach time %.2f s, %d points\n", i + 1, p.x(), p.y(),
                  p.z(), *r.reachTime_s(), r.points);
    } else {
      std::printf("target %2zu (%+.2f, %+.2f, %+.2f) m: %s\n", i + 1, p.x(), p.y(), p.z(),
                  r.ended_t_s ? "missed" : "not reached before the recording ended");
    }
  }
  if (s.path) {
    std::printf("path %s: length %.2f m, deviation RMS %.1f mm, max %.1f mm, %.0f %% within %.0f mm\n",
                pathShapeName(s.config.shape), s.path->length_m, s.path_stats.rmsDeviation_m() * 1e3,
                s.path_stats.max_deviation_m * 1e3, 100.0 * s.path_stats.withinFraction(), s.tolerance_m * 1e3);
  }
}

struct ExerciseCommandArgs {
  std::string name;
  std::string replay;
  std::string report_dir;
  std::optional<std::string> patient_name;
  TrackingArgs tracking;
  ExerciseArgs exercise;
  PatientArgs patient;
};

int runExercise(const ExerciseCommandArgs& args) {
  const ArmTrackingParams tracking = trackingParams(args.tracking);
  const exercise::ExerciseConfig config = exerciseConfig(args.exercise, args.name, tracking.geometry);
  const std::string& in = args.replay;
  const std::string& report_dir = args.report_dir;
  const std::optional<std::string> patient_id = patient(args.patient);
  const exercise_report::ReportInfo report_info = reportInfo(args.patient.id, args.patient_name, in);
  // Opened (made, migrated, or refused) before any tracking, so that a database that cannot
  // be used stops the run before a report is written that no session row would point to.
  std::optional<history::HistoryDb> db;
  if (patient_id) db.emplace(historyFile(args.patient));
  exercise::ExerciseSession session(config);

  const ArmRecording recording = io::readArmRecording(in);
  if (recording.samples.empty()) throw UsageError(in + ": the recording has no samples");
  if (recording.elbow_rad.empty() && recording.pot_raw.empty()) {
    throw UsageError(in + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  const ArmTrack track = trackRecordingFile(recording, tracking, in);
  // The still T-pose window defines G and is not part of the exercise, nor is what came before
  // it, as in the live pipeline (TrackingStatus::kInitialising): scoring starts at the sample
  // that fixed G.
  for (std::size_t i = track.reference_index; i < track.t_s.size() && !session.finished(); ++i) {
    session.update(exercise::ExerciseInput{track.t_s[i], track.q_G_from_upperarm[i], track.elbow_rad[i],
                                           track.elbow_G_m[i], track.wrist_G_m[i]});
  }
  if (session.samples().empty()) {
    throw UsageError(in + ": no sample after the " + std::to_string(tracking.tpose_alignment_s) +
                     " s T-pose window, nothing to score");
  }
  const exercise::ExerciseSummary summary = session.summary();
  printSummary(summary);
  exercise_report::writeReport(report_dir, session, report_info);
  std::fprintf(stderr, "%s: %zu samples scored -> %s/report.html, report.pdf, summary.json, samples.csv, plot.png\n", in.c_str(),
               session.samples().size(), report_dir.c_str());
  if (db) {
    const std::int64_t id = db->addSession(history::sessionRecord(
        *patient_id, history::utcTimestamp(std::chrono::system_clock::now()), summary,
        std::filesystem::absolute(report_dir).string()));
    std::fprintf(stderr, "session %lld of patient %s recorded in %s\n", static_cast<long long>(id), patient_id->c_str(),
                 db->file().c_str());
  }
  return 0;
}

}  // namespace

void addExercise(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ExerciseCommandArgs>();
  CLI::App* command =
      app.add_subcommand("exercise", "score a recording with a rehabilitation exercise (reach, rom, path) and write a report");
  command->footer(
      "Tracks the recording (as track does) and runs one exercise over the samples after the T-pose\n"
      "window, without a window: reach (seeded targets in the reachable workspace, touched by holding\n"
      "the wrist inside; reach time and score per target), rom (ISB shoulder flexion/extension,\n"
      "abduction/adduction and elbow flexion, session maxima beside normal ranges, repetitions of\n"
      "--movement) or path (trace a path scaled to the reach; deviation RMS/max, laps). Prints the\n"
      "summary and writes the report: DIR/report.html (one self-contained page: patient, date, side,\n"
      "exercise, level, results against the normal ranges, score out of its maximum, charts; prints on\n"
      "A4), DIR/report.pdf (the same on A4 pages), DIR/summary.json, DIR/samples.csv and DIR/plot.png\n"
      "(the charts). --patient ID also records the session (time, exercise, parameters, summary, the\n"
      "report's directory) in the history database --db; `armtracker history` lists them. A database\n"
      "that cannot be used (not SQLite, a newer schema) stops the run before the report, exit status 2.");
  command->add_option("exercise", args->name, "the exercise")->type_name("reach|rom|path")->required();
  command->add_option("--replay", args->replay, "the recording scored")->type_name("REC.csv")->required();
  command->add_option("--report", args->report_dir, "the report's directory")->type_name("DIR")->required();
  addExerciseOptions(*command, args->exercise);
  addPatientOptions(*command, args->patient);
  addPatientNameOption(*command, args->patient_name);
  addTrackingOptions(*command, args->tracking);
  commands.push_back({command, [args] { return runExercise(*args); }});
}

}  // namespace armtracker::cli
