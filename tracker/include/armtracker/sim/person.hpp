#pragma once
// A simulated person who follows instructions, like a cooperative patient: what the arm does
// when the calibration wizard (calibration/wizard.hpp) asks for a pose or a motion. The
// simulator source (pipeline/sample_source.hpp) reads the cue, waits the person's reaction
// time and the end of the move under way (every via-pose is reached at rest, arm_motion.hpp),
// then follows cueViaPoses() from the pose it is in: a minimum-jerk move to the cue's pose and
// a hold, or, for the magnetometer, slow turns through every direction. Starting from the
// current pose at rest keeps the truth continuous (no jump in pose, rate or acceleration).
//
// Poses (arm_motion.hpp's joint coordinates, G the T-pose frame):
//   kHoldStill      stay where the arm is (gyro bias; between steps: waiting for the next one)
//   kElbowExtended  arm relaxed in front (plane 60°, elevation 15°), elbow straight (0°)
//   kElbowFlexed    the same shoulder pose, elbow at flexed_elbow_deg (the wizard's 90°)
//   kTurnEveryWay   a sequence of turns (turnEveryWayPoses()) that points the humerus up,
//                   down, forward, sideways, across and behind with the arm twisted in and
//                   out, so the field seen by the IMU sweeps most of the sphere; repeated
//   kTPose          the T-pose (plane 0°, elevation 90°, no twist, elbow tpose_elbow_deg)
//   kFreeMotion     the source's own motion (MotionSpec), entered through the T-pose
#include <string_view>
#include <vector>

#include "armtracker/calibration/wizard.hpp"
#include "armtracker/sim/arm_motion.hpp"

namespace armtracker::sim {

// The arm relaxed in front of the body (plane of elevation, elevation), degrees: where a
// person straightens and bends the elbow (kElbowExtended, kElbowFlexed, and the simulated
// patient's elbow flexion, sim/patient.hpp).
inline constexpr double kRelaxedPlaneDeg = 60.0;
inline constexpr double kRelaxedElevationDeg = 15.0;

enum class PersonCue { kFreeMotion, kHoldStill, kElbowExtended, kElbowFlexed, kTurnEveryWay, kTPose };

// "free motion", "hold still", "elbow extended", "elbow flexed", "turn every way", "T-pose".
std::string_view personCueName(PersonCue cue);

struct PersonParams {
  // Time from a new cue to the person starting to act on it, s. Default 0.5 (a simple visual
  // reaction plus reading the instruction's first words). Range [0, 10].
  double reaction_s = 0.5;
  // Pace of a move between two poses: it lasts move_base_s + distance / move_rate_rad_s, the
  // distance being the largest change of a joint coordinate (|Δσ|, |Δγ|, |Δθ|). Defaults
  // 0.6 s and 1.2 rad/s (a 90° move in 1.9 s, a deliberate, unhurried movement). Ranges
  // [0.1, 10] s and (0, 10] rad/s.
  double move_base_s = 0.6;
  double move_rate_rad_s = 1.2;
  // Pace of kTurnEveryWay's turns: each lasts its distance (as for a move) / this, at least
  // turn_min_s, then pauses turn_hold_s. Defaults 0.9 rad/s (peaks of the minimum-jerk
  // profile 1.875 × that, ~100°/s per joint coordinate: slow, smooth turns), 1 s and 0.2 s.
  // Ranges (0, 10] rad/s, [0.2, 20] s, [0, 5] s.
  double turn_rate_rad_s = 0.9;
  double turn_min_s = 1.0;
  double turn_hold_s = 0.2;
  // Times kTurnEveryWay runs through its sequence before holding its last pose. Default 4
  // (well past the wizard's 60 s limit). Range [1, 100].
  int turn_cycles = 4;
  // The elbow for kElbowFlexed, degrees. Default 90 (the wizard's flexed point). [0, 150].
  double flexed_elbow_deg = 90.0;
  // The elbow in the T-pose, degrees. Default 5 (MotionSpec::tpose_elbow_deg). [0, 150].
  double tpose_elbow_deg = 5.0;
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

// The largest change of a joint coordinate between two poses (|Δσ|, |Δγ|, |Δθ|), rad.
double poseDistance_rad(const JointPose& from, const JointPose& to);
// How long a move from `from` to `to` takes, s (PersonParams::move_base_s).
double moveDuration_s(const JointPose& from, const JointPose& to, const PersonParams& params);

// The via-poses of `cue` for a person at rest in `from` at t0_s: they start with {t0_s, from},
// so an ArmTrajectory through them continues the current one. kFreeMotion gives the move to
// the T-pose (the source's motion follows from there).
std::vector<ViaPose> cueViaPoses(PersonCue cue, const JointPose& from, double t0_s, const PersonParams& params);

// One run through kTurnEveryWay's poses (the elbow at 20°).
std::vector<JointPose> turnEveryWayPoses();

// What the wizard's current instruction asks of the person: a sensor step waiting for Begin or
// capturing asks for its pose (the potentiometer: extended until the first reading, then
// flexed; the magnetometer: still until Begin, then turning); a step that passed or failed,
// hold still until the next instruction; the arm, segment and done steps, the free motion.
PersonCue cueForWizard(const calibration::CalibrationWizard& wizard);

}  // namespace armtracker::sim
