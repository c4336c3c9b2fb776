#pragma once
// The live pipeline of the paper's Section III.D, three roles on three threads:
//   - the supervisor (a thread of its own, started by start()): makes the sample source
//     (opens the link), starts the worker, watches its heartbeat (a worker silent for
//     `stall_after` is reported in PipelineStats::last_error: a thread cannot be pre-empted
//     safely, so a hang is reported, not restarted), and restarts it with a fresh source when
//     it fails with an exception, at most `max_restarts` times in a row; then it publishes
//     TrackingStatus::kFailed;
//   - the acquisition + estimation worker: per sample, parse (inside the source), calibrate
//     (potentiometer counts → angle), filter, kinematics (eqs. (5)–(8)): LiveArmTracker, the
//     same code as `armtracker track` on a file; then publishes the state;
//   - any number of readers (the render thread): latest(), history(), stats() never block
//     the worker and never see a torn state (arm_state.hpp).
//
// Usage (the viewer; sources in sample_source.hpp and device_source.hpp):
//
//   #include "armtracker/pipeline/device_source.hpp"
//   #include "armtracker/pipeline/pipeline.hpp"
//   using namespace armtracker::pipeline;
//   PipelineParams params;                       // tracking params, history length, ...
//   Pipeline pipeline(params, [] {               // called by the supervisor, also on restart
//     return std::make_unique<DeviceSource>(DeviceSourceParams{.path = "/dev/ttyACM0"});
//   });
//   pipeline.start();
//   std::vector<ArmState> trail;
//   while (window_open) {
//     const ArmState s = pipeline.latest();      // newest state, non-blocking
//     pipeline.history(trail, 300);              // last 300 states, oldest first
//     const PipelineStats st = pipeline.stats(); // rates, losses, latency p50/p99
//     draw(s, trail, st);                        // s.status says initialising / tracking / lost
//   }
//   pipeline.stop();                             // joins every thread; also in ~Pipeline
//
// The other sources: std::make_unique<SimulatorSource>(SimulatorSourceParams{...}) (motion,
// speed, seed; loops forever with seconds = 0) and std::make_unique<ReplaySource>(file,
// control) with a std::shared_ptr<ReplayControl> the UI keeps for speed, pause and seek.
//
// Thread safety: start(), stop() and the destructor from one controlling thread; latest(),
// history(), historySeconds(), stats(), finished(), requestYawReset() from any thread at any time.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/pipeline/arm_state.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::pipeline {

struct PipelineParams {
  ArmTrackingParams tracking{};
  // States kept for trails and plots. Default 4096 (41 s at 100 Hz). Range [1, 1e7].
  std::size_t history_capacity = 4096;
  // No sample for this long → the published status becomes kLinkLost. Default 250 ms
  // (25 samples at 100 Hz: longer than any radio hiccup the link stats show as a gap).
  std::chrono::milliseconds link_lost_after{250};
  // The worker is considered hung after this long without a heartbeat. Default 2 s.
  std::chrono::milliseconds stall_after{2000};
  // Consecutive restarts before the supervisor gives up; a worker that ran for more than
  // 5 s resets the count. Default 5. Range [0, 1000].
  int max_restarts = 5;
  // Wait before a restart. Default 200 ms.
  std::chrono::milliseconds restart_delay{200};
  // Called on the worker thread after each state is published (a recorder, `track
  // --device`). Keep it short: it delays the next sample. Empty = none.
  std::function<void(const ArmState&, const RawSample&)> on_state;
  // Called when a state is published without a sample, so that a stream can tell its
  // receiver (VMC's /VMC/Ext/OK): kLinkLost on the worker thread at every source timeout
  // while no sample comes (≤ 50 ms apart), and kFailed once on the supervisor thread, after
  // the last worker has stopped. Never at the same time as on_state. Empty = none.
  std::function<void(const ArmState&)> on_status;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct PipelineStats {
  LinkStats link{};                     // the current source's counters (summed over restarts)
  std::uint64_t samples = 0;            // states published
  // Sensor readings the filter rejected (RejectionCounts: bad time, gyro, accel, mag).
  std::uint64_t rejected_readings = 0;
  // Times the filter detected its own divergence and re-initialised (RobustUkfParams).
  std::uint64_t filter_resets = 0;
  std::uint64_t worker_restarts = 0;
  double sample_rate_hz = 0.0;          // over the last ~1 s of samples
  // Latency from a sample's arrival to its published state over the last 1024 samples, µs.
  double latency_p50_us = 0.0;
  double latency_p99_us = 0.0;
  double latency_max_us = 0.0;
  TrackingStatus status = TrackingStatus::kNoData;
  std::string source;                   // SampleSource::describe()
  std::string last_error;               // the last worker failure, empty if none
};

using SourceFactory = std::function<std::unique_ptr<SampleSource>()>;

class Pipeline {
 public:
  // Validates params (throws std::invalid_argument). Starts nothing.
  Pipeline(PipelineParams params, SourceFactory make_source);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  void start();  // no-op when running
  void stop();   // no-op when stopped; joins the threads

  // The newest published state (status kNoData and counter 0 before the first sample).
  ArmState latest() const;
  // The newest max_states states, oldest first (HistoryRing::snapshot).
  std::size_t history(std::vector<ArmState>& out, std::size_t max_states) const;
  std::size_t historySeconds(std::vector<ArmState>& out, double window_s) const;
  PipelineStats stats() const;
  // True once a finite source has ended (the worker has stopped; latest() stays valid).
  bool finished() const { return finished_.load(); }

  // Live tuning (tuning.hpp), from any thread. The worker applies a submitted config between
  // two samples, keeping the filter's state (LiveArmTracker::setFilterConfig); it also
  // survives a worker restart. Throws std::invalid_argument naming a bad field. Returns the
  // submission's version; appliedFilterConfigVersion() reaches it once the worker took it.
  std::uint64_t submitFilterConfig(const FilterConfig& config) { return tuning_->submit(config); }
  std::uint64_t appliedFilterConfigVersion() const { return tuning_->appliedVersion(); }
  // A yaw reset (the viewer's button or key: "the arm is in the T-pose now"), from any thread:
  // the worker marks the next sample (RawSample::yaw_reset), so the tracker re-aligns G's
  // heading there and the recorder, through on_state, records it. Requests made before that
  // sample are one reset. The states say when it happened (ArmState::yaw_resets).
  void requestYawReset() { yaw_reset_requested_.store(true); }
  // The newest max_items per-sample filter diagnostics, oldest first.
  std::size_t diagnostics(std::vector<FilterDiagnosticsSample>& out, std::size_t max_items) const {
    return tuning_->diagnostics(out, max_items);
  }

 private:
  struct Shared;
  void supervise();
  void work(SampleSource& source);
  PipelineParams params_;
  SourceFactory make_source_;
  std::unique_ptr<Shared> shared_;
  std::unique_ptr<TuningChannel> tuning_ = std::make_unique<TuningChannel>();
  std::thread supervisor_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> yaw_reset_requested_{false};
};

}  // namespace armtracker::pipeline
