#pragma once
// Simulated recordings with known truth for the exercise tests, and the session run over the
// tracked arm or over the truth (both skip the 2 s T-pose window, as `armtracker exercise` does).
#include <vector>

#include "armtracker/exercise/session.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::test {

struct SimRun {
  sim::ArmTrajectory trajectory;
  ArmRecording recording;
  double duration_s;
};

inline SimRun simulateMotion(sim::Motion motion, double duration_s, unsigned seed) {
  sim::MotionSpec spec;
  spec.motion = motion;
  spec.duration_s = duration_s;
  spec.seed = seed;
  sim::ArmTrajectory trajectory(spec);
  ArmRecording recording =
      sim::toRecording(sim::simulate(trajectory, sim::SensorModelParams{}, ArmGeometry{}, duration_s, seed));
  return {trajectory, recording, duration_s};
}

inline constexpr double kTposeWindowS = 2.0;  // ArmTrackingParams::tpose_alignment_s's default

inline exercise::ExerciseSession runTracked(const ArmRecording& recording, const exercise::ExerciseConfig& config) {
  const ArmTrack track = trackRecording(recording, ArmTrackingParams{});
  exercise::ExerciseSession session(config);
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    if (track.t_s[i] < track.t_s.front() + kTposeWindowS) continue;
    session.update(exercise::ExerciseInput{track.t_s[i], track.q_G_from_upperarm[i], track.elbow_rad[i],
                                           track.elbow_G_m[i], track.wrist_G_m[i]});
  }
  return session;
}

inline exercise::ExerciseSession runTruth(const ArmRecording& recording, const exercise::ExerciseConfig& config) {
  exercise::ExerciseSession session(config);
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const double t = recording.samples[i].t_s;
    if (t < recording.samples.front().t_s + kTposeWindowS) continue;
    const ArmTruth& truth = recording.truth[i];
    session.update(exercise::ExerciseInput{t, truth.q_G_from_upperarm, truth.elbow_rad, truth.elbow_G_m, truth.wrist_G_m});
  }
  return session;
}

}  // namespace armtracker::test
