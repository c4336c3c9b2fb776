#pragma once
// The viewer's panels (after Dear ImGui's demo; docs/conventions.md, "Panels and the frame
// loop"): each draws from a snapshot the app made this frame (XxxView) and writes what the
// person asked for into XxxEdits; the app applies the edits between frames. No filter maths,
// threads or I/O in here. Panel-local widget state (text being typed, the selected plot)
// lives in XxxPanelState, owned by the app.
//
// All five share one window docked at the right edge (panelRect()), one tab each; the 3-D
// view is drawn beside it, never under it.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/calibration/wizard.hpp"
#include "armtracker/exercise/session.hpp"
#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/tuning/nis.hpp"
#include "armtracker/ui/mag_trust_monitor.hpp"

namespace armtracker::ui {

// ---- calibration wizard ----
struct CalibrationEdits {
  bool begin = false, next = false, back = false;
  std::optional<calibration::WizardStep> go_to;
  std::optional<ArmSide> side;
  std::optional<std::pair<double, double>> measured_segments_m;  // upper arm, forearm
  std::optional<double> height_m;
  std::optional<std::string> save_profile, load_profile;  // user names
  bool use_profile = false;  // apply the wizard's profile to the running tracker
};
struct CalibrationPanelState {
  char user[65] = "default";
  float upper_arm_m = 0.30f, forearm_m = 0.25f, height_m = 1.75f;
};
struct CalibrationView {
  const calibration::CalibrationWizard* wizard = nullptr;
  std::vector<std::string> profiles;  // saved user names
  std::string status;                 // the last save/load result
  // On the built-in simulator, what its person (who follows the wizard) is doing, e.g.
  // "moving into the T-pose" or "holding the T-pose: press Begin"; empty on other sources.
  std::string simulated_person;
};
void drawCalibrationPanel(const CalibrationView& view, CalibrationEdits& edits, CalibrationPanelState& state);

// ---- noise tuning ----
struct FilterView {
  std::string filter_name = "robust";
  FilterConfig config{};                 // the newest submitted (or the start) config
  std::uint64_t submitted_version = 0, applied_version = 0;
  std::vector<pipeline::FilterDiagnosticsSample> diagnostics;  // oldest first
  // The consistency statistic over the last tuning::kNisWindow_s of `diagnostics`
  // (tuning::consistencyStats, what auto-tune reports too).
  tuning::NisWindowStats accel_nis{}, mag_nis{};
  // Per diagnostics sample that carries the source's truth (the simulator, a replayed
  // recording with truth columns); empty without truth.
  std::vector<float> orientation_error_deg;  // upper arm, geodesic angle
  std::vector<float> wrist_error_cm;         // wrist position (eq. (6)), shoulder at the origin
  std::vector<std::string> presets;
  bool auto_tune_available = false;      // a source runs, the robust filter, no auto-tune running
  std::string auto_tune_on;              // "the recording" (a replay) or "the last 30 s"
  std::string status;                    // the last preset / auto-tune result
};
struct FilterEdits {
  std::optional<FilterConfig> submit;    // a knob moved: the whole new config
  std::optional<std::string> save_preset, load_preset;
  bool auto_tune = false;
  bool reset_defaults = false;
};
struct NoisePanelState {
  char preset[65] = "my-preset";
  int plot = 0;  // 0 NIS, 1 raw gyro, 2 raw accel, 3 raw mag, 4 heading innovation, 5 errors vs truth
};
void drawNoisePanel(const FilterView& view, FilterEdits& edits, NoisePanelState& state);
// The consistency meter's colour and words for one sensor, for the panel and the tests. The
// colour shows the direction: green consistent, red a mean NIS too large (noise too small, the
// filter overconfident), blue too small (noise too large, underconfident), grey no data.
enum class MeterColour { kGrey, kGreen, kRed, kBlue };
struct NisMeter {
  float fill = 0.0f;   // bar fill, [0, 1]: 0.5 at mean = dof, log scale over [dof/1000, 1000 dof]
  MeterColour colour = MeterColour::kGrey;
  std::string overlay;  // on the bar: "accel: mean 0.00612 (dof 2)"
  std::string text;     // under it: the verdict, mean/dof and the share inside the band
};
NisMeter nisMeter(const char* label, const tuning::NisWindowStats& stats, int dof);

// ---- device ----
enum class SourceKind { kSimulator, kSerial, kVirtualDevice, kReplay };
struct SourceRequest {
  SourceKind kind = SourceKind::kSimulator;
  std::string path;  // serial port or replay file
  // A serial port or the virtual device: what it speaks (the tracker link, or a UM7 connected
  // directly, with the setup DeviceSource sends it); path, protocol and um7_setup are used.
  pipeline::DeviceSourceParams device{};
};
// The heading (docs/viewer.md, "The heading"): the upper arm's heading in G, the yaw resets and
// what the filter makes of the magnetometer; the Device tab shows it, the badge over the view
// (view_status.hpp) too.
struct HeadingView {
  bool tracking = false;     // the newest state is kTracking: a yaw reset applies at the next sample
  double heading_deg = 0.0;  // of the upper arm in G (headingAboutVertical_rad), deg; with tracking
  std::uint64_t yaw_resets = 0;  // in this run (ArmState::yaw_resets)
  double last_yaw_reset_t_s = std::numeric_limits<double>::quiet_NaN();  // sample time; NaN = none
  MagTrustReadout mag{};
};
// "magnetometer: field strength off for 2.3 s", the Device tab's line (and the badge's reason).
std::string magnetometerLine(const MagTrustReadout& mag);
// "heading reset 2 times, last at t = 12.34 s" or "no yaw reset in this run".
std::string yawResetStatus(const HeadingView& heading);
struct DeviceView {
  std::vector<std::string> ports;   // device::listCandidatePorts()
  bool running = false;
  SourceRequest source{};           // what runs (or last ran); connects counts the connects
  std::uint64_t connects = 0;
  pipeline::PipelineStats stats{};
  std::string error;                // the last connect failure
  HeadingView heading{};
};
struct DeviceEdits {
  std::optional<SourceRequest> connect;
  bool disconnect = false;
  bool rescan_ports = false;
  bool yaw_reset = false;  // "Yaw reset (arm in T-pose)", or the Y key (Pipeline::requestYawReset)
};
struct DevicePanelState {
  int kind = 0;
  int port = 0;
  int protocol = 0;  // 0 tracker link, 1 UM7 connected directly
  // UM7 setup (um7::ConfigParams): broadcast form 0..3 (um7::Broadcast) or 4 = keep its
  // rates; rate 1..255 Hz; baud 0 = stay at the port's, else kUm7Bauds[baud - 1].
  int um7_broadcast = 0;
  int um7_rate_hz = 100;
  int um7_baud = 0;
  // The choices follow each new connection (made here, or by the command line), so they
  // name what runs until the user picks something else.
  std::uint64_t shown_connect = 0;
  char replay_file[256] = "";
};
inline constexpr unsigned kUm7Bauds[] = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
// The panel's choices set to what runs (view.source), once per new connection.
void syncDevicePanel(const DeviceView& view, DevicePanelState& state);
// What Connect asks for with these choices: the kind, the port or file, the protocol and the
// UM7 setup.
SourceRequest deviceRequest(const DeviceView& view, const DevicePanelState& state);
void drawDevicePanel(const DeviceView& view, DeviceEdits& edits, DevicePanelState& state);

// ---- recording and replay ----
struct ReplayView {
  double position_s = 0.0, duration_s = 0.0, speed = 1.0;
  bool paused = false;
};
struct RecordingView {
  bool recorder_available = false;  // a recorder hook is installed (io/recorder.hpp)
  bool recording = false;
  std::string file;                 // being written
  double recorded_s = 0.0;
  std::optional<ReplayView> replay; // set while the source is a replay
  std::string status;               // what the last start or stop did
  bool status_is_error = false;     // ... and it failed: drawn in red
};
struct RecordingEdits {
  std::optional<std::string> start_recording;  // file name
  bool stop_recording = false;
  std::optional<double> speed, seek_s;
  std::optional<bool> paused;
};
struct RecordingPanelState {
  char file[256] = "armtracker-recording.csv";
  // The seek slider's value while it is dragged: the replay's position moves on meanwhile, so
  // the slider holds the user's value until release, then seeks to it.
  std::optional<double> seek_drag_s;
};
void drawRecordingPanel(const RecordingView& view, RecordingEdits& edits, RecordingPanelState& state);

// ---- exercise session (the therapist's side; the patient's is patient_view.hpp) ----
// One session as the Exercise tab (or `view --exercise`) starts it. The arm (side, l_u, l_f)
// is not chosen here: it is the one tracked, ViewerSession::geometry() (the calibration
// profile in use, or the command line's).
struct ExerciseRequest {
  exercise::ExerciseConfig config{};  // kind, level 1..3, seed, movement (rom), shape (path); geometry ignored
  // Session length, s of exercise time (pauses excluded), [5, 3600]; a reach session also
  // ends when its last target is touched or missed.
  double duration_s = 120.0;
  std::string patient_id, patient_name;  // for the report; either may be empty
  // Where Stop writes the report (report.html, report.pdf, summary.json, samples.csv,
  // plot.png: exercise_report/report.hpp); empty =
  // no report. With report_in_subfolder, in a new folder per session inside it,
  // PATIENT-EXERCISE-YYYYmmdd-HHMMSS; without (view --exercise --report DIR), in it directly.
  std::string report_folder = "exercise-reports";
  bool report_in_subfolder = true;
};
// Idle: nothing started (or the last summary dismissed); complete: stopped, the summary shown.
enum class ExercisePhase { kIdle, kRunning, kPaused, kComplete };
const char* exercisePhaseName(ExercisePhase phase);  // "idle", "running", "paused", "complete"
struct ExerciseView {
  ExercisePhase phase = ExercisePhase::kIdle;
  std::uint64_t sessions = 0;  // started so far: the frame loop hides the panels when it grows
  ExerciseRequest request{};   // the running (or last) session's
  ArmGeometry geometry{};      // the arm being tracked, which a started session uses
  exercise::ExerciseProgress progress{};
  std::vector<exercise::RomGauge> gauges;  // rom: the session maxima against normal ranges
  exercise::ExerciseOverlay overlay{};     // drawn in the 3-D view while running or paused
  double elapsed_s = 0.0;                  // exercise time so far (from the first tracked sample)
  double remaining_s = 0.0;                // duration_s − elapsed_s, ≥ 0
  std::optional<exercise::ExerciseSummary> summary;  // complete
  std::string report_dir;                  // complete: where the report was written, "" if none
  std::string status;                      // the last start / stop result
  bool status_is_error = false;            // ... and it failed: drawn in red
  // The tab's patient's last sessions in the history database (history/history.hpp), newest
  // first, one line each; or the one line that says why they cannot be read. Empty without a
  // patient id.
  std::vector<std::string> history;
  std::string history_file;                // where a session with a patient id is recorded
};
struct ExerciseEdits {
  std::optional<ExerciseRequest> start;
  std::optional<bool> paused;
  bool stop = false;     // ends the session, writes the report
  bool dismiss = false;  // complete → idle (the summary leaves the patient's view)
};
struct ExercisePanelState {
  int kind = 0;      // 0 reach, 1 range of motion, 2 path
  int level = 0;     // 0..2 = level 1..3
  int movement = 0;  // exercise::RomMovement
  int shape = 0;     // exercise::PathShape
  int duration_s = 120;
  char patient_id[65] = "";
  char patient_name[129] = "";
  char report_folder[256] = "exercise-reports";
};
// What Start asks for with these choices (the panel's fields, clamped to their ranges).
ExerciseRequest exerciseRequest(const ExercisePanelState& state);
void drawExercisePanel(const ExerciseView& view, ExerciseEdits& edits, ExercisePanelState& state);

// ---- the docked window ----
enum class PanelTab { kCalibration, kTuning, kDevice, kRecording, kExercise };
struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;  // pixels, origin top left
};
// The column's layout, the person's to change: its width (they drag its left edge) and the
// text size (the A- / A+ tabs; in the window also Ctrl+minus, Ctrl+plus and Ctrl+0).
struct PanelLayout {
  float width_px = 0.0f;    // as last dragged; 0 = the default for the display
  float text_scale = 1.0f;  // [kMinTextScale, kMaxTextScale]; 1 = 15 px text
};
inline constexpr float kMinTextScale = 0.75f, kMaxTextScale = 2.5f;
// One step up (+1) or down (-1) in eighths, clamped to the range; 0 resets to 1.
float steppedTextScale(float scale, int step);
// The column at the right edge the panels occupy; the 3-D view has the rest, [0, x). By
// default 38 % of the width, between 320 and 460 px, times the text scale; a dragged width is
// kept. Either way at least 240 px wide, and leaving the view at least 240 px.
PanelRect panelRect(int display_width, int display_height, const PanelLayout& layout = {});
// Everything the panels show this frame, and what they asked for.
struct PanelViews {
  CalibrationView calibration;
  FilterView filter;
  DeviceView device;
  RecordingView recording;
  ExerciseView exercise;
};
struct PanelEdits {
  CalibrationEdits calibration;
  FilterEdits filter;
  DeviceEdits device;
  RecordingEdits recording;
  ExerciseEdits exercise;
};
struct PanelStates {
  CalibrationPanelState calibration;
  NoisePanelState noise;
  DevicePanelState device;
  RecordingPanelState recording;
  ExercisePanelState exercise;
  PanelLayout layout;
  std::optional<PanelTab> select_tab;  // selects this tab on the next frame, then clears
};
// Between ImGuiLayer::beginFrame() and endFrame(). A drag of the column's edge and the text
// size tabs change states.layout, which the frame loop lays the next frame out by.
void drawPanels(const PanelViews& views, PanelEdits& edits, PanelStates& states, int display_width, int display_height);

}  // namespace armtracker::ui
