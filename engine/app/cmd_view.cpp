// armtracker view: the live viewer. The source is the built-in simulator (default), a
// recording (--replay) or the tracker's serial port (--device); all go through the same
// pipeline (filter + kinematics on the worker thread). With no display the same run renders
// headless and writes a contact sheet. The ImGui panels (calibration, tuning, device,
// recording, exercise) are docked at the right edge in both; --no-panels leaves them out.
// --exercise starts the session the Exercise tab starts.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/gfx/window.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/io/sensor_params_io.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "history_options.hpp"
#include "option_checks.hpp"
#include "tracking_options.hpp"
#include "view_options.hpp"
#include "viewer_loop.hpp"
#include "device_options.hpp"
#include "exercise_options.hpp"
#include "live_outputs.hpp"
#include "armtracker/stream/udp_sender.hpp"
#include "armtracker/viewer/viewer_session.hpp"

namespace armtracker::cli {

namespace {

struct ViewCommandArgs {
  std::optional<std::string> device;
  std::optional<std::string> replay;
  std::optional<std::string> motion;
  std::optional<std::string> motion_speed;
  std::optional<std::string> sensor_params_file;
  std::optional<double> speed;
  std::optional<double> seconds;
  bool headless = false;
  std::optional<double> frames;
  std::optional<std::string> out;
  bool no_panels = false;
  std::optional<std::string> record;
  std::optional<std::string> udp;
  bool no_udp = false;
  std::optional<std::string> vmc;
  std::optional<std::string> vmc_mode;
  std::optional<double> vmc_rate_hz;
  std::optional<std::string> exercise;
  std::optional<std::string> report;
  std::optional<double> exercise_seconds;
  bool simulate_patient = false;
  std::optional<double> impairment;
  std::optional<std::string> patient_name;
  ExerciseArgs exercise_options;
  PatientArgs patient;
  TrackingArgs tracking;
  ViewArgs view;
  DeviceArgs device_options;
};

int runView(const ViewCommandArgs& args) {
  if (args.device.has_value() + args.replay.has_value() + args.motion.has_value() > 1) {
    throw UsageError("give at most one source: --device PATH, --replay REC.csv or --motion NAME");
  }
  const ArmTrackingParams params = trackingParams(args.tracking);
  const bool headless = args.headless || !gfx::Window::displayAvailable();
  ViewOptions options = viewOptions(args.view);
  if (headless && !args.view.size) {
    // Contact-sheet frames; with the panels docked at the side a larger frame leaves the
    // figure room beside them.
    const bool panels = !args.no_panels;
    options.width = panels ? 960 : 640;
    options.height = panels ? 540 : 360;
  }
  ViewerRun run;
  run.seconds = args.seconds.value_or(0.0);
  if (run.seconds < 0.0 || run.seconds > 1e6) throw UsageError("--seconds: expected 0 (until closed) .. 1e6");
  run.sheet_frames = static_cast<int>(args.frames.value_or(12));
  if (run.sheet_frames < 1 || run.sheet_frames > 64) throw UsageError("--frames: expected 1..64");
  run.sheet_file = args.out.value_or("armtracker-view.png");
  run.panels = !args.no_panels;

  pipeline::PipelineParams pipeline_params;
  pipeline_params.tracking = params;
  pipeline::SimulatorSourceParams sim;
  try {
    sim.motion.motion = sim::parseMotion(args.motion.value_or("reach_forward"));
    sim.motion.speed = sim::parseSpeed(args.motion_speed.value_or("medium"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  sim.motion.seed = static_cast<unsigned>(args.exercise_options.seed.value_or(1));
  if (const auto& file = args.sensor_params_file) {
    // The simulator's sensor model, as `simulate --sensor-params` sets it (a magnetic
    // disturbance for the heading badge, say): FILE:LINE errors are the command line's.
    if (args.device || args.replay) throw UsageError("--sensor-params is the simulator's: not with --device or --replay");
    try {
      io::loadSensorParams(*file, sim.sensors);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  sim.motion.duration_s = 20.0;
  sim.geometry = params.geometry;
  sim.speed = args.speed.value_or(1.0);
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
    if (!args.no_udp) {
      outputs_params.pose = stream::parseDestination(args.udp.value_or("127.0.0.1"), stream::kPoseDefaultPort);
    } else if (args.udp) {
      throw UsageError("give --udp HOST:PORT or --no-udp, not both");
    }
    if (const auto& vmc = args.vmc) outputs_params.vmc = stream::parseDestination(*vmc, stream::kVmcDefaultPort);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (outputs_params.vmc) {
    if (const auto& mode = args.vmc_mode) {
      const auto parsed = stream::parseVmcMode(*mode);
      if (!parsed) {
        throw UsageError("--vmc-mode: '" + *mode +
                         "', expected non-normalised (the default: the drawn model's own bone rotations) or normalised "
                         "(identity rest rotations, for VRM 0.x receivers)");
      }
      outputs_params.vmc_mode = *parsed;
    }
    outputs_params.vmc_rate_hz = args.vmc_rate_hz.value_or(stream::kVmcDefaultRateHz);
    try {
      stream::validateVmcRate(outputs_params.vmc_rate_hz);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--vmc-rate: ") + e.what());
    }
    // The bones' rest pose and positions come from the model this run draws.
    outputs_params.vmc_rig = drawnVmcRig(options.model_file, params.geometry, options.rig);
  } else if (args.vmc_mode || args.vmc_rate_hz) {
    throw UsageError("--vmc-mode and --vmc-rate go with --vmc HOST:PORT");
  }
  // An exercise starts as the Exercise tab starts one (ViewerSession), once the source runs.
  std::optional<ui::ExerciseRequest> exercise_request;
  if (const auto& name = args.exercise) {
    ui::ExerciseRequest r;
    r.config = exerciseConfig(args.exercise_options, *name, params.geometry);
    r.duration_s = args.exercise_seconds.value_or(3600.0);
    if (!(r.duration_s >= 5.0 && r.duration_s <= 3600.0)) throw UsageError("--exercise-seconds: expected 5 .. 3600");
    const exercise_report::ReportInfo who = reportInfo(args.patient.id, args.patient_name, "live session");
    r.patient_id = who.patient_id;
    r.patient_name = who.patient_name;
    r.report_folder = args.report.value_or("");  // none unless asked for, as before the tab
    r.report_in_subfolder = false;
    exercise_request = r;
    if (args.simulate_patient) {
      // The simulator's free motion becomes a patient doing this exercise, paced by the same
      // scorer's logic on its own arm (sim/patient.hpp).
      if (args.device || args.replay || args.motion) {
        throw UsageError("--simulate-patient is the simulator's motion: not with --device, --replay or --motion");
      }
      sim.patient.impairment = args.impairment.value_or(0.0);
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
    } else if (args.impairment) {
      throw UsageError("--impairment goes with --simulate-patient");
    }
  } else if (args.report || args.exercise_options.level || args.exercise_options.movement || args.exercise_options.shape ||
             args.simulate_patient || args.impairment || args.patient.id || args.patient_name || args.exercise_seconds) {
    throw UsageError(
        "--report, --level, --movement, --shape, --exercise-seconds, --simulate-patient, --impairment, --patient and "
        "--patient-name go with --exercise NAME");
  }
  LiveOutputs outputs(outputs_params);
  // The session starts on the source the options name; the device panel can switch it.
  viewer::ViewerSession session(pipeline_params, sim, outputs.hooks());
  if (const auto& db = args.patient.db) session.setHistoryFile(*db);
  ui::SourceRequest request;
  if (const auto& device = args.device) {
    request = {ui::SourceKind::kSerial, *device, deviceSource(args.device_options, *device)};
  } else if (args.device_options.firstGiven()) {
    throw UsageError("--protocol and the --um7-* options go with --device PATH");
  } else if (const auto& replay = args.replay) {
    request = {ui::SourceKind::kReplay, *replay};
    session.setReplaySpeed(args.speed.value_or(1.0));
  }
  session.connect(request, /*throw_errors=*/true);  // a bad file or port fails now, not on the worker
  if (const auto& record = args.record) {  // as the recording panel's "record" does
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
  if (args.record) {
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

}  // namespace

void addView(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ViewCommandArgs>();
  CLI::App* command =
      app.add_subcommand("view", "the live viewer: a glTF human posed by the in-process filter (headless: a contact sheet)");
  command->footer(
      "Runs the tracker's pipeline (filter + elbow angle + eqs. 5-8 on a worker thread) and draws the\n"
      "tracked arm on a skinned human with the elbow and wrist trails. Sources: the built-in simulator\n"
      "(default: looping 20 s runs that start with a 5 s T-pose; its person follows the calibration\n"
      "wizard's instructions), a recording (--replay, looping), or a tracker on a serial port (--device;\n"
      "`armtracker virtual-device` makes one without hardware). The ImGui panels (calibration, tuning,\n"
      "device, recording, exercise) are docked at the right, beside the view (P toggles them).\n"
      "With no display (or --headless) the run is rendered with EGL and --frames frames go on a PNG\n"
      "contact sheet. Prints frame time, the newest sample's age when its frame is submitted, and the\n"
      "link statistics. A session (the Exercise tab's or --exercise's) with a patient id is recorded in\n"
      "the patients' history (as `exercise --patient` records it), and the Exercise tab lists that\n"
      "patient's last sessions.\n"
      "Window: drag to orbit (left) or pan (right), wheel to zoom, 1-4 camera presets, T trails, G sensor\n"
      "axes, Y yaw reset (the arm is in the T-pose now: G's heading is re-aligned, as the Device tab's\n"
      "'Yaw reset (arm in T-pose)' does, and recorded with --record), P panels, Ctrl+plus / Ctrl+minus /\n"
      "Ctrl+0 text size (or A+ / A- at the tabs' end), drag the panels' left edge to resize them, Esc\n"
      "quits; shaders in shaders/ reload when saved. A status bar under the view shows the source, rate,\n"
      "link, fps and the sample's age; a heading badge above it turns amber ('heading: gyro only') while\n"
      "the filter distrusts the magnetometer, and the Device tab says why.");
  const std::string source = "Source (at most one; default the simulator)";
  command->add_option("--device", args->device, "a tracker on this serial port")->type_name("PATH")->group(source);
  command->add_option("--replay", args->replay, "a recording, looping")->type_name("REC.csv")->group(source);
  command->add_option("--motion", args->motion, "the simulator's motion (default reach_forward)")->type_name("NAME")->group(source);
  command->add_option("--motion-speed", args->motion_speed, "the simulator's speed (default medium)")
      ->type_name("slow|medium|rapid")
      ->group(source);
  command
      ->add_option("--sensor-params", args->sensor_params_file,
                   "the simulator's sensor model, as `simulate --sensor-params` sets it (e.g.\n"
                   "mag_disturbance = 3 3 60 0 0 for a 60 uT field from 3 s to 6 s)")
      ->type_name("FILE")
      ->group(source);
  addNumber(*command, "--speed", args->speed, "X", "replay and simulator pace, x real time (default 1)")->group(source);
  addNumber(*command, "--seconds", args->seconds, "S", "how long to run (default: until closed; headless 15)");
  command->add_flag("--headless", args->headless, "render with EGL to a contact sheet, even with a display");
  addNumber(*command, "--frames", args->frames, "N", "headless: the contact sheet's frames, 1..64 (default 12)");
  command->add_option("--out", args->out, "headless: the contact sheet (default armtracker-view.png)")->type_name("SHEET.png");
  command->add_flag("--no-panels", args->no_panels, "no ImGui panels");
  addViewOptions(*command, args->view);
  const std::string outputs = "Outputs";
  command
      ->add_option("--record", args->record,
                   "write the live stream (crash-safe) in the recording format; a file that cannot be\n"
                   "made stops the run at once, exit status 2")
      ->type_name("FILE.csv")
      ->group(outputs);
  command->add_option("--udp", args->udp, "the pose datagram's destination (default 127.0.0.1:39545)")
      ->type_name("HOST:PORT")
      ->group(outputs);
  command->add_flag("--no-udp", args->no_udp, "no pose datagram")->group(outputs);
  command
      ->add_option("--vmc", args->vmc,
                   "VMC over OSC (docs/vmc.md; port 39539 if none is given): the tracked arm's bones of\n"
                   "the drawn model with their positions, the tracking state in /VMC/Ext/OK")
      ->type_name("HOST:PORT")
      ->group(outputs);
  command
      ->add_option("--vmc-mode", args->vmc_mode,
                   "non-normalised (default, as the VMC spec recommends: the model's own bone\n"
                   "rotations) or normalised (identity rest rotations, for VRM 0.x receivers when\n"
                   "--model has rotated bones)")
      ->type_name("non-normalised|normalised")
      ->group(outputs);
  addNumber(*command, "--vmc-rate", args->vmc_rate_hz, "HZ",
            "at most this many bundles per second (default 60; at or above the 100 Hz samples:\n"
            "every sample)")
      ->group(outputs);
  const std::string exercise = "Exercise (with --exercise)";
  command
      ->add_option("--exercise", args->exercise,
                   "run a rehabilitation exercise live, as the Exercise tab starts one (the patient's\n"
                   "view over the 3-D view, the panels hidden until P)")
      ->type_name("reach|rom|path")
      ->group(exercise);
  addNumber(*command, "--exercise-seconds", args->exercise_seconds, "S",
            "its length, 5..3600 (default 3600), or until the reach targets are done")
      ->group(exercise);
  command->add_option("--report", args->report, "write its report into DIR at its end, as exercise does")
      ->type_name("DIR")
      ->group(exercise);
  command->add_flag("--simulate-patient", args->simulate_patient,
                    "the simulator's motion is a patient doing it (as `simulate --exercise`)")
      ->group(exercise);
  addNumber(*command, "--impairment", args->impairment, "F", "with --simulate-patient: 0..1 (default 0)")->group(exercise);
  addExerciseOptions(*command, args->exercise_options);
  addPatientOptions(*command, args->patient);
  addPatientNameOption(*command, args->patient_name);
  addTrackingOptions(*command, args->tracking);
  addDeviceOptions(*command, args->device_options, "Device options (with --device)");
  commands.push_back({command, [args] { return runView(*args); }});
}

}  // namespace armtracker::cli
