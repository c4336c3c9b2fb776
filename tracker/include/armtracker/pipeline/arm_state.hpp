#pragma once
// The arm state the pipeline publishes per sample, and the two lock-free hand-offs that carry
// it from the acquisition + estimation thread to any number of readers (the render thread, a
// logger): a seqlock slot for the newest state, and a history ring of seqlock slots.
//
// Why a seqlock on atomic words (Boehm, "Can seqlocks get along with programming language
// memory models?", MSPC 2012): the writer never waits for a reader (the producer must not be
// slowed by a frame that takes 30 ms), readers never see a torn state (they retry), and with
// every payload word a relaxed std::atomic the scheme is free of data races in the C++ memory
// model, so ThreadSanitizer has nothing to report. One writer per slot; any number of readers.
#include <Eigen/Geometry>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include "armtracker/calibration/tpose.hpp"

namespace armtracker::pipeline {

using Clock = std::chrono::steady_clock;

enum class TrackingStatus : std::uint8_t {
  kNoData,        // nothing received yet
  kInitialising,  // waiting for a still T-pose window (ArmTrackingParams::tpose_alignment_s):
                  // the pose shown is the T-pose; G is fixed at the end of the first window
                  // that is one; ArmState::tpose_status says what the last window lacked
  kTracking,      // normal output
  kLinkLost,      // no sample for PipelineParams::link_lost_after: the pose is the last one
  kFailed,        // the worker failed and the supervisor gave up (PipelineStats::last_error)
};
const char* trackingStatusName(TrackingStatus status);

struct ArmState {
  // Samples published since start() (1 for the first); 0 = nothing published yet.
  std::uint64_t sample_counter = 0;
  // Sample time on the source's clock (tracker time stamp for a device), s.
  double t_s = 0.0;
  TrackingStatus status = TrackingStatus::kNoData;
  // Upper-arm orientation in the output frame: G (the T-pose frame, paper Fig. 1) with
  // InitMode::kTPose, ENU with kAccMag. Unit.
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();
  // The filter's own estimate in its tracking frame (ENU, sensor frame of the IMU). Unit.
  Eigen::Quaterniond q_enu_from_imu = Eigen::Quaterniond::Identity();
  double elbow_rad = 0.0;                                // flexion, 0 = straight arm
  Eigen::Vector3d elbow_G_m = Eigen::Vector3d::Zero();   // eq. (5), shoulder at the origin
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();   // eq. (6)
  // With kInitialising: the last T-pose window's check (kTooShort while the window fills,
  // kMoving, kNotHorizontal), for the viewer's banner (calibration::tposeWindowReason); kOk
  // otherwise. With kNotHorizontal, the upper arm's elevation above horizontal, rad (< 0 below).
  calibration::TPoseWindowStatus tpose_status = calibration::TPoseWindowStatus::kOk;
  double upper_arm_elevation_rad = 0.0;
  // Yaw resets (RawSample::yaw_reset) that re-aligned G in this run (since the tracker's last
  // reset()), whether this sample was one, and the sample time of the last, s (NaN: none).
  std::uint64_t yaw_resets = 0;
  bool yaw_reset = false;
  double last_yaw_reset_t_s = std::numeric_limits<double>::quiet_NaN();
  // 1σ of q_G_from_upperarm's error about G's vertical (the heading) and per horizontal axis
  // (the tilt), G's own uncertainty included (tracking/attitude_uncertainty.hpp), rad; NaN
  // before G is fixed and for a filter that keeps no covariance (Madgwick's).
  double heading_std_rad = std::numeric_limits<double>::quiet_NaN();
  double tilt_std_rad = std::numeric_limits<double>::quiet_NaN();
  // When the sample's last byte reached this process, and when this state was published
  // (steady_clock). The viewer reports now − arrival_time as the sample's age at submit time.
  Clock::time_point arrival_time{};
  Clock::time_point publish_time{};
};

// A seqlock holding one ArmState. write() from one thread; read() from any.
class StateSlot {
 public:
  static constexpr std::size_t kWords = 27;  // ArmState's fields, one 64-bit word each
  void write(const ArmState& state);
  // Copies a consistent state; false if the writer was inside write() on every one of
  // max_attempts tries (the caller keeps its previous copy).
  bool read(ArmState& out, int max_attempts = 64) const;
  // As read(), and `writes` = how many writes the copied state is the result of.
  bool read(ArmState& out, std::uint64_t& writes, int max_attempts = 64) const;

 private:
  std::atomic<std::uint64_t> sequence_{0};  // odd while a write is in progress
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

// The last `capacity` published states. push() from the one producer; snapshot() from any
// thread, never blocking the producer. A slot overwritten while it is being read is skipped
// (it no longer belongs to the requested window), so a snapshot is always a run of states in
// increasing sample_counter, each one intact.
class HistoryRing {
 public:
  explicit HistoryRing(std::size_t capacity);
  std::size_t capacity() const { return slots_.size(); }
  void push(const ArmState& state);
  // The newest states, sample_counter in (newest − max_states, newest], oldest first, into
  // `out` (cleared first). Returns the number copied.
  std::size_t snapshot(std::vector<ArmState>& out, std::size_t max_states) const;
  // Those with t_s within `window_s` of the newest state's t_s.
  std::size_t snapshotSeconds(std::vector<ArmState>& out, double window_s) const;

 private:
  std::vector<StateSlot> slots_;
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace armtracker::pipeline
