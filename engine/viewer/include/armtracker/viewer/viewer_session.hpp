#pragma once
// What the viewer's panels act on: the running pipeline (replaced on connect / disconnect),
// its source (simulator, serial port, virtual device, replay with its ReplayControl), the
// calibration wizard, presets and profiles, auto-tune, and the recorder hook. Each frame the
// loop asks for the panels' snapshot (views()), draws, and hands the edits back (apply())
// after presenting: the panels never touch the pipeline themselves (docs/conventions.md,
// "Panels and the frame loop"). It runs threads (the pipeline's worker, the virtual device's
// streamer, auto-tune) and reads and writes files, which ui/'s panels never do, so it is a
// library of its own above them (engine/viewer).
#include <atomic>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/calibration/wizard.hpp"
#include "armtracker/device/virtual_device.hpp"
#include "armtracker/pipeline/shared_exercise_session.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/tuning/autotune.hpp"
#include "armtracker/ui/mag_trust_monitor.hpp"
#include "armtracker/ui/panels.hpp"

namespace armtracker::viewer {

// The recorder (io/recorder.hpp, issue 7) plugs in here: start(file) begins writing the
// pipeline's samples (through PipelineParams::on_state), stop() closes the file, and
// recorded_s() says how much is written. Unset functions = no recorder in this build: the
// recording panel says so and offers no button.
// What stopping a recording did, for the panel: "wrote 812 rows to F", or why not.
struct RecordingResult {
  bool ok = true;
  std::string message;
};
struct RecorderHooks {
  // Throws (std::runtime_error naming the file and the reason) if the file cannot be made:
  // the panel shows that at once, and nothing is recorded.
  std::function<void(const std::string& file)> start;
  std::function<RecordingResult()> stop;
  std::function<double()> recorded_s;
  // Called on the worker for every state while recording; becomes PipelineParams::on_state.
  std::function<void(const pipeline::ArmState&, const pipeline::RawSample&)> on_state;
  // Called for a state published without a sample (link lost, failed); becomes
  // PipelineParams::on_status.
  std::function<void(const pipeline::ArmState&)> on_status;
  bool available() const { return static_cast<bool>(start) && static_cast<bool>(stop); }
};

// Auto-tune on a live source (the simulator, a device) fits the noises to the pipeline's last
// kAutoTuneWindow_s of samples: 30 s, inside the diagnostics ring's 41 s at 100 Hz
// (pipeline::TuningChannel::kDiagnosticsCapacity), long enough for the search's skipped first
// 3 s plus the meter's 10 s window twice over. It refuses a window shorter than
// kAutoTuneMinWindow_s (just after a connect): the 3 s skip and one meter window.
constexpr double kAutoTuneWindow_s = 30.0;
constexpr double kAutoTuneMinWindow_s = 13.0;

// The recording auto-tune runs on from the diagnostics ring (oldest first): the raw IMU
// readings of the samples in the last `window_s` seconds before the newest, with the
// potentiometer where every one has it. No truth: G of the live run is not the G a tracking
// of this window would find, and the fit never reads truth anyway.
ArmRecording recordingFromDiagnostics(const std::vector<pipeline::FilterDiagnosticsSample>& ring, double window_s);

class ViewerSession {
 public:
  // `simulator` is what a "simulator" request runs. Starts nothing until connect().
  ViewerSession(pipeline::PipelineParams params, pipeline::SimulatorSourceParams simulator, RecorderHooks recorder = {});
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  // Stops the running pipeline (if any) and starts one on the requested source. A replay
  // file is read here, so a bad file is reported (in the device panel, or thrown with
  // `throw_errors`) instead of failing on the worker.
  void connect(const ui::SourceRequest& request, bool throw_errors = false);
  void disconnect();
  bool connected() const { return pipeline_ != nullptr; }
  // The arm being tracked (side, l_u, l_f): the command line's, or a profile's once it is used.
  // The viewer draws this arm.
  const ArmGeometry& geometry() const { return params_.tracking.geometry; }
  // The running pipeline; connected() must be true.
  pipeline::Pipeline& pipeline() { return *pipeline_; }
  void setReplaySpeed(double speed) { replay_control_->setSpeed(speed); }
  // The history database a session with a patient id is recorded in (`view --db FILE`);
  // default history::defaultHistoryPath().
  void setHistoryFile(std::filesystem::path file);
  // What the simulator's person is asked to do and does (set from the wizard in views()).
  const pipeline::SimulatedPersonControl& simulatedPerson() const { return *person_control_; }

  // This frame's snapshot for the panels. Also feeds the wizard the samples that arrived
  // since the previous call.
  const ui::PanelViews& views();
  // Applies the edits, then ends a running exercise whose time is up or whose reach targets
  // are all done (writing its report), so the frame loop calls it after every frame.
  void apply(const ui::PanelEdits& edits);
  ui::PanelStates& panelStates() { return panel_states_; }

 private:
  pipeline::SourceFactory factoryFor(const ui::SourceRequest& request);
  void startPipeline();
  void feedWizard();
  void applyFilterEdits(const ui::FilterEdits& edits);
  void applyCalibrationEdits(const ui::CalibrationEdits& edits);
  void applyRecordingEdits(const ui::RecordingEdits& edits);
  void applyExerciseEdits(const ui::ExerciseEdits& edits);
  void startExercise(const ui::ExerciseRequest& request);
  void stopExercise();
  void submit(const FilterConfig& config);
  void stopVirtualDevice();
  void recordInHistory();
  void refreshHistory();

  pipeline::PipelineParams params_;
  pipeline::SimulatorSourceParams simulator_;
  RecorderHooks recorder_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;
  pipeline::SourceFactory factory_;
  ui::SourceRequest source_{};
  std::uint64_t connects_ = 0;
  std::shared_ptr<pipeline::ReplayControl> replay_control_ = std::make_shared<pipeline::ReplayControl>();
  // The simulator's person, cued from the wizard's step in views().
  std::shared_ptr<pipeline::SimulatedPersonControl> person_control_ = std::make_shared<pipeline::SimulatedPersonControl>();
  std::optional<ArmRecording> recording_;  // the replayed file (auto-tune)
  std::unique_ptr<device::VirtualDevice> virtual_device_;
  std::thread streamer_;
  std::atomic<bool> stop_streaming_{false};

  FilterConfig config_;  // the newest submitted (or the start) config
  std::uint64_t config_version_submitted_ = 0;  // 0: still the pipeline's own params
  calibration::CalibrationWizard wizard_;
  std::uint64_t wizard_seen_counter_ = 0;
  std::future<tuning::AutoTuneResult> auto_tune_;
  std::string auto_tune_on_;        // what it runs on: "the recording", "the last 30 s of the simulator"
  RobustUkfParams auto_tune_start_;  // the params it started from
  bool recording_active_ = false;
  bool recording_failed_ = false;  // recording_status_ is an error
  std::string recording_file_;

  // The exercise (the Exercise tab, or view --exercise). The worker feeds whatever session the
  // slot holds (every published state, PipelineParams::on_state); the UI thread swaps it.
  struct ExerciseSlot {
    std::mutex mutex;
    std::shared_ptr<pipeline::SharedExerciseSession> session;
  };
  std::shared_ptr<ExerciseSlot> exercise_slot_ = std::make_shared<ExerciseSlot>();
  std::shared_ptr<pipeline::SharedExerciseSession> exercise_;  // the running or last session
  ui::ExercisePhase exercise_phase_ = ui::ExercisePhase::kIdle;
  ui::ExerciseRequest exercise_request_;
  std::uint64_t exercise_sessions_ = 0;
  std::string exercise_report_dir_;   // the running session's report folder ("" = none)
  std::string exercise_written_dir_;  // where the last report was written
  std::optional<exercise::ExerciseSummary> exercise_summary_;
  std::string exercise_status_;
  bool exercise_failed_ = false;
  // The patients' history (history/history.hpp): where sessions are recorded, and the tab's
  // patient's last ones, read again when the patient or the history changes.
  std::filesystem::path history_file_;
  std::string history_patient_;
  std::uint64_t history_changes_ = 0, history_read_ = ~std::uint64_t{0};
  std::vector<std::string> history_lines_;

  std::vector<std::string> ports_;
  std::vector<pipeline::FilterDiagnosticsSample> diagnostics_;
  ui::MagTrustMonitor mag_trust_;  // the heading badge's and the Device tab's magnetometer readout
  ui::PanelViews views_;
  ui::PanelStates panel_states_;
  std::string device_error_, filter_status_, calibration_status_, recording_status_;
};

}  // namespace armtracker::viewer
