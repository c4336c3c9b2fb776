// The simulator and replay sources, paced in real time.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/sim/range_check.hpp"

namespace armtracker::pipeline {

namespace {

// Seconds as a steady_clock duration (rounded to the clock's tick).
Clock::duration wallDuration(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

bool validSpeed(double speed) { return std::isfinite(speed) && speed > 0.0 && speed <= 100.0; }

}  // namespace

bool Pacer::waitUntil(double t_s, std::chrono::milliseconds timeout) {
  const Clock::time_point now = Clock::now();
  if (!started_) rebase(t_s);
  const Clock::time_point due = origin_wall_ + wallDuration((t_s - origin_t_s_) / speed_);
  if (due <= now) return true;
  if (due - now > timeout) {
    std::this_thread::sleep_for(timeout);
    return false;
  }
  std::this_thread::sleep_until(due);
  return true;
}

void Pacer::rebase(double t_s) {
  started_ = true;
  origin_t_s_ = t_s;
  origin_wall_ = Clock::now();
}

void Pacer::setSpeed(double speed) {
  if (!validSpeed(speed)) throw std::invalid_argument("pace speed = " + std::to_string(speed) + ", expected (0, 100]");
  if (started_) {
    // Keep the current source time where it is on the wall clock, then run at the new pace.
    const double now_t_s = origin_t_s_ + std::chrono::duration<double>(Clock::now() - origin_wall_).count() * speed_;
    origin_t_s_ = now_t_s;
    origin_wall_ = Clock::now();
  }
  speed_ = speed;
}

// --- simulator ---------------------------------------------------------------------------

void SimulatorSourceParams::validate() const {
  motion.validate();
  if (patient_exercise) {
    patient_exercise->validate();
    patient.validate();
  }
  sensors.validate();
  geometry.validate();
  person.validate();
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 1e6) {
    throw std::invalid_argument("SimulatorSourceParams.seconds = " + std::to_string(seconds) +
                                " s, expected [0, 1e6] (0 = loop forever)");
  }
  if (!validSpeed(speed)) {
    throw std::invalid_argument("SimulatorSourceParams.speed = " + std::to_string(speed) + ", expected (0, 100]");
  }
}

SimulatorSource::SimulatorSource(SimulatorSourceParams params, std::shared_ptr<SimulatedPersonControl> person)
    : params_((params.validate(), std::move(params))),
      person_(std::move(person)),
      sensors_(params_.sensors, params_.geometry, params_.motion.seed),
      trajectory_(params_.motion),
      pacer_(params_.speed) {
  if (params_.seconds > 0.0) {
    end_k_ = static_cast<std::uint64_t>(std::floor(params_.seconds * params_.sensors.rate_hz + 1e-9)) + 1;
  }
  startLoop(0, {});
  stats_.connected = true;
}

void SimulatorSource::startLoop(std::uint64_t k_start, std::vector<sim::ViaPose> lead_in) {
  sim::MotionSpec spec = params_.motion;
  spec.seed = params_.motion.seed + loop_;
  if (params_.seconds > 0.0) spec.duration_s = params_.seconds;
  const double t0_s = timeOf(k_start);
  std::vector<sim::ViaPose> via = std::move(lead_in);
  const auto [motion, duration_s] = [&]() -> sim::PatientMotion {
    if (!params_.patient_exercise) return {sim::ArmTrajectory(spec), spec.duration_s};
    sim::PatientParams patient = params_.patient;
    patient.seed += loop_;
    patient.tpose_s = spec.tpose_s;
    patient.sample_rate_hz = params_.sensors.rate_hz;
    if (params_.seconds > 0.0) patient.duration_s = params_.seconds;
    return sim::patientMotion(*params_.patient_exercise, patient);
  }();
  for (sim::ViaPose pose : motion.viaPoses()) {
    pose.t_s += t0_s;
    via.push_back(pose);
  }
  trajectory_ = sim::ArmTrajectory(std::move(via));
  sim::Tremor tremor = motion.tremor();  // a patient's; none for a MotionSpec
  tremor.start_s += t0_s;
  trajectory_.setTremor(tremor);
  loop_first_k_ = k_start;
  loop_samples_ = static_cast<std::uint64_t>(std::floor(duration_s * params_.sensors.rate_hz + 1e-9)) + 1;
}

void SimulatorSource::followCue(double t_s) {
  const sim::PersonCue cue = person_->cue();
  if (cue != wanted_) {
    wanted_ = cue;
    act_from_s_ = t_s + params_.person.reaction_s;
  }
  // The person finishes the move under way (every via-pose is reached at rest), so the new
  // trajectory starts from a pose at rest and the truth keeps its pose, rate and acceleration.
  if (wanted_ != following_ && t_s >= act_from_s_ && trajectory_.nextRestTime_s(t_s) == t_s) {
    std::vector<sim::ViaPose> via = sim::cueViaPoses(wanted_, trajectory_.poseAt(t_s), t_s, params_.person);
    following_ = wanted_;
    if (following_ == sim::PersonCue::kFreeMotion) {
      // The lead-in ends in the T-pose; the loop (and its T-pose window) starts at the first
      // sample from then on.
      const double rate_hz = params_.sensors.rate_hz;
      auto k_start = static_cast<std::uint64_t>(std::ceil(via.back().t_s * rate_hz));
      if (timeOf(k_start) < via.back().t_s) ++k_start;
      ++loop_;
      startLoop(k_start, std::move(via));
    } else {
      trajectory_ = sim::ArmTrajectory(std::move(via));
    }
  }
  person_->following_.store(following_);
  person_->settled_.store(following_ != sim::PersonCue::kFreeMotion && wanted_ == following_ &&
                          t_s >= trajectory_.endTime_s());
}

SourceResult SimulatorSource::next(RawSample& out, std::chrono::milliseconds timeout) {
  if (end_k_ > 0 && k_ >= end_k_) return SourceResult::kEnd;
  const double t_s = timeOf(k_);
  if (!pacer_.waitUntil(t_s, timeout)) return SourceResult::kIdle;
  if (person_) followCue(t_s);
  const bool free = following_ == sim::PersonCue::kFreeMotion;
  if (free && end_k_ == 0 && k_ >= loop_first_k_ + loop_samples_) {
    // The next loop starts at once in its T-pose, a jump: a fresh run, so the gyro has no
    // interval behind it and the tracking restarts.
    ++loop_;
    startLoop(k_, {});
    first_ = true;
  }
  const sim::SimSample s = sensors_.sample(trajectory_, t_s, first_);
  first_ = false;
  out = RawSample{};
  out.index = k_;
  out.imu = s.imu;
  out.pot_counts = static_cast<double>(s.pot_raw);
  out.restart = free && k_ == loop_first_k_;
  out.truth = ArmTruth{s.truth.q_G_from_upperarm, s.truth.elbow_rad, s.truth.elbow_G_m, s.truth.wrist_G_m};
  out.arrival_time = Clock::now();
  ++k_;
  ++stats_.frames_ok;
  return SourceResult::kSample;
}

std::string SimulatorSource::describe() const {
  if (params_.patient_exercise) {
    return std::string("simulator patient ") + exercise::exerciseKindName(params_.patient_exercise->kind) + " level " +
           std::to_string(params_.patient_exercise->level) + " impairment " + sim::shortestNumber(params_.patient.impairment) +
           " seed " + std::to_string(params_.patient.seed);
  }
  return "simulator " + std::string(sim::motionName(params_.motion.motion)) + " " +
         std::string(sim::speedName(params_.motion.speed)) + " seed " + std::to_string(params_.motion.seed);
}

// --- replay ------------------------------------------------------------------------------

ReplaySource::ReplaySource(const std::filesystem::path& file, std::shared_ptr<ReplayControl> control, bool loop)
    : ReplaySource(io::readArmRecording(file), file.string(), std::move(control), loop) {}

ReplaySource::ReplaySource(ArmRecording recording, std::string name, std::shared_ptr<ReplayControl> control,
                           bool loop)
    : recording_(std::move(recording)), name_(std::move(name)), control_(std::move(control)), loop_(loop) {
  if (!control_) control_ = std::make_shared<ReplayControl>();
  if (recording_.samples.empty()) throw std::invalid_argument(name_ + ": the recording has no samples");
  if (recording_.elbow_rad.empty() && recording_.pot_raw.empty()) {
    throw std::invalid_argument(name_ + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  control_->duration_s_.store(recording_.samples.back().t_s - recording_.samples.front().t_s);
  yaw_reset_at_.assign(recording_.samples.size(), false);
  for (const std::size_t i : yawResetSamples(recording_)) yaw_reset_at_[i] = true;
  seen_seek_generation_ = control_->seek_generation_.load();
  if (validSpeed(control_->speed())) pacer_.setSpeed(control_->speed());
  stats_.connected = true;
}

SourceResult ReplaySource::next(RawSample& out, std::chrono::milliseconds timeout) {
  const std::vector<ImuSample>& samples = recording_.samples;
  const double t_first_s = samples.front().t_s;
  const std::uint64_t generation = control_->seek_generation_.load();
  if (generation != seen_seek_generation_) {
    seen_seek_generation_ = generation;
    // Run again from the start, unpaced up to the target, so the tracking state at the
    // target is that of an uninterrupted run (the T-pose window is at the start).
    position_ = 0;
    loop_offset_s_ = 0.0;
    catch_up_until_s_ = t_first_s + std::max(0.0, control_->seek_t_s_.load());
    restart_next_ = true;
  }
  // Paused, the replay still carries out a seek (the catch-up to the target, unpaced), so the
  // figure shows the state at the chosen time; then it waits.
  const bool catching_up = position_ < samples.size() && samples[position_].t_s <= catch_up_until_s_;
  if (control_->paused() && !catching_up) {
    std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(20)));
    pacer_.rebase(loop_offset_s_ + samples[std::min(position_, samples.size() - 1)].t_s);
    return SourceResult::kIdle;
  }
  if (position_ == samples.size()) {
    if (!loop_) return SourceResult::kEnd;
    const double period_s = samples.size() > 1 ? (samples.back().t_s - t_first_s) / double(samples.size() - 1) : 0.01;
    loop_offset_s_ += samples.back().t_s - t_first_s + period_s;
    position_ = 0;
    restart_next_ = true;
  }
  const double speed = control_->speed();
  if (validSpeed(speed) && speed != pacer_.speed()) pacer_.setSpeed(speed);
  const double t_s = loop_offset_s_ + samples[position_].t_s;
  if (samples[position_].t_s <= catch_up_until_s_) {
    pacer_.rebase(t_s);  // unpaced; the pace resumes from the target
  } else {
    catch_up_until_s_ = -std::numeric_limits<double>::infinity();
    if (!pacer_.waitUntil(t_s, timeout)) return SourceResult::kIdle;
  }
  out = RawSample{};
  out.index = index_++;
  out.imu = samples[position_];
  out.imu.t_s = t_s;
  if (!recording_.elbow_rad.empty()) out.elbow_rad = recording_.elbow_rad[position_];
  if (!recording_.pot_raw.empty()) out.pot_counts = static_cast<double>(recording_.pot_raw[position_]);
  if (!recording_.truth.empty()) out.truth = recording_.truth[position_];
  out.restart = restart_next_;
  out.yaw_reset = yaw_reset_at_[position_];
  restart_next_ = false;
  out.arrival_time = Clock::now();
  control_->position_s_.store(samples[position_].t_s - t_first_s);
  ++position_;
  ++stats_.frames_ok;
  return SourceResult::kSample;
}

}  // namespace armtracker::pipeline
