#pragma once
// A simulated patient who performs a rehabilitation exercise (exercise/session.hpp): the arm
// motion of a person doing reach, rom or path, unimpaired or impaired, as an ArmTrajectory
// (sim/arm_motion.hpp) that `armtracker simulate --exercise` records and the viewer's
// simulator source plays (pipeline/sample_source.hpp). Every motion starts with the still
// T-pose the tracker needs (tpose_s), then:
//   reach  the exercise's own targets in order (the same ExerciseConfig, so the same seeded
//          placement as `armtracker exercise reach`). The patient is paced by the scorer
//          itself: an ExerciseSession run alongside, fed with the patient's own true arm on the
//          sensors' sample grid from session_start_s on (when the tracker's T-pose window ends
//          and the scored session starts), says when each target appears (the first at once,
//          the next when one is touched or times out), as a person watching the screen sees
//          it. Reaction time after a target appears (and the end of the move under way), then
//          a minimum-jerk reach to the pose that puts the wrist at the target's centre
//          (sim/arm_inverse_kinematics.hpp); with overshoot_probability the primary reach ends
//          overshoot_radii target radii beyond it, at rest, and a corrective move follows; the
//          arm stays in the target until the next one appears (so past the hold time by the
//          reaction time, margin for the tracking's error). A target the limits cannot reach
//          is reached for as far as they allow until it times out. The motion ends 1 s after
//          the session finishes.
//   rom    the chosen movement swept repeatedly from rest (elevation 10°, or the elbow at its
//          most extended) to near the top of the range (93–100 %, drawn per repetition, of
//          min(175°, the limit) for the shoulder in its plane: flexion at φ = 90°, abduction at
//          φ = 0°; of the elbow's limit with the arm relaxed in front, person.hpp), holding
//          briefly at each end, until duration_s.
//   path   the exercise's path (the same ExercisePath), the wrist moved at path_speed_mps
//          through pass-through via-poses, kPathViasPerLap per lap (or along the line): laps
//          of a closed path, out and back along the line; the traversal under way at
//          duration_s is finished, and the motion ends 0.5 s after it.
// Impairment I ∈ [0, 1] (0 = unimpaired): the joint ranges shrink to a fraction f
// (patientLimits: f = 1 − 0.75·I), reaction and the fixed part of each move take 1 + I times as long and the
// moves' rate and the path speed fall to 1 − 0.6·I; a tremor (Tremor, arm_motion.hpp) of
// I·tremor_deg on the shoulder coordinates and 1.5 times that on the elbow at tremor_hz starts
// after the T-pose. A patient has a right arm (the simulator's).
#include "armtracker/exercise/session.hpp"
#include "armtracker/sim/arm_inverse_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/person.hpp"

namespace armtracker::sim {

inline constexpr int kPathViasPerLap = 64;

struct PatientParams {
  // 0 = unimpaired .. 1 = severely impaired (header). Default 0, range [0, 1].
  double impairment = 0.0;
  // The unimpaired pace: reaction time and moves (person.hpp: a move lasts move_base_s +
  // distance / move_rate_rad_s). Defaults 0.4 s, 0.5 s, 1.5 rad/s: a brisker reach than the
  // wizard's cooperative person, a 90° reach in 1.5 s. Ranges: PersonParams::validate.
  PersonParams person{.reaction_s = 0.4, .move_base_s = 0.5, .move_rate_rad_s = 1.5};
  // Share of reaches that overshoot, and by how far (target radii beyond the centre, along the
  // reach; each drawn 0.7–1.3 times this). Defaults 0.3 and 1.5; ranges [0, 1] and [0, 5].
  double overshoot_probability = 0.3;
  double overshoot_radii = 1.5;
  // The wrist's speed along a path, m/s, unimpaired. Default 0.15, range [0.01, 2].
  double path_speed_mps = 0.15;
  // Tremor at impairment 1: amplitude on the shoulder coordinates, deg (the elbow's 1.5 times
  // it), and frequency, Hz. Defaults 2.5° (about 2.5 cm at the wrist) and 5 Hz. Ranges
  // [0, 10] deg, (0, 20] Hz.
  double tremor_deg = 2.5;
  double tremor_hz = 5.0;
  // The still T-pose at the start, s, and its elbow, deg. Defaults 3 s and 5° (MotionSpec's).
  // Ranges [0, 1000] s, [0, 150]°.
  double tpose_s = 3.0;
  double tpose_elbow_deg = 5.0;
  // Reach: when the scored session's first sample comes, s (ArmTrackingParams::
  // tpose_alignment_s, the T-pose window). Default 2, range [0, 1000].
  double session_start_s = 2.0;
  // The grid the scorer sees the arm on, Hz (SensorModelParams::rate_hz). Default 100,
  // range [1, 10000].
  double sample_rate_hz = 100.0;
  // rom and path: the motion's length including the T-pose, s. Default 40, range (0, 1e5].
  // reach ends 1 s after its session (at most session_start_s + targets × time limit + 1 s).
  double duration_s = 40.0;
  // Draws the overshoots, the range swept per repetition and the tremor's phases
  // (std::mt19937); the reach targets come from the exercise's own seed.
  unsigned seed = 1;
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

// The joint ranges at an impairment (header): elevation [0, 180°·f], axial rotation ±90°·f,
// the elbow [90°(1 − f), 90° + 60°·f] (shrinking toward a flexed rest), f = 1 − 0.75·I.
JointLimits patientLimits(double impairment);

struct PatientMotion {
  ArmTrajectory trajectory;
  double duration_s = 0.0;  // the recording's length, T-pose included, s
};

// The patient's motion for the exercise (header). Throws std::invalid_argument for bad params,
// a bad config or a left arm.
PatientMotion patientMotion(const exercise::ExerciseConfig& exercise, const PatientParams& params);

}  // namespace armtracker::sim
