#include "armtracker/viewer/viewer_session.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "armtracker/device/serial_port.hpp"
#include "armtracker/exercise_report/report.hpp"
#include "armtracker/history/history.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/ui/config_store.hpp"
#include "armtracker/ui/tune_report.hpp"
#include "armtracker/tracking/output_frame.hpp"

namespace armtracker::viewer {

namespace {

// Diagnostics shown in the plots: 10 s at 100 Hz, the meter's window (tuning::kNisWindow_s).
constexpr std::size_t kPlotSamples = 1000;

// The raw readings the worker received with this sample (the wizard's and auto-tune's input).
ImuSample imuSampleOf(const pipeline::FilterDiagnosticsSample& d) {
  ImuSample s;
  s.t_s = d.t_s;
  s.gyro_sensor_rad_s = Eigen::Vector3d(d.gyro_sensor_rad_s[0], d.gyro_sensor_rad_s[1], d.gyro_sensor_rad_s[2]);
  s.accel_sensor_mps2 = Eigen::Vector3d(d.accel_sensor_mps2[0], d.accel_sensor_mps2[1], d.accel_sensor_mps2[2]);
  s.mag_sensor_ut = Eigen::Vector3d(d.mag_sensor_ut[0], d.mag_sensor_ut[1], d.mag_sensor_ut[2]);
  return s;
}

std::string sourceWords(ui::SourceKind kind) {
  switch (kind) {
    case ui::SourceKind::kSimulator: return "the simulator";
    case ui::SourceKind::kSerial: return "the device";
    case ui::SourceKind::kVirtualDevice: return "the virtual device";
    case ui::SourceKind::kReplay: return "the replay";
  }
  return "the source";
}

// A name that is safe as a folder name: letters, digits, '-' and '_'; others become '_'.
std::string folderSafe(const std::string& text) {
  std::string out;
  for (const char c : text) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}


std::vector<std::string> portNames() {
  std::vector<std::string> names;
  for (const auto& p : device::listCandidatePorts()) names.push_back(p.string());
  return names;
}

}  // namespace

ArmRecording recordingFromDiagnostics(const std::vector<pipeline::FilterDiagnosticsSample>& ring, double window_s) {
  ArmRecording recording;
  if (ring.empty()) return recording;
  const double from_t_s = ring.back().t_s - window_s;
  bool every_pot = true;
  for (const pipeline::FilterDiagnosticsSample& d : ring) {
    if (d.t_s <= from_t_s) continue;
    recording.samples.push_back(imuSampleOf(d));
    every_pot = every_pot && std::isfinite(d.pot_counts);
    if (every_pot) recording.pot_raw.push_back(static_cast<int>(std::lround(d.pot_counts)));
  }
  if (!every_pot) recording.pot_raw.clear();
  return recording;
}

ViewerSession::ViewerSession(pipeline::PipelineParams params, pipeline::SimulatorSourceParams simulator, RecorderHooks recorder)
    : params_(std::move(params)),
      simulator_(std::move(simulator)),
      recorder_(std::move(recorder)),
      config_(params_.tracking.filters),
      ports_(portNames()) {
  try {
    history_file_ = history::defaultHistoryPath();
  } catch (const std::exception&) {
    // No XDG_DATA_HOME or HOME: a session with a patient id says so when it is recorded.
  }
  // Every published state goes to the recorder's hook and to the exercise in the slot, if any.
  params_.on_state = [on_state = recorder_.on_state, slot = exercise_slot_](const pipeline::ArmState& state,
                                                                             const pipeline::RawSample& sample) {
    if (on_state) on_state(state, sample);
    std::shared_ptr<pipeline::SharedExerciseSession> session;
    {
      const std::lock_guard<std::mutex> lock(slot->mutex);
      session = slot->session;
    }
    if (session) session->update(state);
  };
  if (recorder_.on_status) params_.on_status = recorder_.on_status;
  // The wizard starts from the arm being tracked (the command line's --side and lengths).
  calibration::CalibrationProfile start;
  start.geometry = params_.tracking.geometry;
  wizard_ = calibration::CalibrationWizard({}, start);
}

ViewerSession::~ViewerSession() {
  disconnect();
  if (auto_tune_.valid()) auto_tune_.wait();
}

void ViewerSession::stopVirtualDevice() {
  stop_streaming_.store(true);
  if (streamer_.joinable()) streamer_.join();
  virtual_device_.reset();
  stop_streaming_.store(false);
}

void ViewerSession::disconnect() {
  if (pipeline_) pipeline_->stop();
  pipeline_.reset();
  stopVirtualDevice();
}

pipeline::SourceFactory ViewerSession::factoryFor(const ui::SourceRequest& request) {
  switch (request.kind) {
    case ui::SourceKind::kSimulator:
      return [sim = simulator_, person = person_control_] { return std::make_unique<pipeline::SimulatorSource>(sim, person); };
    case ui::SourceKind::kSerial: {
      pipeline::DeviceSourceParams device = request.device;
      device.path = request.path;
      return [device] { return std::make_unique<pipeline::DeviceSource>(device); };
    }
    case ui::SourceKind::kVirtualDevice: {
      // A pty that streams the simulator as link frames (device/virtual_device.hpp), read
      // back through the real serial path: the whole device chain without hardware.
      virtual_device_ = std::make_unique<device::VirtualDevice>();
      sim::StreamParams stream;
      stream.protocol = request.device.protocol;
      stream.motion = simulator_.motion;
      stream.geometry = simulator_.geometry;
      stream.seconds = 3600.0;
      streamer_ = std::thread([this, stream] {
        try {
          sim::streamSimulation(*virtual_device_, stream, stop_streaming_);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "viewer: virtual device stopped: %s\n", e.what());
        }
      });
      pipeline::DeviceSourceParams device = request.device;
      device.path = virtual_device_->linkPath();
      return [device] { return std::make_unique<pipeline::DeviceSource>(device); };
    }
    case ui::SourceKind::kReplay: {
      recording_ = io::readArmRecording(request.path);  // throws io::CsvError naming file, line, column
      replay_control_->setPaused(false);
      return [recording = *recording_, name = request.path, control = replay_control_] {
        return std::make_unique<pipeline::ReplaySource>(recording, name, control, /*loop=*/true);
      };
    }
  }
  throw std::invalid_argument("unknown source kind");
}

void ViewerSession::startPipeline() {
  pipeline_ = std::make_unique<pipeline::Pipeline>(params_, factory_);
  // A re-tuned filter survives a reconnect: the new pipeline starts with the newest config.
  if (config_version_submitted_) config_version_submitted_ = pipeline_->submitFilterConfig(config_);
  pipeline_->start();
  wizard_seen_counter_ = 0;
  mag_trust_.reset();
}

void ViewerSession::connect(const ui::SourceRequest& request, bool throw_errors) {
  disconnect();
  if (request.kind != ui::SourceKind::kReplay) recording_.reset();
  try {
    factory_ = factoryFor(request);
  } catch (const std::exception& e) {
    stopVirtualDevice();
    device_error_ = e.what();
    if (throw_errors) throw;
    return;
  }
  device_error_.clear();
  source_ = request;
  ++connects_;
  startPipeline();
}

void ViewerSession::feedWizard() {
  if (!pipeline_ || wizard_.phase() != calibration::StepPhase::kCollecting) {
    wizard_seen_counter_ = diagnostics_.empty() ? wizard_seen_counter_ : diagnostics_.back().sample_counter;
    return;
  }
  for (const auto& d : diagnostics_) {
    if (d.sample_counter <= wizard_seen_counter_) continue;
    wizard_.feed(imuSampleOf(d), std::isfinite(d.pot_counts) ? std::optional<double>(d.pot_counts) : std::nullopt);
    wizard_seen_counter_ = d.sample_counter;
  }
}

const ui::PanelViews& ViewerSession::views() {
  diagnostics_.clear();
  if (pipeline_) pipeline_->diagnostics(diagnostics_, kPlotSamples);
  feedWizard();
  // The simulator's person does what the wizard's instruction says (sim/person.hpp); other
  // sources have a real person, who reads the panel.
  person_control_->setCue(sim::cueForWizard(wizard_));
  if (auto_tune_.valid() && auto_tune_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    try {
      const tuning::AutoTuneResult r = auto_tune_.get();
      FilterConfig tuned = config_;
      tuned.robust = r.params;
      submit(tuned);
      char text[160];
      std::snprintf(text, sizeof text, "; NIS cost %.3g -> %.3g", r.before.cost, r.after.cost);
      filter_status_ = "auto-tune on " + auto_tune_on_ + ": " + ui::tunedNoiseChanges(auto_tune_start_, r.params, {}) +
                       "; NIS over the last " + std::to_string(static_cast<int>(tuning::kNisWindow_s)) +
                       " s (as the meter): " + ui::nisMeanChanges(r.before.window, r.after.window) + text;
      if (r.orientation_rmse_before_deg && r.orientation_rmse_after_deg) {
        std::snprintf(text, sizeof text, "; truth (not used by the fit): orientation RMSE %.3g -> %.3g deg",
                      *r.orientation_rmse_before_deg, *r.orientation_rmse_after_deg);
        filter_status_ += text;
      }
    } catch (const std::exception& e) {
      filter_status_ = std::string("auto-tune failed: ") + e.what();
    }
  }

  ui::CalibrationView& c = views_.calibration;
  c.wizard = &wizard_;
  c.status = calibration_status_;
  c.simulated_person.clear();
  if (pipeline_ && source_.kind == ui::SourceKind::kSimulator) {
    // Settled means settled in the pose of the cue it follows, which lags a new cue by the
    // reaction time: only then is it holding what the wizard asks for now.
    const sim::PersonCue wanted = person_control_->cue(), following = person_control_->following();
    const std::string_view cue = sim::personCueName(wanted);
    if (wanted == sim::PersonCue::kFreeMotion) {
      c.simulated_person = "doing its own motion";
    } else if (following == wanted && person_control_->settled()) {
      c.simulated_person = "holding: " + std::string(cue) + (wizard_.phase() == calibration::StepPhase::kWaiting ? " (press Begin)" : "");
    } else {
      c.simulated_person = "moving: " + std::string(cue);
    }
  }
  ui::FilterView& f = views_.filter;
  f.filter_name = params_.tracking.filter_name;
  f.config = config_;
  f.submitted_version = pipeline_ ? config_version_submitted_ : 0;
  f.applied_version = pipeline_ ? pipeline_->appliedFilterConfigVersion() : 0;
  f.diagnostics = diagnostics_;
  std::vector<tuning::NisSample> nis;
  nis.reserve(diagnostics_.size());
  f.orientation_error_deg.clear();
  f.wrist_error_cm.clear();
  for (const auto& d : diagnostics_) {
    nis.push_back({d.t_s, d.accel_nis, d.mag_nis});
    // The source's truth (the simulator's, a replayed recording's) is in the T-pose frame G,
    // as the estimate is, so the two compare directly (as `armtracker evaluate` does).
    if (d.has_truth) {
      const auto& q = d.q_G_from_upperarm_wxyz;
      const auto& t = d.truth_q_G_from_upperarm_wxyz;
      const Eigen::Quaterniond estimate(q[0], q[1], q[2], q[3]), truth(t[0], t[1], t[2], t[3]);
      f.orientation_error_deg.push_back(static_cast<float>(so3::angleBetween(estimate, truth) * kDegPerRad));
      const Eigen::Vector3d wrist(d.wrist_G_m[0], d.wrist_G_m[1], d.wrist_G_m[2]);
      const Eigen::Vector3d truth_wrist(d.truth_wrist_G_m[0], d.truth_wrist_G_m[1], d.truth_wrist_G_m[2]);
      f.wrist_error_cm.push_back(static_cast<float>((wrist - truth_wrist).norm() * 100.0));
    }
  }
  // The statistic auto-tune reports (tuning::consistencyStats over the last kNisWindow_s).
  const tuning::ConsistencyStats consistency = tuning::consistencyStats(nis);
  f.accel_nis = consistency.accel;
  f.mag_nis = consistency.mag;
  f.auto_tune_available = pipeline_ != nullptr && !auto_tune_.valid() && params_.tracking.filter_name == "robust";
  f.auto_tune_on = recording_ ? "the recording" : "the last " + std::to_string(static_cast<int>(kAutoTuneWindow_s)) + " s";
  f.status = auto_tune_.valid() ? "auto-tuning on " + auto_tune_on_ + "..." : filter_status_;
  try {
    f.presets = ui::listJsonStems(ui::configDirectory() / "presets");
    c.profiles = ui::listJsonStems(ui::configDirectory() / "profiles");
  } catch (const ui::ConfigError&) {
    f.presets.clear();
    c.profiles.clear();
  }

  ui::DeviceView& d = views_.device;
  d.ports = ports_;
  // A port named on the command line (a virtual device's pty, say) is listed even where the
  // scan of /dev does not find it.
  if (source_.kind == ui::SourceKind::kSerial && std::find(d.ports.begin(), d.ports.end(), source_.path) == d.ports.end()) {
    d.ports.insert(d.ports.begin(), source_.path);
  }
  d.running = pipeline_ != nullptr;
  d.source = source_;
  d.connects = connects_;
  d.stats = pipeline_ ? pipeline_->stats() : pipeline::PipelineStats{};
  d.error = device_error_;
  mag_trust_.feed(diagnostics_);
  ui::HeadingView& heading = d.heading;
  heading = {};
  heading.mag = mag_trust_.readout();
  if (pipeline_) {
    const pipeline::ArmState latest = pipeline_->latest();
    heading.tracking = latest.status == pipeline::TrackingStatus::kTracking;
    heading.heading_deg = headingAboutVertical_rad(latest.q_G_from_upperarm) * kDegPerRad;
    heading.yaw_resets = latest.yaw_resets;
    heading.last_yaw_reset_t_s = latest.last_yaw_reset_t_s;
  }

  ui::RecordingView& r = views_.recording;
  r.recorder_available = recorder_.available();
  r.recording = recording_active_;
  r.file = recording_file_;
  r.recorded_s = recording_active_ && recorder_.recorded_s ? recorder_.recorded_s() : 0.0;
  r.status = recording_status_;
  r.status_is_error = recording_failed_;
  ui::ExerciseView& x = views_.exercise;
  x.phase = exercise_phase_;
  x.sessions = exercise_sessions_;
  x.request = exercise_request_;
  x.geometry = params_.tracking.geometry;
  x.status = exercise_status_;
  x.status_is_error = exercise_failed_;
  x.summary = exercise_phase_ == ui::ExercisePhase::kComplete ? exercise_summary_ : std::nullopt;
  x.report_dir = exercise_phase_ == ui::ExercisePhase::kComplete ? exercise_written_dir_ : "";
  x.overlay = {};
  if (exercise_ && exercise_phase_ != ui::ExercisePhase::kIdle) {
    x.progress = exercise_->progress();
    x.gauges = exercise_->gauges();
    if (exercise_phase_ != ui::ExercisePhase::kComplete) x.overlay = exercise_->overlay();
  } else {
    x.progress = {};
    x.gauges.clear();
  }
  refreshHistory();
  x.history = history_lines_;
  x.history_file = history_file_.string();
  x.elapsed_s = std::isfinite(x.progress.t_s) ? x.progress.t_s - x.progress.start_t_s : 0.0;
  x.remaining_s = std::max(0.0, exercise_request_.duration_s - x.elapsed_s);

  if (pipeline_ && source_.kind == ui::SourceKind::kReplay) {
    r.replay = ui::ReplayView{replay_control_->position_s(), replay_control_->duration_s(), replay_control_->speed(),
                              replay_control_->paused()};
  } else {
    r.replay.reset();
  }
  return views_;
}

void ViewerSession::submit(const FilterConfig& config) {
  try {
    if (pipeline_) config_version_submitted_ = pipeline_->submitFilterConfig(config);
    else ++config_version_submitted_;
    config_ = config;
  } catch (const std::invalid_argument& e) {
    filter_status_ = e.what();  // the slider's range allowed a value the filter rejects
  }
}

void ViewerSession::applyFilterEdits(const ui::FilterEdits& e) {
  if (e.submit) submit(*e.submit);
  if (e.reset_defaults) submit(FilterConfig{});
  try {
    if (e.save_preset) {
      ui::savePreset(ui::presetPath(*e.save_preset), ui::FilterPreset{params_.tracking.filter_name, config_});
      filter_status_ = "saved preset " + ui::presetPath(*e.save_preset).string();
    }
    if (e.load_preset) {
      const ui::FilterPreset preset = ui::loadPreset(ui::presetPath(*e.load_preset), config_);
      submit(preset.config);
      filter_status_ = "loaded preset " + *e.load_preset +
                       (preset.filter_name != params_.tracking.filter_name ? " (made for the " + preset.filter_name + " filter)" : "");
    }
  } catch (const ui::ConfigError& error) {
    filter_status_ = error.what();
  }
  if (e.auto_tune && pipeline_ && !auto_tune_.valid()) {
    ArmTrackingParams tracking = params_.tracking;
    tracking.filters = config_;
    ArmRecording recording;
    if (recording_) {
      recording = *recording_;
      auto_tune_on_ = "the recording";
    } else {
      std::vector<pipeline::FilterDiagnosticsSample> ring;
      pipeline_->diagnostics(ring, pipeline::TuningChannel::kDiagnosticsCapacity);
      recording = recordingFromDiagnostics(ring, kAutoTuneWindow_s);
      const double held_s = recording.samples.empty() ? 0.0 : recording.samples.back().t_s - recording.samples.front().t_s;
      auto_tune_on_ = "the last " + std::to_string(static_cast<int>(kAutoTuneWindow_s)) + " s of " + sourceWords(source_.kind);
      if (held_s < kAutoTuneMinWindow_s) {
        char text[200];
        std::snprintf(text, sizeof text, "auto-tune needs %.3g s of samples from %s and has %.3g s so far: try again in %.3g s",
                      kAutoTuneMinWindow_s, sourceWords(source_.kind).c_str(), held_s, kAutoTuneMinWindow_s - held_s);
        filter_status_ = text;
        return;
      }
    }
    auto_tune_start_ = config_.robust;
    // On a thread of its own: a 30 s window takes a few seconds, a long recording more, and
    // the frames go on meanwhile.
    auto_tune_ = std::async(std::launch::async, [recording = std::move(recording), tracking] {
      return tuning::autoTune(recording, tracking);
    });
  }
}

void ViewerSession::applyCalibrationEdits(const ui::CalibrationEdits& e) {
  if (e.side) wizard_.setSide(*e.side);
  if (e.measured_segments_m) wizard_.setMeasuredSegments(e.measured_segments_m->first, e.measured_segments_m->second);
  if (e.height_m) wizard_.setSegmentsFromHeight(*e.height_m);
  if (e.begin) wizard_.begin();
  if (e.go_to) wizard_.goTo(*e.go_to);
  if (e.next) wizard_.next();
  if (e.back) wizard_.back();
  try {
    if (e.save_profile) {
      calibration::CalibrationProfile profile = wizard_.profile();
      profile.user = *e.save_profile;
      const auto file = ui::profilePath(profile.user);
      ui::saveProfile(file, profile);
      calibration_status_ = "saved " + file.string();
    }
    if (e.load_profile) {
      const auto file = ui::profilePath(*e.load_profile);
      wizard_ = calibration::CalibrationWizard({}, ui::loadProfile(file));
      calibration_status_ = "loaded " + file.string();
    }
  } catch (const ui::ConfigError& error) {
    calibration_status_ = error.what();
  }
  if (e.use_profile) {
    // The tracking consumes the geometry, the potentiometer map and the sensor corrections
    // (gyro bias, hard and soft iron); a new pipeline with them restarts the tracking (and its
    // T-pose window) on the same source.
    const calibration::CalibrationProfile& profile = wizard_.profile();
    params_.tracking.geometry = profile.geometry;
    if (profile.potentiometer) params_.tracking.pot = *profile.potentiometer;
    if (profile.gyro_bias_sensor_rad_s) params_.tracking.gyro_bias_sensor_rad_s = *profile.gyro_bias_sensor_rad_s;
    if (profile.magnetometer) params_.tracking.magnetometer = *profile.magnetometer;
    // The built-in simulator plays the person the profile is for: their arm and lengths.
    simulator_.geometry = profile.geometry;
    if (pipeline_) {
      pipeline_->stop();
      if (source_.kind == ui::SourceKind::kSimulator) factory_ = factoryFor(source_);
      startPipeline();
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "profile in use: %s arm, upper arm %.3f m, forearm %.3f m; the tracking restarted with them and the "
                  "profile's elbow calibration and sensor corrections",
                  profile.geometry.side == ArmSide::kLeft ? "left" : "right", profile.geometry.upper_arm_length_m,
                  profile.geometry.forearm_length_m);
    calibration_status_ = text;
  }
}

void ViewerSession::applyRecordingEdits(const ui::RecordingEdits& e) {
  if (e.start_recording && recorder_.available() && !recording_active_) {
    try {
      recorder_.start(*e.start_recording);
      recording_active_ = true;
      recording_file_ = *e.start_recording;
      recording_status_.clear();
      recording_failed_ = false;
    } catch (const std::exception& error) {
      recording_status_ = error.what();
      recording_failed_ = true;
    }
  }
  if (e.stop_recording && recording_active_) {
    const RecordingResult result = recorder_.stop();
    recording_active_ = false;
    recording_status_ = result.message;
    recording_failed_ = !result.ok;
  }
  if (e.speed) replay_control_->setSpeed(*e.speed);
  if (e.paused) replay_control_->setPaused(*e.paused);
  if (e.seek_s) replay_control_->seek(*e.seek_s);
}

void ViewerSession::startExercise(const ui::ExerciseRequest& request) {
  ui::ExerciseRequest r = request;
  r.config.geometry = params_.tracking.geometry;  // the arm being tracked
  std::shared_ptr<pipeline::SharedExerciseSession> session;
  std::string report_dir;
  try {
    if (!(r.duration_s >= 5.0 && r.duration_s <= 3600.0)) {
      throw std::invalid_argument("duration = " + std::to_string(r.duration_s) + " s, expected a value in [5, 3600]");
    }
    if (!r.patient_id.empty()) history::validatePatientId(r.patient_id);  // before the session, not at its end
    session = std::make_shared<pipeline::SharedExerciseSession>(r.config);  // validates; places the targets
    if (!r.report_folder.empty()) {
      // Made now, so a folder that cannot be made is said at once, not after the session.
      std::filesystem::path dir = r.report_folder;
      if (r.report_in_subfolder) {
        const std::string& who = !r.patient_id.empty() ? r.patient_id : r.patient_name;
        dir /= folderSafe(who.empty() ? "patient" : who) + "-" + exercise::exerciseKindName(r.config.kind) + "-" +
               exercise_report::localDateTimeNow("%Y%m%d-%H%M%S");
      }
      std::error_code error;
      std::filesystem::create_directories(dir, error);
      if (error || !std::filesystem::is_directory(dir)) {
        throw std::runtime_error("cannot make the report folder " + dir.string() + ": " +
                                 (error ? error.message() : "not a folder"));
      }
      report_dir = dir.string();
    }
  } catch (const std::exception& e) {
    exercise_status_ = std::string("not started: ") + e.what();
    exercise_failed_ = true;
    return;
  }
  exercise_ = session;
  {
    const std::lock_guard<std::mutex> lock(exercise_slot_->mutex);
    exercise_slot_->session = session;
  }
  exercise_request_ = r;
  exercise_report_dir_ = report_dir;
  exercise_written_dir_.clear();
  exercise_summary_.reset();
  exercise_phase_ = ui::ExercisePhase::kRunning;
  ++exercise_sessions_;
  exercise_failed_ = false;
  exercise_status_ = std::string("running ") + exercise::exerciseKindName(r.config.kind) + " level " +
                     std::to_string(r.config.level) + (report_dir.empty() ? ", no report" : ", report to " + report_dir);
  // The tab shows what runs, whoever started it (the tab, or view --exercise).
  ui::ExercisePanelState& tab = panel_states_.exercise;
  tab.kind = static_cast<int>(r.config.kind);
  tab.level = r.config.level - 1;
  tab.movement = static_cast<int>(r.config.movement);
  tab.shape = static_cast<int>(r.config.shape);
  tab.duration_s = static_cast<int>(std::lround(r.duration_s));
  std::snprintf(tab.patient_id, sizeof tab.patient_id, "%s", r.patient_id.c_str());
  std::snprintf(tab.patient_name, sizeof tab.patient_name, "%s", r.patient_name.c_str());
  std::snprintf(tab.report_folder, sizeof tab.report_folder, "%s", r.report_folder.c_str());
}

void ViewerSession::stopExercise() {
  if (!exercise_ || (exercise_phase_ != ui::ExercisePhase::kRunning && exercise_phase_ != ui::ExercisePhase::kPaused)) return;
  {
    const std::lock_guard<std::mutex> lock(exercise_slot_->mutex);
    exercise_slot_->session.reset();  // the worker scores no more
  }
  const exercise::ExerciseSession scored = exercise_->snapshot();
  exercise_summary_ = scored.summary();
  exercise_phase_ = ui::ExercisePhase::kComplete;
  exercise_failed_ = false;
  char text[128];
  std::snprintf(text, sizeof text, "complete: score %d / %d, %d samples", exercise_->progress().score, exercise_->progress().max_score,
                exercise_summary_->samples);
  exercise_status_ = text;
  recordInHistory();
  if (exercise_report_dir_.empty()) return;
  try {
    exercise_report::ReportInfo info;
    info.patient_id = exercise_request_.patient_id;
    info.patient_name = exercise_request_.patient_name;
    info.date = exercise_report::localDateTimeNow();
    info.source = "live session";
    exercise_report::writeReport(exercise_report_dir_, scored, info);
    exercise_written_dir_ = exercise_report_dir_;
    exercise_status_ += "; report written to " + exercise_report_dir_;
  } catch (const std::exception& e) {
    exercise_status_ = std::string("report not written: ") + e.what();
    exercise_failed_ = true;
  }
}

void ViewerSession::setHistoryFile(std::filesystem::path file) {
  history_file_ = std::move(file);
  ++history_changes_;
}

// A session with a patient id goes into the patient's history, whether or not a report was
// written (its folder is recorded when there is one).
void ViewerSession::recordInHistory() {
  if (exercise_request_.patient_id.empty() || !exercise_summary_) return;
  try {
    history::HistoryDb db(history_file_);
    const std::string report = exercise_report_dir_.empty() ? "" : std::filesystem::absolute(exercise_report_dir_).string();
    db.addSession(history::sessionRecord(exercise_request_.patient_id, history::utcTimestamp(std::chrono::system_clock::now()),
                                         *exercise_summary_, report));
    exercise_status_ += "; recorded in " + exercise_request_.patient_id + "'s history";
  } catch (const std::exception& e) {
    exercise_status_ += std::string("; NOT recorded in the history: ") + e.what();
    exercise_failed_ = true;
  }
  ++history_changes_;
}

void ViewerSession::refreshHistory() {
  const std::string patient = panel_states_.exercise.patient_id;
  if (patient == history_patient_ && history_read_ == history_changes_) return;
  history_patient_ = patient;
  history_read_ = history_changes_;
  history_lines_.clear();
  if (patient.empty()) return;
  try {
    history::validatePatientId(patient);
    if (!std::filesystem::exists(history_file_)) {
      history_lines_.push_back("no sessions yet (" + history_file_.string() + ")");
      return;
    }
    history::HistoryDb db(history_file_, history::Connection::Open::kExisting);
    for (const history::SessionRecord& s : db.lastSessions(patient, 5)) history_lines_.push_back(history::sessionLine(s));
    if (history_lines_.empty()) history_lines_.push_back("no sessions yet");
  } catch (const std::exception& e) {
    history_lines_.push_back(std::string("history: ") + e.what());
  }
}

void ViewerSession::applyExerciseEdits(const ui::ExerciseEdits& e) {
  if (e.stop) stopExercise();
  if (e.paused && exercise_ && exercise_phase_ != ui::ExercisePhase::kComplete && exercise_phase_ != ui::ExercisePhase::kIdle) {
    exercise_->setPaused(*e.paused);
    exercise_phase_ = *e.paused ? ui::ExercisePhase::kPaused : ui::ExercisePhase::kRunning;
  }
  if (e.dismiss && exercise_phase_ == ui::ExercisePhase::kComplete) exercise_phase_ = ui::ExercisePhase::kIdle;
  if (e.start && exercise_phase_ != ui::ExercisePhase::kRunning && exercise_phase_ != ui::ExercisePhase::kPaused) startExercise(*e.start);
  // Time up, or every reach target done: the session ends by itself.
  if (exercise_phase_ == ui::ExercisePhase::kRunning) {
    const exercise::ExerciseProgress p = exercise_->progress();
    const double elapsed_s = std::isfinite(p.t_s) ? p.t_s - p.start_t_s : 0.0;
    if (p.finished || elapsed_s >= exercise_request_.duration_s) stopExercise();
  }
}

void ViewerSession::apply(const ui::PanelEdits& edits) {
  applyExerciseEdits(edits.exercise);
  applyFilterEdits(edits.filter);
  applyCalibrationEdits(edits.calibration);
  applyRecordingEdits(edits.recording);
  if (edits.device.yaw_reset && pipeline_) pipeline_->requestYawReset();
  if (edits.device.rescan_ports) ports_ = portNames();
  if (edits.device.disconnect) disconnect();
  if (edits.device.connect) connect(*edits.device.connect);
}

}  // namespace armtracker::viewer
