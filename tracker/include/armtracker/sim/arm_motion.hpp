#pragma once
// Arm motion library for the simulator: smooth, human-like upper-arm orientations and elbow
// angles for the motions of the paper's Section IV (picking up an object, giving directions,
// hyper flexion/extension, hyper abduction/adduction, full elbow flexion) and a few clinical
// range-of-motion tests.
//
// Frames. G is the upper-arm (bone) frame of a RIGHT arm during the initial T-pose
// (conventions.hpp, paper Fig. 1): x lateral along the upper arm (shoulder → elbow), y
// anterior, z up; gravity is −z in G. The upper-arm frame is the one of
// kinematics/arm_kinematics.hpp: the elbow hinge is its z axis and flexion θ > 0 turns the
// forearm from +x toward +y. The IMU is mounted on the arm with a small error; that belongs to
// the sensor model (sensor_model.hpp), not to the motion.
//
// Shoulder angles (ISB-like meaning, swing–twist form). A pose is
//   plane of elevation φ: the horizontal direction the humerus swings toward, about +z_G from
//       lateral (+x_G, 0) toward anterior (+y_G, 90°); −90° is straight back;
//   elevation β: the angle between the humerus and the hanging arm (−z_G), 0 = hanging,
//       90° = horizontal, 180° = straight up; joint limits [0°, 180°];
//   axial rotation γ: twist about the humerus long axis (+x of the upper arm, right-hand rule;
//       for a right arm γ > 0 is external rotation); limits [−90°, 90°];
// and the humerus direction is (sin β cos φ, sin β sin φ, −cos β) in G. As rotations:
//   q_G_from_upperarm = exp(s_rotvec) ⊗ q_hanging ⊗ Rx(γ),
//   q_hanging = Ry(+90°) (the hanging arm: x_upperarm → −z_G, hinge z_upperarm → +x_G),
//   s_rotvec = β · (sin φ, −cos φ, 0): the swing from the hanging arm about the horizontal
//   axis perpendicular to the plane of elevation.
// The T-pose is φ = 0, β = 90°, γ = 0 → identity. Unlike ISB's Y-X-Y Euler angles this has no
// singularity at the hanging arm: the swing vector σ = β·(cos φ, sin φ) is what the trajectory
// interpolates, so a motion from flexion (σ in +y) to extension (σ in −y) passes through the
// hanging arm with no spin, and since the allowed region |σ| ≤ 180° is convex, straight-line
// (minimum-jerk) interpolation between via-poses never leaves the joint limits.
//
// Interpolation. Between consecutive via-poses every joint coordinate (σx, σy, γ, θ) follows
// the minimum-jerk profile x(s) = a + (b − a)(10s³ − 15s⁴ + 6s⁵), s = (t − t0)/T (Flash &
// Hogan 1985): zero velocity and acceleration at every via-pose, as in human point-to-point
// reaching. Every motion starts with a still T-pose for tpose_s, then cycles through its
// via-poses (with short holds) until duration_s, then holds the last pose.
//
// A via-pose marked pass_through is not a stop: the arm goes through it at the chord slope
// (c[i+1] − c[i−1]) / (t[i+1] − t[i−1]) of its neighbours (Catmull–Rom) with zero
// acceleration, and each segment is the quintic Hermite curve with those end velocities and
// zero end accelerations, which is the minimum-jerk profile above when both ends are at rest
// (and a straight line at constant speed when the via-poses are). A traced path is a chain of
// them (sim/patient.hpp). The first and the last via-pose are always at rest.
//
// Tremor (optional, setTremor): a sinusoid added to every joint coordinate from its start
// time, its amplitude rising over ramp_s by the minimum-jerk profile, so the T-pose before it
// stays still and the truth stays smooth.
//
// Trunk sway (optional, setTrunkSway): the trunk, and the shoulder with it, turns by a small
// rotation q_sway(t) about a pivot a fixed distance below the shoulder (the hips, a person
// standing), so the shoulder moves and the upper arm turns with the trunk:
//   q_G_from_upperarm(t) = q_sway(t) ⊗ q_arm(t),  shoulder_G_m(t) = R_sway(t)·p − p,
// q_arm the motion above (relative to the trunk; what poseAt reports), p = (0, 0,
// pivot_below_shoulder_m) the shoulder seen from the pivot. G stays world-fixed (the arm's
// frame in the T-pose, shoulder at its origin), and positions of eqs. (5)/(6) stay relative to
// the shoulder. Without it the trunk is still, as the paper's kinematics assume.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace armtracker::sim {

enum class Motion {
  kPickingUpObject,
  kGivingDirections,
  kHyperflexionExtension,
  kHyperabductionAdduction,
  kFullElbowFlexion,
  kReachForward,
  kReachSideways,
  kReachUp,
  kShoulderFlexion,
  kShoulderAbduction,
  kElbowFlexionExtension,
  kHandToMouth,
};

inline constexpr std::array<Motion, 12> kAllMotions = {
    Motion::kPickingUpObject,   Motion::kGivingDirections, Motion::kHyperflexionExtension,
    Motion::kHyperabductionAdduction, Motion::kFullElbowFlexion, Motion::kReachForward,
    Motion::kReachSideways,     Motion::kReachUp,          Motion::kShoulderFlexion,
    Motion::kShoulderAbduction, Motion::kElbowFlexionExtension, Motion::kHandToMouth,
};

// Nominal duration of one segment between via-poses: slow 2.5 s, medium 1.2 s, rapid 0.6 s
// (each varied by ±15 % per segment with the seed).
enum class Speed { kSlow, kMedium, kRapid };

inline constexpr std::array<Speed, 3> kAllSpeeds = {Speed::kSlow, Speed::kMedium, Speed::kRapid};

// Command-line names: "picking_up_object", …, "hand_to_mouth"; "slow", "medium", "rapid".
// parse* throw std::invalid_argument naming the text seen and listing the valid names.
std::string_view motionName(Motion motion);
std::string_view speedName(Speed speed);
Motion parseMotion(std::string_view name);
Speed parseSpeed(std::string_view name);
// "a, b, c": every valid name, for help texts and errors.
std::string motionNames();
std::string speedNames();

// Nominal segment duration of a speed, s.
double segmentDuration_s(Speed speed);

// Joint limits, rad.
inline constexpr double kElbowMinRad = 0.0;
inline constexpr double kElbowMaxRad = 150.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kElevationMaxRad = 3.14159265358979323846;
inline constexpr double kAxialMaxRad = 0.5 * 3.14159265358979323846;

// One arm pose in joint coordinates, rad (header comment for the meaning).
struct JointPose {
  double plane_rad = 0.0;      // φ, any value (an angle)
  double elevation_rad = 0.0;  // β, [0, π]
  double axial_rad = 0.0;      // γ, [−π/2, π/2]
  double elbow_rad = 0.0;      // θ, [0, 150°]
};

// q_G_from_upperarm of a pose (header comment); unit.
Eigen::Quaterniond shoulderRotation(const JointPose& pose);

// A via-pose reached at time t_s: at rest, or passed through (header comment).
struct ViaPose {
  double t_s = 0.0;
  JointPose pose;
  bool pass_through = false;
};

// An involuntary oscillation on top of the motion (a simulated patient's tremor): from
// start_s on, coordinate c (σx, σy, γ, θ) gets r(t)·a_c·sin(2π·frequency_hz·(t − start_s) +
// phase_rad[c]), a_c = swing_amplitude_rad for σx, σy and γ and elbow_amplitude_rad for θ,
// r rising from 0 to 1 over ramp_s (minimum-jerk). Physiological and pathological tremors are
// 3–12 Hz (Deuschl et al. 1998, "Consensus statement on tremor").
struct Tremor {
  double swing_amplitude_rad = 0.0;  // [0, 0.3] rad; 0 = none
  double elbow_amplitude_rad = 0.0;  // [0, 0.3] rad
  double frequency_hz = 5.0;         // (0, 20] Hz
  double start_s = 0.0;              // any finite time, s
  double ramp_s = 1.0;               // [0, 100] s
  std::array<double, 4> phase_rad{};  // any finite angles, rad
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

// A slow sway of the trunk (header comment): from start_s on, q_sway = exp(r(t)·v(t)) with
// v_i = amplitude_rad[i]·sin(2π·frequency_hz·(t − start_s) + phase_rad[i]) about the axes of G
// (x lateral, y anterior: tilts; z: a twist about the vertical that turns the heading), r
// rising from 0 to 1 over ramp_s (minimum-jerk). Quiet standing sways by a degree or two at
// 0.1–0.5 Hz; a person reaching or talking a few degrees more.
struct TrunkSway {
  std::array<double, 3> amplitude_rad{};  // about x_G, y_G, z_G; each [0, 0.2] rad; all 0 = still
  double frequency_hz = 0.3;              // (0, 2] Hz
  std::array<double, 3> phase_rad{};      // any finite angles, rad
  double pivot_below_shoulder_m = 0.5;    // [0, 2] m; 0 turns the trunk about the shoulder itself
  double start_s = 0.0;                   // any finite time, s
  double ramp_s = 2.0;                    // [0, 100] s
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

struct MotionSpec {
  Motion motion = Motion::kReachForward;
  Speed speed = Speed::kMedium;
  // Length of the motion including the T-pose, s; (0, 1e5]. The last via-pose is held after
  // the final segment that starts before duration_s.
  double duration_s = 30.0;
  // Varies amplitudes (±12 %), segment durations (±15 %), holds and small via-pose offsets
  // (a few degrees); same seed → same trajectory (std::mt19937).
  unsigned seed = 0;
  // Still T-pose at the start, s; [0, 1e3]. Default 3 s (enough for a T-pose initialisation).
  double tpose_s = 3.0;
  // True elbow flexion θ0 during the T-pose, degrees: people rarely extend fully (paper §IV,
  // "θ0 ≠ 0"). Default 5°. Range [0, 150].
  double tpose_elbow_deg = 5.0;

  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

class ArmTrajectory {
 public:
  // Validates the spec (throws std::invalid_argument).
  explicit ArmTrajectory(const MotionSpec& spec);
  // Through explicit via-poses (a simulated person's moves, sim/person.hpp), interpolated as
  // above: at least one, times finite and non-decreasing, every pose within the joint limits;
  // throws std::invalid_argument naming the via-pose's index, the field and its value.
  explicit ArmTrajectory(std::vector<ViaPose> via_poses);

  // A rotation at a constant rate about a fixed axis of G, q(t) = exp(rate_G · t), with a
  // fixed elbow angle; no T-pose and no joint limits. For tests and calibration set-ups
  // (a turntable), not a human motion.
  static ArmTrajectory uniformRotation(const Eigen::Vector3d& rate_G_rad_s, double elbow_rad);

  // Upper-arm (bone) orientation at t in G, unit, the trunk's sway included. Before 0 the
  // start pose, after the end the last (the sway goes on).
  Eigen::Quaterniond q_G_from_upperarm(double t_s) const;
  // The shoulder's position in G at t relative to where it was with the trunk upright, m:
  // zero without a trunk sway.
  Eigen::Vector3d shoulder_G_m(double t_s) const;
  // True elbow flexion at t, rad.
  double elbow_rad(double t_s) const;
  // Angular velocity of the upper arm in its own frame, rad/s: the central difference
  // log(q(t−h)* ⊗ q(t+h)) / 2h with h = 1e-4 s (error O(h²) ≈ 1e-8 relative).
  Eigen::Vector3d angularVelocity_upperarm_rad_s(double t_s) const;

  // The pose at t in joint coordinates (the plane of elevation is atan2 of the swing, 0 for the
  // hanging arm), tremor included, relative to the trunk (no sway), clamped to the joint limits. Not for uniformRotation
  // (asserted).
  JointPose poseAt(double t_s) const;
  // The earliest time ≥ t_s at which the planned motion is at rest (a tremor never stops):
  // t_s itself inside a hold (two equal via-poses at rest) or outside the via-poses' span,
  // else the next via-pose that is not passed through. Not for uniformRotation (asserted).
  double nextRestTime_s(double t_s) const;

  // Adds a tremor to the motion (validated; std::invalid_argument). Not for uniformRotation
  // (asserted).
  void setTremor(const Tremor& tremor);
  const Tremor& tremor() const { return tremor_; }
  // Sways the trunk under the motion (validated; std::invalid_argument). Not for
  // uniformRotation (asserted).
  void setTrunkSway(const TrunkSway& sway);
  const TrunkSway& trunkSway() const { return sway_; }

  // The via-poses in time order; the first two bracket the T-pose. Empty for uniformRotation.
  const std::vector<ViaPose>& viaPoses() const { return via_poses_; }
  // Time of the last via-pose, s (0 for uniformRotation): the trajectory is still after it.
  double endTime_s() const { return via_poses_.empty() ? 0.0 : via_poses_.back().t_s; }

 private:
  ArmTrajectory() = default;
  // The joint coordinates that are interpolated, rad: (σx, σy, γ, θ), σ = β(cos φ, sin φ).
  using Coords = Eigen::Vector4d;
  Coords coordsAt(double t_s) const;
  void setCoordsFromPoses();

  std::vector<ViaPose> via_poses_;
  std::vector<Coords> via_coords_;
  std::vector<Coords> via_rates_;  // d(coords)/dt at each via-pose, rad/s (0 at rest)
  // The sway's rotation of the trunk in G at t (identity without one).
  Eigen::Quaterniond q_G_from_trunk(double t_s) const;

  Tremor tremor_;
  TrunkSway sway_;
  bool uniform_ = false;
  Eigen::Vector3d uniform_rate_G_rad_s_ = Eigen::Vector3d::Zero();
  double uniform_elbow_rad_ = 0.0;
};

}  // namespace armtracker::sim
