#pragma once
// An ExerciseSession (exercise/session.hpp) shared between the pipeline's worker thread, which
// feeds it every published state (PipelineParams::on_state, so no sample is skipped whatever
// the frame rate), and the render thread, which reads the overlay once per frame. Only
// kTracking states are scored: the T-pose window and a lost link are not exercise. A mutex guards it:
// update() costs microseconds (a windowed path search, a few comparisons), far below the
// 10 ms between samples, and overlay() copies a few markers and the path.
//
// Pausing (the viewer's Exercise tab): while paused the states are not scored, and on resume
// the session's clock continues from where it stopped: every later state is fed with its time
// less the pauses (each pause's length less one sample period), so a target's time limit and
// the session's duration count only the time the exercise ran.
#include <mutex>
#include <optional>

#include "armtracker/exercise/session.hpp"
#include "armtracker/pipeline/arm_state.hpp"

namespace armtracker::pipeline {

class SharedExerciseSession {
 public:
  explicit SharedExerciseSession(const exercise::ExerciseConfig& config) : session_(config) {}
  void update(const ArmState& state) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (paused_) return;
    if (paused_after_t_s_) {
      // The first state after a pause follows the last one before it by one sample period.
      pause_total_s_ += state.t_s - *paused_after_t_s_ - last_step_s_;
      paused_after_t_s_.reset();
    }
    if (last_t_s_) last_step_s_ = state.t_s - *last_t_s_;
    last_t_s_ = state.t_s;
    if (state.status != TrackingStatus::kTracking) return;
    session_.update(exercise::ExerciseInput{state.t_s - pause_total_s_, state.q_G_from_upperarm, state.elbow_rad,
                                            state.elbow_G_m, state.wrist_G_m});
  }
  void setPaused(bool paused) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (paused && !paused_ && last_t_s_) paused_after_t_s_ = last_t_s_;
    paused_ = paused;
  }
  bool paused() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return paused_;
  }
  exercise::ExerciseProgress progress() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return session_.progress();
  }
  exercise::ExerciseOverlay overlay() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return session_.overlay();
  }
  std::vector<exercise::RomGauge> gauges() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return session_.gauges();
  }
  exercise::ExerciseSummary summary() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return session_.summary();
  }
  // A copy of the whole session (every logged sample) for the report at the end.
  exercise::ExerciseSession snapshot() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return session_;
  }

 private:
  mutable std::mutex mutex_;
  exercise::ExerciseSession session_;
  bool paused_ = false;
  std::optional<double> last_t_s_;          // the newest state fed, in the source's time
  std::optional<double> paused_after_t_s_;  // set by a pause, cleared by the next state fed
  double last_step_s_ = 0.0;                // the sample period before the pause
  double pause_total_s_ = 0.0;              // subtracted from every state's time
};

}  // namespace armtracker::pipeline
