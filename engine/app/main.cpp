// armtracker: one executable, with subcommands (`armtracker --help` lists them).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "armtracker/assets/asset_error.hpp"
#include "armtracker/history/sqlite.hpp"
#include "armtracker/io/csv_table.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "filter_options.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"estimate", "run an orientation filter over an IMU CSV, write quaternions",
       "usage: armtracker estimate --imu IN.csv --out OUT.csv [--filter NAME] [--params FILE]\n"
       "\n"
       "Reads a CSV with columns t, gyr_x..z (rad/s), acc_x..z (m/s^2), mag_x..z (uT); other\n"
       "columns are ignored and '#' lines skipped. Writes t,q_w,q_x,q_y,q_z: one row per input\n"
       "sample, the sensor-to-earth (ENU) orientation, initialised from accelerometer +\n"
       "magnetometer, in one causal pass. Rejected readings are counted on stderr.\n"
       "\n",
       runEstimate},
      {"bench", "accuracy and speed benchmarks (bench broad DIR)",
       "usage: armtracker bench broad DIR [--filter NAME]... [--params FILE]\n"
       "       armtracker bench arm [--filter NAME]... [--params FILE] [--upper-arm M] [--forearm M]\n"
       "                            [--side right|left] [--lever-arm on|off] [--seeds N]\n"
       "                            [--suite clean|disturbed|hard-iron]\n"
       "\n"
       "Runs each filter (default: robust, paper, madgwick) over every trial CSV in DIR (the\n"
       "BROAD benchmark, Laidig et al. 2021) and prints per-trial and mean total / heading /\n"
       "inclination RMSE in degrees over the movement phases, and the time per sample.\n"
       "bench arm tracks the fixed simulated suite (every motion x speed x seeds 1..N, default N = 2,\n"
       "20 s each) with each filter (default: robust, paper) and prints elbow / wrist RMSE (cm),\n"
       "upper-arm and elbow-angle RMSE (deg) per motion, per speed and overall, beside the\n"
       "paper's 4 / 10 cm. --suite hard-iron is that suite with 3 uT of hard iron the tracking is\n"
       "not told of. --suite disturbed runs 16 fixed trials (35-37 s), each with one magnetic\n"
       "disturbance that turns the field's heading at a nearly constant norm (5-40 uT, 0.2-2 s\n"
       "ramps, 1.5-20 s or staying; some with trunk sway and hard iron up to 5 uT) and prints per\n"
       "trial and in the mean the elbow / wrist RMSE and the heading deflection (deg): its peak\n"
       "during the disturbance and what is left 1, 2 and 5 s after it has gone (and at the end).\n"
       "\n",
       runBench},
      {"simulate", "write a simulated arm-motion recording with its truth",
       "usage: armtracker simulate --motion NAME [--speed slow|medium|rapid] [--seconds S] [--seed N]\n"
       "                           --out REC.csv [--upper-arm M] [--forearm M] [--sensor-params FILE]\n"
       "       armtracker simulate --exercise reach|rom|path [--level 1|2|3] [--seed N] [--impairment F]\n"
       "                           [--movement M] [--shape S] [--seconds S] --out REC.csv [...]\n"
       "\n"
       "Simulates a right arm (a UM7-class IMU on the upper arm at 100 Hz and the elbow\n"
       "potentiometer's ADC counts) through a motion that starts with a still T-pose, and writes\n"
       "it in the recording format (docs/streaming-and-formats.md) with the truth: upper-arm\n"
       "orientation in the T-pose frame G, elbow angle, elbow and wrist positions. Defaults: medium,\n"
       "30 s, seed 1, upper arm 0.30 m, forearm 0.25 m. --sensor-params overrides the sensor model\n"
       "('name = value' lines naming SensorModelParams fields; mag_disturbance = START DURATION X Y Z\n"
       "[RAMP] adds an episode: a field (uT, in G) from START for DURATION s, or 'stays' to the end,\n"
       "rising and falling over RAMP s, default 0, at most DURATION/2).\n"
       "With --exercise a simulated patient does the exercise (docs/exercises.md): reach touches the\n"
       "targets that `exercise reach --seed N --level N` places (the same seed and level), paced by that\n"
       "scorer's logic on its own arm (reaction time, minimum-jerk reaches, some overshoot and\n"
       "correction, holding inside each target); rom sweeps --movement toward its normal range; path\n"
       "traces --shape. --impairment F (0..1, default 0) shrinks the joint ranges, slows the moves and\n"
       "adds a tremor. --seconds (rom, path; default 40) sets the length; reach ends 1 s after its last\n"
       "target.\n"
       "\n",
       runSimulate},
      {"track", "track the whole arm (filter + elbow angle + eqs. 5-8) over a recording",
       "usage: armtracker track --in REC.csv --out ARM.csv [--upper-arm M] [--forearm M]\n"
       "                        [--side right|left] [--init tpose|accmag] [--lever-arm on|off]\n"
       "                        [--filter NAME] [--params FILE] [--yaw-reset-at T]...\n"
       "       armtracker track --device PATH [--seconds S] [device options] --out ARM.csv [options]\n"
       "\n"
       "Writes t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z: metres,\n"
       "shoulder at the origin, in the paper's frame G (--init tpose, default: the arm's frame in\n"
       "the initial still T-pose; its first 2.5 s calibrate the IMU's tilt on the arm, and with\n"
       "--lever-arm on, the default, the accelerometer's lever arm over the whole recording its\n"
       "turn about the vertical, as far as the motion shows it) or ENU (--init accmag). The elbow\n"
       "angle is elbow_deg when the recording has it, else pot_raw with the potentiometer\n"
       "calibration. Defaults: right arm, 0.30 m, 0.25 m, filter robust. The recording's yaw resets\n"
       "('# yaw_reset t_s=T' lines, as the viewer records its Yaw reset) and each --yaw-reset-at T turn G\n"
       "about the vertical from that sample on, so the upper arm's heading there is the T-pose's (0).\n"
       "With --device it tracks live from a serial port (the tracker's dongle, or virtual-device) for S\n"
       "seconds (default 10) without a window, writes the samples after the T-pose window, and prints\n"
       "the link statistics (rate, lost frames, CRC failures, resyncs, reconnects, latency) on stderr,\n"
       "every 5 s and at the end. --protocol um7 reads a UM7 connected directly (no elbow angle): at\n"
       "every open it reads the UM7's firmware revision and baud and sets its broadcast rates (each\n"
       "request acknowledged, resent up to 5 times), then takes samples from whatever form the UM7\n"
       "sends its sensor registers in; the setup's result and the UM7's health are logged.\n"
       "\n",
       runTrack},
      {"evaluate", "track a recording that has truth and print the arm's errors",
       "usage: armtracker evaluate REC.csv [track's options] [--yaw-reset-at T]...\n"
       "\n"
       "Prints elbow and wrist position RMSE (cm), upper-arm orientation RMSE (deg) and elbow\n"
       "angle RMSE (deg) against the recording's truth, beside the paper's 4 cm / 10 cm.\n"
       "\n",
       runEvaluate},
      {"view", "the live viewer: a glTF human posed by the in-process filter (headless: a contact sheet)",
       "usage: armtracker view [--device PATH | --replay REC.csv | --motion NAME] [--motion-speed slow|medium|rapid]\n"
       "                       [--seed N] [--sensor-params FILE] [--speed X] [--seconds S] [--headless] [--frames N]\n"
       "                       [--out SHEET.png]\n"
       "                       [--size WxH] [--model FILE.glb|.gltf] [--rig FILE] [--camera front|side|top|three-quarter]\n"
       "                       [--no-trails] [--no-gizmo] [--no-panels] [--record FILE.csv] [--udp HOST:PORT | --no-udp]\n"
       "                       [--vmc HOST:PORT [--vmc-mode non-normalised|normalised] [--vmc-rate HZ]]\n"
       "                       [--exercise reach|rom|path [--level N] [--movement M] [--shape S] [--report DIR]\n"
       "                        [--exercise-seconds S] [--simulate-patient [--impairment F]] [--patient ID]\n"
       "                        [--patient-name NAME]] [--db FILE]\n"
       "                       [track's options]\n"
       "\n"
       "Runs the tracker's pipeline (filter + elbow angle + eqs. 5-8 on a worker thread) and draws the\n"
       "tracked arm on a skinned human (default assets/models/human.glb) with the elbow and wrist trails.\n"
       "Sources: the built-in simulator (default: reach_forward, medium, seed 1, looping 20 s runs that\n"
       "start with a 5 s T-pose; its person follows the calibration wizard's instructions; --sensor-params\n"
       "FILE sets its sensor model as `simulate --sensor-params` does, e.g. mag_disturbance = 3 3 60 0 0 for a\n"
       "60 uT field from 3 s to 6 s), a\n"
       "recording (--replay, looping; --speed X paces it), or a tracker on a\n"
       "serial port (--device, with the device options below; `armtracker virtual-device` makes one\n"
       "without hardware). The ImGui panels (calibration, tuning, device, recording, exercise) are docked at\n"
       "the right, beside the view (P toggles them).\n"
       "--record writes the live stream (crash-safe) in the recording format (a file that cannot be\n"
       "made stops the run at once, exit status 2); the pose datagram goes\n"
       "to --udp (default 127.0.0.1:39545; --no-udp: none) and VMC over OSC to --vmc (port 39539 if\n"
       "none is given; nothing listens): the tracked arm's bones of the drawn model (--model) with their\n"
       "positions, --vmc-mode non-normalised (default, as the VMC spec recommends: the model's own\n"
       "bone rotations) or normalised (identity rest rotations, for VRM 0.x receivers when --model has\n"
       "rotated bones), at most --vmc-rate bundles per second (default 60; at or above the 100 Hz\n"
       "samples: every sample), with the tracking state in /VMC/Ext/OK (docs/vmc.md). --exercise runs\n"
       "a rehabilitation exercise live, as the Exercise tab starts one (the patient's view over the 3-D\n"
       "view, the panels hidden until P), for --exercise-seconds (default 3600) or until the reach\n"
       "targets are done; --report writes its report into DIR at its end (as exercise does, --patient\n"
       "and --patient-name carried into it); with --simulate-patient the simulator's motion is a\n"
       "patient doing it (as `simulate --exercise`, --impairment F from 0 to 1). With no display (or\n"
       "--headless) the run is rendered with EGL for --seconds (default 15) and --frames frames\n"
       "(default 12) go on a PNG contact sheet (--out, default armtracker-view.png). Prints frame\n"
       "time, the newest sample's age when its frame is submitted, and the link statistics.\n"
       "A session (the Exercise tab's or --exercise's) with a patient id is recorded in the patients'\n"
       "history (as `exercise --patient` records it; --db FILE, default under $XDG_DATA_HOME), and the\n"
       "Exercise tab lists that patient's last sessions.\n"
       "Window: drag to orbit (left) or pan (right), wheel to zoom, 1-4 camera presets, T trails,\n"
       "G sensor axes, Y yaw reset (the arm is in the T-pose now: G's heading is re-aligned, as the Device\n"
       "tab's 'Yaw reset (arm in T-pose)' does, and recorded with --record), P panels, Ctrl+plus / Ctrl+minus / Ctrl+0 text size (or A+ / A- at the tabs'\n"
       "end), drag the panels' left edge to resize them, Esc quits; shaders in shaders/ reload when\n"
       "saved. A status bar under the view shows the source, rate, link, fps and the sample's age; a\n"
       "heading badge above it turns amber ('heading: gyro only') while the filter distrusts the\n"
       "magnetometer, and the Device tab says why.\n"
       "\n",
       runView},
      {"screenshot", "render one frame headless (EGL) to a PNG: a given pose, or a recording at time T",
       "usage: armtracker screenshot --out FILE.png (--quat W,X,Y,Z --elbow DEG | --replay REC.csv --at T)\n"
       "                             [--size WxH] [--model FILE.glb|.gltf] [--rig FILE]\n"
       "                             [--camera front|side|top|three-quarter] [--no-trails] [--no-gizmo] [--panels]\n"
       "                             [track's options]\n"
       "\n"
       "--panels draws the viewer's ImGui panels over the frame. --quat is q_u, the upper arm's orientation in the paper's frame G (identity = the T-pose), and\n"
       "--elbow the flexion in degrees; --replay tracks the recording and draws its state at T seconds\n"
       "with the last 4 s of elbow and wrist paths. Default size 1280x720, camera three-quarter.\n"
       "\n",
       runScreenshot},
      {"make-model", "generate the skinned human model (.glb) for given body measurements",
       "usage: armtracker make-model [--height M] [--upper-arm M] [--forearm M] [--build slim|average|broad]\n"
       "                             --out FILE.glb\n"
       "\n"
       "Writes a glTF 2.0 binary: a smooth human figure (blended capsules and ellipsoids,\n"
       "polygonised) with a VRM-named humanoid skeleton in T-pose, skin weights, normals and PBR\n"
       "materials; the tracked right arm has its own material. Metres, +Y up, facing +Z.\n"
       "Defaults: height 1.75 m, average build, upper arm 0.186 H and forearm 0.146 H; --upper-arm\n"
       "and --forearm set the shoulder-elbow and elbow-wrist joint distances exactly (the tracker's\n"
       "l_u, l_f), each within 0.6 .. 1.4 x its default.\n"
       "\n",
       runMakeModel},
      {"virtual-device", "a pseudo-terminal that streams simulated motion as tracker-link frames, or as a UM7 that answers",
       "usage: armtracker virtual-device [--motion NAME] [--speed slow|medium|rapid] [--seconds S] [--seed N]\n"
       "                                 [--link PATH] [--pace X] [--corrupt P] [--loss P]\n"
       "                                 [--unplug-every S] [--unplug-for S] [--fault-seed N] [--first-stamp-us N]\n"
       "                                 [--protocol link|um7] [--um7-broadcast FORM] [--um7-rate HZ]\n"
       "                                 [--um7-baud B] [--um7-single-registers]\n"
       "\n"
       "Creates a pseudo-terminal, prints the path of a stable symlink to it (default\n"
       "/tmp/armtracker-vdev-XXXXXX/tty, or --link PATH) and streams the simulator's motion (default\n"
       "reach_forward, medium, 60 s, seed 1) as real tracker-link frames (firmware/link) at 100 Hz, X\n"
       "times real time (--pace, default 1). Faults: --corrupt P corrupts each byte with probability P,\n"
       "--loss P drops each frame with probability P, --unplug-every S closes the pty every S seconds for\n"
       "--unplug-for seconds (default 1) and then replugs it at the same path. --first-stamp-us sets the\n"
       "first tracker time stamp (near 4294967295 to exercise the wrap). --protocol um7 is a UM7 on a\n"
       "USB-serial adapter instead (no potentiometer), as its datasheet describes it: it answers reads,\n"
       "writes (applying rates and baud) and commands (GET_FW_REVISION, FLASH_COMMIT, ...), refuses bad\n"
       "checksums, unknown addresses and batches past the register arrays with the datasheet's error\n"
       "replies, broadcasts what its rate registers say (power-up: --um7-broadcast all-raw|raw|processed|\n"
       "all-processed at --um7-rate HZ, default all-raw at 100 Hz, health at 1 Hz, --um7-baud 115200;\n"
       "--um7-single-registers sends every register in a packet of its own), drops broadcasts its baud\n"
       "cannot carry (COMM_OVERFLOW in health) and sends noise to a host at another baud; an unplug is a\n"
       "power cycle. Connect with `armtracker track --device PATH` or `armtracker view --device PATH`.\n"
       "Ctrl-C stops it.\n"
       "\n",
       runVirtualDevice},
      {"export", "track a recording and write it as BVH, glTF 2.0 animation or ISB joint angles",
       "usage: armtracker export --in REC.csv --format bvh|gltf|angles --out FILE [--upper-arm M] [--forearm M]\n"
       "                         [--side right|left] [--init tpose] [--lever-arm on|off] [--filter NAME]\n"
       "                         [--params FILE] [--fps HZ] [--yaw-reset-at T]...\n"
       "\n"
       "Tracks the recording as `armtracker track` does, in the T-pose frame G (--init accmag is\n"
       "refused: the exports need G), and prints what the lever-arm alignment did as track does\n"
       "(--lever-arm off: the T-pose's tilt alignment alone). Then writes\n"
       "  bvh     a humanoid hierarchy (Hips .. Head, shoulders, arms, forearms, hands, legs) in\n"
       "          its T-pose, metres, Y up, facing +Z; the tracked arm's shoulder and elbow move\n"
       "  gltf    the human model (.glb) with the recorded motion as an animation\n"
       "  angles  CSV t,plane_of_elevation_deg,elevation_deg,axial_rotation_deg,elbow_flexion_deg:\n"
       "          ISB angles (Wu et al. 2005) of the humerus relative to the T-pose body frame\n"
       "BVH and glTF frames are 1/HZ apart (default: the recording's median sample interval),\n"
       "interpolated between samples. Defaults: right arm, 0.30 m, 0.25 m, filter robust.\n"
       "\n",
       runExport},
      {"exercise", "score a recording with a rehabilitation exercise (reach, rom, path) and write a report",
       "usage: armtracker exercise reach|rom|path --replay REC.csv --report DIR [--level 1|2|3] [--seed N]\n"
       "                           [--movement shoulder_flexion|shoulder_abduction|elbow_flexion] (rom)\n"
       "                           [--shape circle|figure_eight|line] (path)\n"
       "                           [--patient ID [--db FILE]] [--patient-name NAME] [track's options]\n"
       "\n"
       "Tracks the recording (as track does) and runs one exercise over the samples after the T-pose\n"
       "window, without a window: reach (seeded targets in the reachable workspace, touched by holding\n"
       "the wrist inside; reach time and score per target), rom (ISB shoulder flexion/extension,\n"
       "abduction/adduction and elbow flexion, session maxima beside normal ranges, repetitions of\n"
       "--movement, default shoulder_flexion) or path (trace a path scaled to the reach, default circle;\n"
       "deviation RMS/max, laps). Prints the summary and writes the report: DIR/report.html (one\n"
       "self-contained page: patient, date, side, exercise, level, results against the normal ranges,\n"
       "score out of its maximum, charts; prints on A4), DIR/report.pdf (the same on A4 pages),\n"
       "DIR/summary.json, DIR/samples.csv and DIR/plot.png (the charts). --patient and --patient-name\n"
       "are carried into the report as given. Defaults: level 1, seed 1.\n"
       "--patient ID also records the session (time, exercise, parameters, summary, the report's\n"
       "directory) in the history database --db FILE (default $XDG_DATA_HOME/armtracker/history.sqlite,\n"
       "else ~/.local/share/armtracker/history.sqlite); `armtracker history` lists them. A database that\n"
       "cannot be used (not SQLite, a newer schema) stops the run before the report, exit status 2.\n"
       "\n",
       runExercise},
      {"history", "a patient's recorded exercise sessions, and their trends as an HTML page",
       "usage: armtracker history --patient ID [--db FILE] [--out DIR]\n"
       "\n"
       "Prints one line per session that `armtracker exercise --patient ID` recorded, oldest first:\n"
       "time (UTC), exercise, level, duration, score, the shoulder flexion, abduction and elbow\n"
       "flexion maxima, and the reach times, repetitions or path deviation. --out DIR writes\n"
       "DIR/progress.html, a self-contained page with line charts of the range-of-motion maxima, reach\n"
       "times and scores across the sessions. --db as for exercise (the file must exist); a database\n"
       "of schema version 1 is migrated, one newer than this armtracker knows is refused (exit 2).\n"
       "\n",
       runHistory},
  };
  return table;
}

void printUsage(const char* name, SharedOptions shared) {
  for (const auto& c : commands()) {
    if (std::strcmp(c.name, name) != 0) continue;
    std::printf("%s%s%s", c.usage, shared == SharedOptions::kTracking ? kTrackingOptionsHelp : "",
                shared == SharedOptions::kNone ? "" : kFilterOptionsHelp);
  }
}

namespace {

void printOverview() {
  std::printf(
      "armtracker - a 4-DOF wearable arm motion tracker (one IMU on the upper arm, a\n"
      "potentiometer on the elbow)\n\nusage: armtracker COMMAND [OPTIONS]   (armtracker COMMAND --help for its options)\n\ncommands:\n");
  for (const auto& c : commands()) std::printf("  %-10s %s\n", c.name, c.summary);
}

}  // namespace
}  // namespace armtracker::cli

int main(int argc, char** argv) {
  using namespace armtracker::cli;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    printOverview();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> words(argv + 2, argv + argc);
  for (const auto& command : commands()) {
    if (name != command.name) continue;
    try {
      return command.run(words);
    } catch (const UsageError& e) {
      std::fprintf(stderr, "armtracker %s: %s\n\n%s", command.name, e.what(), command.usage);
      return 2;
    } catch (const armtracker::io::CsvError& e) {
      std::fprintf(stderr, "armtracker %s: %s\n", command.name, e.what());
      return 2;
    } catch (const InputError& e) {  // a recording that cannot be tracked as it is
      std::fprintf(stderr, "armtracker %s: %s\n", command.name, e.what());
      return 2;
    } catch (const armtracker::assets::AssetError& e) {  // a model file that cannot be used
      std::fprintf(stderr, "armtracker %s: %s\n", command.name, e.what());
      return 2;
    } catch (const armtracker::history::HistoryError& e) {  // a history database that cannot be used
      std::fprintf(stderr, "armtracker %s: %s\n", command.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "armtracker %s: %s\n", command.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "armtracker: unknown command '%s'\n\n", name.c_str());
  printOverview();
  return 2;
}
