#pragma once
// Where the pipeline's samples come from. Three sources share one interface, so the same
// acquisition + estimation worker (calibrate → filter → kinematics) runs for all of them:
//   - SimulatorSource: the built-in simulator (sim/arm_motion.hpp, sim/sensor_model.hpp),
//     paced in real time, with a simulated person who follows cues (sim/person.hpp: the
//     calibration wizard's instructions) through SimulatedPersonControl, shared with the UI;
//   - ReplaySource: a recording file (io/arm_recording.hpp), paced in real time, with a speed
//     factor, pause and seek (ReplayControl, shared with the UI thread);
//   - DeviceSource (device_source.hpp): a serial port carrying the tracker link.
// A source is used by one thread only (the worker); ReplayControl and SimulatedPersonControl
// are the parts that other threads touch, through atomics.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/device/link_stats.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/pipeline/arm_state.hpp"
#include "armtracker/sensors/imu_sample.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/patient.hpp"
#include "armtracker/sim/person.hpp"
#include "armtracker/sim/sensor_model.hpp"

namespace armtracker::pipeline {

// One sample as the worker receives it: readings in SI units in the IMU's sensor frame.
struct RawSample {
  // The source's own count of samples it delivered, from 0 (gaps are the link's business,
  // reported in LinkStats).
  std::uint64_t index = 0;
  ImuSample imu;                        // imu.t_s: the source's clock, s, increasing
  std::optional<double> pot_counts;     // elbow potentiometer, ADC counts
  std::optional<double> elbow_rad;      // a measured elbow angle (recordings with elbow_deg)
  // First sample of a new run (a loop of the simulator, a seek, a tracker that restarted its
  // clock): the worker starts tracking afresh, with a new T-pose window.
  bool restart = false;
  // A yaw reset at this sample: the arm is in the T-pose, so the tracker re-aligns G's heading
  // (tracking/output_frame.hpp, OutputFrame). Set by the worker for the viewer's request
  // (Pipeline::requestYawReset) and by a replay for the resets its file records.
  bool yaw_reset = false;
  Clock::time_point arrival_time{};     // when the sample (its last byte) reached this process
  // What the arm really did, where the source knows it (the simulator; a replayed recording
  // with truth columns), in the T-pose frame G: for the error plots against the estimate.
  std::optional<ArmTruth> truth;
};

// Counters a source keeps about its input (device/link_stats.hpp).
using LinkStats = device::LinkStats;

enum class SourceResult {
  kSample,   // `out` holds the next sample
  kTimeout,  // nothing within the timeout (a device that is silent or unplugged)
  kIdle,     // nothing, and none expected yet (a paused replay, a gap in a recording): not a loss
  kEnd,      // a finite source is exhausted
};

class SampleSource {
 public:
  virtual ~SampleSource() = default;
  // Waits at most `timeout` for the next sample. Throws only for a failure the source cannot
  // recover from (the supervisor then restarts it); bad input is counted, never thrown.
  virtual SourceResult next(RawSample& out, std::chrono::milliseconds timeout) = 0;
  virtual LinkStats linkStats() const = 0;
  // One line for logs: "simulator reach_forward medium seed 1", "device /dev/ttyACM0".
  virtual std::string describe() const = 0;
};

// Samples at the real-time pace `speed` × wall clock (speed > 0), starting at the first call
// to next(). Shared by the paced sources.
class Pacer {
 public:
  explicit Pacer(double speed = 1.0) : speed_(speed) {}
  // Sleeps (at most `timeout`) until source time t_s is due; false if it is not due yet.
  bool waitUntil(double t_s, std::chrono::milliseconds timeout);
  // Starts counting afresh at source time t_s (a seek, a loop, a speed change).
  void rebase(double t_s);
  void setSpeed(double speed);
  double speed() const { return speed_; }

 private:
  double speed_;
  bool started_ = false;
  double origin_t_s_ = 0.0;
  Clock::time_point origin_wall_{};
};

struct SimulatorSourceParams {
  // Motion, speed, seed (of the motion's first loop and of the sensor instance), T-pose. The
  // live T-pose is 5 s, not MotionSpec's 3 s: comfortably longer than the calibration
  // wizard's 3 s still window (WizardParams::tpose_window_s), so the simulator's own T-pose
  // can pass that step. Range: MotionSpec::validate.
  sim::MotionSpec motion{.tpose_s = 5.0};
  sim::SensorModelParams sensors{};
  ArmGeometry geometry{};
  sim::PersonParams person{};               // how the simulated person follows cues
  // When set, the free motion is a simulated patient doing this exercise (sim/patient.hpp)
  // instead of `motion`: each loop the patient with the next seed (patient.seed + loop), its
  // T-pose motion.tpose_s long, its length (rom, path) `seconds` when that is set. The
  // exercise's own seed (the reach targets) stays.
  std::optional<exercise::ExerciseConfig> patient_exercise;
  sim::PatientParams patient{};
  // Stop after this many seconds of source time; 0 = loop forever (each loop of the free
  // motion plays it with the next seed, starting with its T-pose, and restarts the tracking;
  // the person wears one sensor instance throughout).
  double seconds = 0.0;
  double speed = 1.0;                       // pace factor; (0, 100]
  void validate() const;
};

// What the simulated person is asked to do (sim/person.hpp), set from any thread (the UI,
// from the calibration wizard's step every frame), read by the SimulatorSource's worker,
// which reports back what the person is doing.
class SimulatedPersonControl {
 public:
  void setCue(sim::PersonCue cue) { cue_.store(cue); }
  sim::PersonCue cue() const { return cue_.load(); }
  // The cue the person acts on now: a new cue takes over after the reaction time and the end
  // of the move under way.
  sim::PersonCue following() const { return following_.load(); }
  // The person is at rest in the final pose of the cue it follows (never for kFreeMotion):
  // what a person pressing Begin waits for.
  bool settled() const { return settled_.load(); }

 private:
  friend class SimulatorSource;
  std::atomic<sim::PersonCue> cue_{sim::PersonCue::kFreeMotion};
  std::atomic<sim::PersonCue> following_{sim::PersonCue::kFreeMotion};
  std::atomic<bool> settled_{false};
};

// Samples are made one at a time (sim::SensorSimulator) from the trajectory the person is on:
// the free motion (MotionSpec, looping), or the via-poses of the cue being followed. A cue
// change is taken up reaction_s later, once the arm is at rest (the end of its current move),
// from that pose, so the truth pose stays continuous; while a cue is followed the free
// motion's loops stop. Back to kFreeMotion, the person moves to the T-pose and a new loop
// starts there (with a restart). Every sample carries the truth.
class SimulatorSource final : public SampleSource {
 public:
  // `person` = nullptr: nobody sets cues (the free motion only).
  explicit SimulatorSource(SimulatorSourceParams params, std::shared_ptr<SimulatedPersonControl> person = nullptr);
  SourceResult next(RawSample& out, std::chrono::milliseconds timeout) override;
  LinkStats linkStats() const override { return stats_; }
  std::string describe() const override;

 private:
  // The free motion's loop `loop_` with its T-pose starting at sample k_start (source time
  // k_start / rate), optionally preceded by `lead_in` (a move to that T-pose).
  void startLoop(std::uint64_t k_start, std::vector<sim::ViaPose> lead_in);
  void followCue(double t_s);
  double timeOf(std::uint64_t k) const { return static_cast<double>(k) / params_.sensors.rate_hz; }

  SimulatorSourceParams params_;
  std::shared_ptr<SimulatedPersonControl> person_;
  sim::SensorSimulator sensors_;
  sim::ArmTrajectory trajectory_;
  std::uint64_t k_ = 0;                // the next sample's number; its time is k_ / rate_hz
  std::uint64_t loop_first_k_ = 0;     // the current loop's first sample (its T-pose starts)
  std::uint64_t loop_samples_ = 0;     // samples per loop of the free motion
  std::uint64_t end_k_ = 0;            // with seconds > 0: the sample count; else unused
  unsigned loop_ = 0;
  bool first_ = true;                  // the next sample has no gyro interval behind it
  sim::PersonCue following_ = sim::PersonCue::kFreeMotion;
  sim::PersonCue wanted_ = sim::PersonCue::kFreeMotion;  // the newest cue seen
  double act_from_s_ = 0.0;            // the person acts on wanted_ from this time (reaction)
  Pacer pacer_;
  LinkStats stats_{};
};

// Controls of a replay, set from any thread (the UI), read by the worker.
class ReplayControl {
 public:
  void setSpeed(double speed) { speed_.store(speed); }  // (0, 100]; other values are ignored
  double speed() const { return speed_.load(); }
  void setPaused(bool paused) { paused_.store(paused); }
  bool paused() const { return paused_.load(); }
  // Jump to t_s seconds after the recording's first sample. The replay restarts tracking and
  // runs the recording from its start to t_s unpaced, so the state at t_s is the one an
  // uninterrupted run would have.
  void seek(double t_s) { seek_generation_.fetch_add(1); seek_t_s_.store(t_s); }
  // Recording time of the last sample delivered, s (for a progress bar).
  double position_s() const { return position_s_.load(); }
  double duration_s() const { return duration_s_.load(); }

 private:
  friend class ReplaySource;
  std::atomic<double> speed_{1.0};
  std::atomic<bool> paused_{false};
  std::atomic<std::uint64_t> seek_generation_{0};
  std::atomic<double> seek_t_s_{0.0};
  std::atomic<double> position_s_{0.0};
  std::atomic<double> duration_s_{0.0};
};

class ReplaySource final : public SampleSource {
 public:
  // Reads the recording (throws io::CsvError naming the file, line and column). `loop`
  // replays it again from the start when it ends, instead of reporting kEnd.
  ReplaySource(const std::filesystem::path& file, std::shared_ptr<ReplayControl> control, bool loop = false);
  ReplaySource(ArmRecording recording, std::string name, std::shared_ptr<ReplayControl> control, bool loop = false);
  SourceResult next(RawSample& out, std::chrono::milliseconds timeout) override;
  LinkStats linkStats() const override { return stats_; }
  std::string describe() const override { return "replay " + name_; }

 private:
  ArmRecording recording_;
  std::string name_;
  std::shared_ptr<ReplayControl> control_;
  bool loop_;
  std::size_t position_ = 0;
  // Per sample: the file records a yaw reset there (yawResetSamples).
  std::vector<bool> yaw_reset_at_;
  std::uint64_t seen_seek_generation_ = 0;
  // After a seek: deliver unpaced up to this recording time.
  double catch_up_until_s_ = -std::numeric_limits<double>::infinity();
  bool restart_next_ = true;
  double loop_offset_s_ = 0.0;
  std::uint64_t index_ = 0;
  Pacer pacer_;
  LinkStats stats_{};
};

}  // namespace armtracker::pipeline
