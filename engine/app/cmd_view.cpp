// armtracker view: the live viewer. The source is the built-in simulator (default), a
// recording (--replay) or the tracker's serial port (--device); all go through the same
// pipeline (filter + kinematics on the worker thread). With no display the same run renders
// headless and writes a contact sheet. The ImGui panels (calibration, tuning, device,
// recording, exercise) are docked at the right edge in both; --no-panels leaves them out.
// --exercise starts the session the Exercise tab starts.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "armtracker/gfx/window.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/sim/sensor_params_io.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "tracking_options.hpp"
#include "view_options.hpp"
#include "viewer_loop.hpp"
#include "device_options.hpp"
#include "exercise_options.hpp"
#include "live_outputs.hpp"
#include "armtracker/stream/udp_sender.hpp"
#include "armtracker/viewer/viewer_session.hpp"

namespace armtracker::cli {

int runView(const std::vector<std::string>& words) {
  std::vector<std::string> value_options = kTrackingOptions;
  value_options.insert(value_options.end(), kViewValueOptions.begin(), kViewValueOptions.end());
  value_options.insert(value_options.end(), {"--device", "--replay", "--speed", "--motion", "--motion-speed", "--seed",
                                             "--sensor-params", "--seconds", "--frames", "--out", "--udp", "--vmc", "--vmc-mode", "--vmc-rate",
                                             "--record", "--exercise", "--report", "--impairment", "--exercise-seconds",
                                             "--db"});
  value_options.insert(value_options.end(), kDeviceOptions.begin(), kDeviceOptions.end());
  value_options.insert(value_options.end(), kExerciseOptions.begin(), kExerciseOptions.end());
  std::vector<std::string> flag_options = kViewFlagOptions;
  flag_options.push_back("--headless");
  flag_options.push_back("--no-panels");
  flag_options.push_back("--no-udp");
  flag_options.push_back("--simulate-patient");
  const Args args(words, value_options, flag_options);
  if (args.helpRequested()) {
    printUsage("view", SharedOptions::kTracking);
    std::printf("device options (with --device):\n%s", kDeviceOptionsHelp);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (args.has("--device") + args.has("--replay") + args.has("--motion") > 1) {
    throw UsageError("give at most one source: --device PATH, --replay REC.csv or --motion NAME");
  }
  const ArmTrackingParams params = trackingParamsFromArgs(args);
  const bool headless = args.has("--headless") || !gfx::Window::displayAvailable();
  ViewOptions options = viewOptionsFromArgs(args);
  if (headless && !args.has("--size")) {
    // Contact-sheet frames; with the panels docked at the side a larger frame leaves the
    // figure room beside them.
    const bool panels = !args.has("--no-panels");
    options.width = panels ? 960 : 640;
    options.height = panels ? 540 : 360;
  }
  ViewerRun run;
  run.seconds = args.number("--seconds", 0.0);
  if (run.seconds < 0.0 || run.seconds > 1e6) throw UsageError("--seconds: expected 0 (until closed) .. 1e6");
  run.sheet_frames = static_cast<int>(args.number("--frames", 12));
  if (run.sheet_frames < 1 || run.sheet_frames > 64) throw UsageError("--frames: expected 1..64");
  run.sheet_file = args.value("--out").value_or("armtracker-view.png");

  run.panels = !args.has("--no-panels");

  pipeline::PipelineParams pipeline_params;
  pipeline_params.tracking = params;
  pipeline::SimulatorSourceParams sim;
  try {
    sim.motion.motion = sim::parseMotion(args.value("--motion").value_or("reach_forward"));
    sim.motion.speed = sim::parseSpeed(args.value("--motion-speed").value_or("medium"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  sim.motion.seed = static_cast<unsigned>(args.number("--seed", 1));
  if (const auto file = args.value("--sensor-params")) {
    // The simulator's sensor model, as `simulate --sensor-params` sets it (a magnetic
    // disturbance for the heading badge, say): FILE:LINE errors are the command line's.
    if (args.has("--device") || args.has("--replay")) throw UsageError("--sensor-params is the simulator's: not with --device or --replay");
    try {
      sim::loadSensorParams(*file, sim.sensors);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  sim.motion.duration_s = 20.0;
  sim.geometry = params.geometry;
  sim.speed = args.number("--speed", 1.0);
  try {
    sim.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // Streams, recording and an exercise ride on the worker's per-sample hook.
  LiveOutputParams outputs_params;
  outputs_params.geometry = params.geometry;
  try {
    // The pose datagram goes out by default, as the paper's data thread broadcasts it (to
    // this machine unless --udp says where; --no-udp stops it). VMC only when asked.
    if (!args.has("--no-udp")) {
      outputs_params.pose = stream::parseDestination(args.value("--udp").value_or("127.0.0.1"), stream::kPoseDefaultPort);
    } else if (args.has("--udp")) {
      throw UsageError("give --udp HOST:PORT or --no-udp, not both");
    }
    if (const auto vmc = args.value("--vmc")) outputs_params.vmc = stream::parseDestination(*vmc, stream::kVmcDefaultPort);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (outputs_params.vmc) {
    if (const auto mode = args.value("--vmc-mode")) {
      const auto parsed = stream::parseVmcMode(*mode);
      if (!parsed) {
        throw UsageError("--vmc-mode: '" + *mode +
                         "', expected non-normalised (the default: the drawn model's own bone rotations) or normalised "
                         "(identity rest rotations, for VRM 0.x receivers)");
      }
      outputs_params.vmc_mode = *parsed;
    }
    outputs_params.vmc_rate_hz = args.number("--vmc-rate", stream::kVmcDefaultRateHz);
    try {
      stream::validateVmcRate(outputs_params.vmc_rate_hz);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--vmc-rate: ") + e.what());
    }
    // The bones' rest pose and positions come from the model this run draws.
    outputs_params.vmc_rig = drawnVmcRig(options.model_file, params.geometry, options.rig);
  } else if (args.has("--vmc-mode") || args.has("--vmc-rate")) {
    throw UsageError("--vmc-mode and --vmc-rate go with --vmc HOST:PORT");
  }
  // An exercise starts as the Exercise tab starts one (ViewerSession), once the source runs.
  std::optional<ui::ExerciseRequest> exercise_request;
  if (const auto name = args.value("--exercise")) {
    ui::ExerciseRequest r;
    r.config = exerciseConfigFromArgs(args, *name, params.geometry);
    r.duration_s = args.number("--exercise-seconds", 3600.0);
    if (!(r.duration_s >= 5.0 && r.duration_s <= 3600.0)) throw UsageError("--exercise-seconds: expected 5 .. 3600");
    const exercise_report::ReportInfo who = reportInfoFromArgs(args, "live session");
    r.patient_id = who.patient_id;
    r.patient_name = who.patient_name;
    r.report_folder = args.value("--report").value_or("");  // none unless asked for, as before the tab
    r.report_in_subfolder = false;
    exercise_request = r;
    if (args.has("--simulate-patient")) {
      // The simulator's free motion becomes a patient doing this exercise, paced by the same
      // scorer's logic on its own arm (sim/patient.hpp).
      if (args.has("--device") || args.has("--replay") || args.has("--motion")) {
        throw UsageError("--simulate-patient is the simulator's motion: not with --device, --replay or --motion");
      }
      sim.patient.impairment = args.number("--impairment", 0.0);
      if (!(sim.patient.impairment >= 0.0 && sim.patient.impairment <= 1.0)) {
        throw UsageError("--impairment: expected a number in [0, 1] (0 = unimpaired)");
      }
      sim.patient.seed = r.config.seed;
      sim.patient.session_start_s = params.tpose_alignment_s;
      sim.patient_exercise = r.config;
      asUsage([&] {
        sim.validate();
        return 0;
      });
    } else if (args.has("--impairment")) {
      throw UsageError("--impairment goes with --simulate-patient");
    }
  } else if (args.has("--report") || args.has("--level") || args.has("--movement") || args.has("--shape") ||
             args.has("--simulate-patient") || args.has("--impairment") || args.has("--patient") ||
             args.has("--patient-name") || args.has("--exercise-seconds")) {
    throw UsageError(
        "--report, --level, --movement, --shape, --exercise-seconds, --simulate-patient, --impairment, --patient and "
        "--patient-name go with --exercise NAME");
  }
  LiveOutputs outputs(outputs_params);
  // The session starts on the source the options name; the device panel can switch it.
  viewer::ViewerSession session(pipeline_params, sim, outputs.hooks());
  if (const auto db = args.value("--db")) session.setHistoryFile(*db);
  ui::SourceRequest request;
  if (const auto device = args.value("--device")) {
    request = {ui::SourceKind::kSerial, *device, deviceSourceFromArgs(args, *device)};
  } else if (std::any_of(kDeviceOptions.begin(), kDeviceOptions.end(), [&](const std::string& o) { return args.has(o); })) {
    throw UsageError("--protocol and the --um7-* options go with --device PATH");
  } else if (const auto replay = args.value("--replay")) {
    request = {ui::SourceKind::kReplay, *replay};
    session.setReplaySpeed(args.number("--speed", 1.0));
  }
  session.connect(request, /*throw_errors=*/true);  // a bad file or port fails now, not on the worker
  if (const auto record = args.value("--record")) {  // as the recording panel's "record" does
    ui::PanelEdits edits;
    edits.recording.start_recording = *record;
    session.apply(edits);
    // A file that cannot be made stops the run now, naming it, rather than after a session
    // that recorded nothing.
    if (!session.views().recording.recording) {
      session.disconnect();
      throw UsageError("--record: " + session.views().recording.status);
    }
  }
  if (exercise_request) {
    ui::PanelEdits edits;
    edits.exercise.start = *exercise_request;
    session.apply(edits);
    const ui::ExerciseView& started = session.views().exercise;
    if (started.phase != ui::ExercisePhase::kRunning) {
      session.disconnect();
      throw UsageError("--exercise: " + started.status);
    }
  }
  const FrameStats stats = headless ? runViewerHeadless(session, params, options, run) : runViewerWindow(session, params, options, run);
  printFrameStats(stats, session.connected() ? session.pipeline().stats() : pipeline::PipelineStats{});
  if (args.has("--record")) {
    ui::PanelEdits edits;
    edits.recording.stop_recording = true;
    session.apply(edits);
  }
  {  // an exercise still running when the window closes ends as Stop ends it
    ui::PanelEdits edits;
    edits.exercise.stop = true;
    session.apply(edits);
    const ui::ExerciseView& ended = session.views().exercise;
    if (ended.summary) {
      std::fprintf(stderr, "exercise: %d samples scored, score %d / %d\n", ended.summary->samples, ended.progress.score,
                   ended.progress.max_score);
      if (ended.status_is_error) std::fprintf(stderr, "exercise: %s\n", ended.status.c_str());
      if (!ended.report_dir.empty()) {
        std::fprintf(stderr, "exercise report -> %s/report.html, report.pdf, summary.json, samples.csv, plot.png\n",
                     ended.report_dir.c_str());
      }
    }
  }
  session.disconnect();  // the worker stops before the outputs it feeds
  if (const std::string line = outputs.summary(); !line.empty()) std::fprintf(stderr, "%s\n", line.c_str());
  return 0;
}

}  // namespace armtracker::cli
