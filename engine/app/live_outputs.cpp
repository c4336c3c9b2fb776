#include "live_outputs.hpp"

#include <cstdio>
#include <stdexcept>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/assets/retarget.hpp"
#include "armtracker/assets/vmc_rig.hpp"
#include "armtracker/pipeline/record_row.hpp"

namespace armtracker::cli {
namespace {

stream::PoseFrame poseFrame(const pipeline::ArmState& state, ArmSide side) {
  return {state.t_s,
          state.q_G_from_upperarm,
          state.elbow_rad,
          state.elbow_G_m,
          state.wrist_G_m,
          static_cast<stream::StreamStatus>(static_cast<int>(state.status)),
          side == ArmSide::kLeft ? stream::StreamSide::kLeft : stream::StreamSide::kRight};
}

}  // namespace

stream::VmcRig drawnVmcRig(const std::string& model_file, const ArmGeometry& geometry, const assets::RigOverrides& overrides) {
  const assets::Model model = assets::loadGltf(model_file);
  const assets::ArmRig rig = assets::findArmRig(model, geometry.side, overrides);
  return assets::vmcRig(model, rig, assets::ArmRetargeter(model, rig, geometry));
}

LiveOutputs::LiveOutputs(LiveOutputParams params) : params_(std::move(params)) {
  if (params_.pose || params_.vmc) {
    stream::PoseStreamerParams p;
    p.pose = params_.pose;
    p.vmc = params_.vmc;
    p.geometry = params_.geometry;
    p.vmc_rig = params_.vmc_rig;
    p.vmc_mode = params_.vmc_mode;
    p.vmc_rate_hz = params_.vmc_rate_hz;
    streamer_ = std::make_unique<stream::PoseStreamer>(p);
  }
}

LiveOutputs::~LiveOutputs() { stopRecording(); }

viewer::RecorderHooks LiveOutputs::hooks() {
  viewer::RecorderHooks h;
  h.start = [this](const std::string& file) { startRecording(file); };
  h.stop = [this] { return stopRecording(); };
  h.recorded_s = [this] {
    const std::lock_guard<std::mutex> lock(recorder_mutex_);
    return recording_first_t_s_ < 0.0 ? 0.0 : recording_last_t_s_ - recording_first_t_s_;
  };
  h.on_state = [this](const pipeline::ArmState& state, const pipeline::RawSample& sample) { onState(state, sample); };
  h.on_status = [this](const pipeline::ArmState& state) { onStatus(state); };
  return h;
}

void LiveOutputs::onState(const pipeline::ArmState& state, const pipeline::RawSample& sample) {
  states_.fetch_add(1, std::memory_order_relaxed);
  if (streamer_) streamer_->send(poseFrame(state, params_.geometry.side));
  const std::lock_guard<std::mutex> lock(recorder_mutex_);
  if (recorder_) {
    recorder_->append(pipeline::recordRow(state, sample));
    if (recording_first_t_s_ < 0.0) recording_first_t_s_ = sample.imu.t_s;
    recording_last_t_s_ = sample.imu.t_s;
  }
}

void LiveOutputs::onStatus(const pipeline::ArmState& state) {
  if (streamer_) streamer_->sendStatus(poseFrame(state, params_.geometry.side));
}

void LiveOutputs::startRecording(const std::string& file) {
  stopRecording();
  auto recorder = std::make_unique<io::Recorder>(io::RecorderParams{.file = file});
  // The recorder reports a file it could not create in its status: that is the caller's
  // error now, not a recording that silently writes nothing.
  if (const io::RecorderStatus st = recorder->status(); st.failed) throw std::runtime_error(st.error);
  const std::lock_guard<std::mutex> lock(recorder_mutex_);
  recorder_ = std::move(recorder);
  recording_file_ = file;
  recording_first_t_s_ = recording_last_t_s_ = -1.0;
}

viewer::RecordingResult LiveOutputs::stopRecording() {
  std::unique_ptr<io::Recorder> finished;
  {
    const std::lock_guard<std::mutex> lock(recorder_mutex_);
    finished = std::move(recorder_);
  }
  if (!finished) return {true, ""};
  finished->close();  // flushes and syncs, outside the lock: the worker never waits on I/O
  const io::RecorderStatus st = finished->status();
  char text[512];
  if (st.failed) {
    std::snprintf(text, sizeof text, "recording %s failed: %s (%llu rows written, %llu dropped)", recording_file_.c_str(),
                  st.error.c_str(), static_cast<unsigned long long>(st.rows_written),
                  static_cast<unsigned long long>(st.rows_dropped));
  } else {
    std::snprintf(text, sizeof text, "wrote %llu rows to %s", static_cast<unsigned long long>(st.rows_written),
                  recording_file_.c_str());
  }
  std::fprintf(stderr, "%s\n", text);
  return {!st.failed, text};
}

std::string LiveOutputs::summary() const {
  std::string s;
  if (streamer_) {
    const auto c = streamer_->counters();
    char line[256];
    std::snprintf(line, sizeof line, "streamed %u samples (pose datagram %s, VMC %s)", c.frames, params_.pose ? "on" : "off",
                  params_.vmc ? "on" : "off");
    s += line;
    if (params_.vmc) {
      std::snprintf(line, sizeof line, "; VMC: %llu bundles to %s, %s bones of %s, at most %g Hz",
                    static_cast<unsigned long long>(c.vmc.datagrams_sent), params_.vmc->text().c_str(),
                    stream::vmcModeName(params_.vmc_mode), streamer_->vmcRig().description.c_str(), params_.vmc_rate_hz);
      s += line;
    }
  }
  return s;
}

}  // namespace armtracker::cli
