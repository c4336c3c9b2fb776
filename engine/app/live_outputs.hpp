#pragma once
// What a live session does with each tracked sample besides drawing it, on the pipeline's
// worker thread (PipelineParams::on_state): the UDP pose stream and VMC (stream/), the
// crash-safe recording (io/recorder.hpp, started and stopped from the recording panel). (An
// exercise is fed by viewer::ViewerSession, which wraps this hook.) Each is optional; none can stop the tracking (the
// streamer counts failures, the recorder reports them in its status).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "armtracker/assets/arm_rig.hpp"
#include "armtracker/io/recorder.hpp"
#include "armtracker/stream/pose_streamer.hpp"
#include "armtracker/viewer/viewer_session.hpp"

namespace armtracker::cli {

struct LiveOutputParams {
  std::optional<stream::UdpDestination> pose;  // --udp HOST:PORT; empty = not sent
  std::optional<stream::UdpDestination> vmc;   // --vmc HOST:PORT; empty = not sent
  std::optional<stream::VmcRig> vmc_rig;       // the drawn rig (drawnVmcRig); empty = the humanoid skeleton
  stream::VmcMode vmc_mode = stream::VmcMode::kNonNormalised;  // --vmc-mode
  double vmc_rate_hz = stream::kVmcDefaultRateHz;               // --vmc-rate
  ArmGeometry geometry{};
};

// The rig `view` draws (view::ArmView: the same file, rig discovery and fitting), as the VMC
// stream describes it. Throws AssetError naming the file, as ArmView does.
stream::VmcRig drawnVmcRig(const std::string& model_file, const ArmGeometry& geometry, const assets::RigOverrides& overrides);

class LiveOutputs {
 public:
  explicit LiveOutputs(LiveOutputParams params);  // opens the UDP sockets (throws their errors)
  ~LiveOutputs();

  // For the viewer session: the recording panel's start/stop, and the per-sample hook that
  // feeds every output (the session installs it as the pipeline's on_state).
  viewer::RecorderHooks hooks();
  void onState(const pipeline::ArmState& state, const pipeline::RawSample& sample);
  // A state published without a sample (link lost, failed): VMC reports it.
  void onStatus(const pipeline::ArmState& state);
  // One line for the end of a run: what was sent, recorded, scored.
  std::string summary() const;

 private:
  void startRecording(const std::string& file);
  viewer::RecordingResult stopRecording();

  LiveOutputParams params_;
  std::unique_ptr<stream::PoseStreamer> streamer_;
  // Start/stop happen on the UI thread, appends on the worker: the mutex is held only for an
  // append (a queue push, never I/O) or a start/stop.
  mutable std::mutex recorder_mutex_;
  std::unique_ptr<io::Recorder> recorder_;
  std::string recording_file_;
  double recording_first_t_s_ = -1.0, recording_last_t_s_ = -1.0;
  std::atomic<std::uint64_t> states_{0};
};

}  // namespace armtracker::cli
