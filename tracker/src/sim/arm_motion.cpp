#include "armtracker/sim/arm_motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "armtracker/sim/range_check.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker::sim {

namespace {

struct MotionEntry {
  Motion motion;
  std::string_view name;
};

constexpr std::array<MotionEntry, 12> kMotionNames = {{
    {Motion::kPickingUpObject, "picking_up_object"},
    {Motion::kGivingDirections, "giving_directions"},
    {Motion::kHyperflexionExtension, "hyperflexion_extension"},
    {Motion::kHyperabductionAdduction, "hyperabduction_adduction"},
    {Motion::kFullElbowFlexion, "full_elbow_flexion"},
    {Motion::kReachForward, "reach_forward"},
    {Motion::kReachSideways, "reach_sideways"},
    {Motion::kReachUp, "reach_up"},
    {Motion::kShoulderFlexion, "shoulder_flexion"},
    {Motion::kShoulderAbduction, "shoulder_abduction"},
    {Motion::kElbowFlexionExtension, "elbow_flexion_extension"},
    {Motion::kHandToMouth, "hand_to_mouth"},
}};

struct SpeedEntry {
  Speed speed;
  std::string_view name;
  double segment_s;
};

constexpr std::array<SpeedEntry, 3> kSpeedNames = {{
    {Speed::kSlow, "slow", 2.5},
    {Speed::kMedium, "medium", 1.2},
    {Speed::kRapid, "rapid", 0.6},
}};

// A via-pose of a motion's cycle, degrees (header: φ, β, γ, θ).
struct PoseDeg {
  double plane_deg;
  double elevation_deg;
  double axial_deg;
  double elbow_deg;
};

// One cycle of each motion, repeated until the motion's duration. The poses are typical
// values for an adult (clinical range of motion: flexion ~170°, abduction ~170°, extension
// ~50°, elbow flexion ~145°); the seed varies them.
std::vector<PoseDeg> motionCycle(Motion motion) {
  switch (motion) {
    case Motion::kPickingUpObject:  // reach down to a table, grasp, lift to the chest, put down
      return {{70, 40, 0, 35}, {75, 45, 0, 20}, {70, 30, -10, 100}, {45, 15, 0, 60}, {45, 10, 0, 20}};
    case Motion::kGivingDirections:  // point to the side, front-side and front, then gesture
      return {{10, 85, 0, 10}, {50, 90, 0, 10}, {90, 95, 0, 15}, {70, 60, 0, 60}, {40, 10, 0, 20}};
    case Motion::kHyperflexionExtension:  // overhead in the sagittal plane, then behind the body
      return {{90, 170, 0, 10}, {90, 10, 0, 15}, {-90, 50, 0, 10}, {90, 10, 0, 15}};
    case Motion::kHyperabductionAdduction:  // overhead in the frontal plane, then across the chest
      return {{0, 170, 0, 10}, {0, 10, 0, 15}, {150, 45, 0, 20}, {0, 10, 0, 15}};
    case Motion::kFullElbowFlexion:  // full elbow range, arm hanging and in T-pose
      return {{45, 10, 0, 5}, {45, 10, 0, 145}, {45, 10, 0, 5}, {0, 90, 0, 145}, {0, 90, 0, 5}};
    case Motion::kReachForward:
      return {{60, 10, 0, 80}, {90, 85, 0, 10}};
    case Motion::kReachSideways:
      return {{30, 10, 0, 80}, {0, 85, 0, 10}};
    case Motion::kReachUp:
      return {{60, 10, 0, 80}, {60, 165, 0, 10}};
    case Motion::kShoulderFlexion:
      return {{90, 10, 0, 10}, {90, 160, 0, 10}};
    case Motion::kShoulderAbduction:
      return {{0, 10, 0, 10}, {0, 160, 0, 10}};
    case Motion::kElbowFlexionExtension:
      return {{60, 20, 0, 10}, {60, 20, 10, 130}};
    case Motion::kHandToMouth:  // shoulder forward, internal rotation, elbow ~140°
      return {{60, 10, 0, 15}, {75, 35, -20, 140}};
  }
  throw std::invalid_argument("Motion = " + std::to_string(static_cast<int>(motion)) + ", not a valid motion");
}

JointPose toJointPose(const PoseDeg& pose) {
  JointPose joint;
  joint.plane_rad = pose.plane_deg * kRadPerDeg;
  joint.elevation_rad = std::clamp(pose.elevation_deg * kRadPerDeg, 0.0, kElevationMaxRad);
  joint.axial_rad = std::clamp(pose.axial_deg * kRadPerDeg, -kAxialMaxRad, kAxialMaxRad);
  joint.elbow_rad = std::clamp(pose.elbow_deg * kRadPerDeg, kElbowMinRad, kElbowMaxRad);
  return joint;
}

// Minimum-jerk profile (Flash & Hogan 1985): 0 → 1 on [0, 1], zero velocity and acceleration
// at both ends.
double minimumJerk(double s) {
  const double s3 = s * s * s;
  return s3 * (10.0 + s * (-15.0 + 6.0 * s));
}

Eigen::Quaterniond hangingArm() {
  // Ry(+90°): x_upperarm → −z_G, z_upperarm → +x_G.
  const double half = 0.25 * kPi;
  return Eigen::Quaterniond(std::cos(half), 0.0, std::sin(half), 0.0);
}

Eigen::Quaterniond rotationFromCoords(double swing_x_rad, double swing_y_rad, double axial_rad) {
  const Eigen::Quaterniond swing = so3::exp(Eigen::Vector3d(swing_y_rad, -swing_x_rad, 0.0));
  const Eigen::Quaterniond twist(std::cos(0.5 * axial_rad), std::sin(0.5 * axial_rad), 0.0, 0.0);
  return (swing * hangingArm() * twist).normalized();
}

}  // namespace

std::string_view motionName(Motion motion) {
  for (const MotionEntry& entry : kMotionNames) {
    if (entry.motion == motion) return entry.name;
  }
  throw std::invalid_argument("Motion = " + std::to_string(static_cast<int>(motion)) + ", not a valid motion");
}

std::string_view speedName(Speed speed) {
  for (const SpeedEntry& entry : kSpeedNames) {
    if (entry.speed == speed) return entry.name;
  }
  throw std::invalid_argument("Speed = " + std::to_string(static_cast<int>(speed)) + ", not a valid speed");
}

std::string motionNames() {
  std::string names;
  for (const MotionEntry& entry : kMotionNames) {
    if (!names.empty()) names += ", ";
    names += entry.name;
  }
  return names;
}

std::string speedNames() {
  std::string names;
  for (const SpeedEntry& entry : kSpeedNames) {
    if (!names.empty()) names += ", ";
    names += entry.name;
  }
  return names;
}

Motion parseMotion(std::string_view name) {
  for (const MotionEntry& entry : kMotionNames) {
    if (entry.name == name) return entry.motion;
  }
  throw std::invalid_argument("motion '" + std::string(name) + "' is unknown, expected one of: " + motionNames());
}

Speed parseSpeed(std::string_view name) {
  for (const SpeedEntry& entry : kSpeedNames) {
    if (entry.name == name) return entry.speed;
  }
  throw std::invalid_argument("speed '" + std::string(name) + "' is unknown, expected one of: " + speedNames());
}

double segmentDuration_s(Speed speed) {
  for (const SpeedEntry& entry : kSpeedNames) {
    if (entry.speed == speed) return entry.segment_s;
  }
  throw std::invalid_argument("Speed = " + std::to_string(static_cast<int>(speed)) + ", not a valid speed");
}

Eigen::Quaterniond shoulderRotation(const JointPose& pose) {
  return rotationFromCoords(pose.elevation_rad * std::cos(pose.plane_rad),
                            pose.elevation_rad * std::sin(pose.plane_rad), pose.axial_rad);
}

void MotionSpec::validate() const {
  motionName(motion);
  speedName(speed);
  requireFiniteIn("MotionSpec", "duration_s", duration_s, 0.0, 1e5, "s");
  if (duration_s <= 0.0) {
    throw std::invalid_argument("MotionSpec.duration_s = " + shortestNumber(duration_s) +
                                " s, expected a finite value in (0, 1e5] s");
  }
  requireFiniteIn("MotionSpec", "tpose_s", tpose_s, 0.0, 1e3, "s");
  requireFiniteIn("MotionSpec", "tpose_elbow_deg", tpose_elbow_deg, 0.0, kElbowMaxRad * kDegPerRad, "deg");
}

ArmTrajectory::ArmTrajectory(const MotionSpec& spec) {
  spec.validate();
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  // Amplitude ±12 %, segment duration ±15 %, offsets of a few degrees, holds 0–0.4 s (rapid
  // motions hold less), all fresh for every repetition of the cycle.
  constexpr double kAmplitudeVariation = 0.12;
  constexpr double kDurationVariation = 0.15;
  constexpr double kPlaneOffsetDeg = 5.0;
  constexpr double kElevationOffsetDeg = 3.0;
  constexpr double kAxialOffsetDeg = 5.0;
  constexpr double kElbowOffsetDeg = 3.0;
  const double segment_s = segmentDuration_s(spec.speed);
  const double max_hold_s = 0.4 * segment_s / segmentDuration_s(Speed::kSlow) + 0.1;

  const JointPose tpose = toJointPose({0.0, 90.0, 0.0, spec.tpose_elbow_deg});
  via_poses_.push_back({0.0, tpose});
  via_poses_.push_back({spec.tpose_s, tpose});

  const std::vector<PoseDeg> cycle = motionCycle(spec.motion);
  double t_s = spec.tpose_s;
  while (t_s < spec.duration_s) {
    for (const PoseDeg& nominal : cycle) {
      if (t_s >= spec.duration_s) break;
      PoseDeg varied = nominal;
      varied.elevation_deg = nominal.elevation_deg * (1.0 + kAmplitudeVariation * unit(rng)) +
                             kElevationOffsetDeg * unit(rng);
      varied.elbow_deg = nominal.elbow_deg * (1.0 + kAmplitudeVariation * unit(rng)) + kElbowOffsetDeg * unit(rng);
      varied.plane_deg = nominal.plane_deg + kPlaneOffsetDeg * unit(rng);
      varied.axial_deg = nominal.axial_deg + kAxialOffsetDeg * unit(rng);
      const JointPose pose = toJointPose(varied);
      t_s += segment_s * (1.0 + kDurationVariation * unit(rng));
      via_poses_.push_back({t_s, pose});
      const double hold_s = max_hold_s * 0.5 * (1.0 + unit(rng));
      t_s += hold_s;
      via_poses_.push_back({t_s, pose});
    }
  }

  setCoordsFromPoses();
}

ArmTrajectory::ArmTrajectory(std::vector<ViaPose> via_poses) : via_poses_(std::move(via_poses)) {
  if (via_poses_.empty()) throw std::invalid_argument("ArmTrajectory: no via-poses, expected at least one");
  for (std::size_t i = 0; i < via_poses_.size(); ++i) {
    const ViaPose& via = via_poses_[i];
    const std::string name = "via_poses[" + std::to_string(i) + "]";
    const auto check = [&name](const char* field, double value, double lo, double hi) {
      if (std::isfinite(value) && value >= lo && value <= hi) return;
      throw std::invalid_argument("ArmTrajectory: " + name + "." + field + " = " + shortestNumber(value) +
                                  ", expected a finite value in [" + shortestNumber(lo) + ", " + shortestNumber(hi) + "]");
    };
    const double previous_t_s = i == 0 ? -1e9 : via_poses_[i - 1].t_s;
    check("t_s", via.t_s, previous_t_s, 1e9);
    check("pose.plane_rad", via.pose.plane_rad, -1e3, 1e3);
    check("pose.elevation_rad", via.pose.elevation_rad, 0.0, kElevationMaxRad);
    check("pose.axial_rad", via.pose.axial_rad, -kAxialMaxRad, kAxialMaxRad);
    check("pose.elbow_rad", via.pose.elbow_rad, kElbowMinRad, kElbowMaxRad);
  }
  setCoordsFromPoses();
}

void ArmTrajectory::setCoordsFromPoses() {
  via_coords_.clear();
  via_coords_.reserve(via_poses_.size());
  for (const ViaPose& via : via_poses_) {
    const JointPose& pose = via.pose;
    via_coords_.emplace_back(pose.elevation_rad * std::cos(pose.plane_rad), pose.elevation_rad * std::sin(pose.plane_rad),
                             pose.axial_rad, pose.elbow_rad);
  }
  via_rates_.assign(via_poses_.size(), Coords::Zero());
  for (std::size_t i = 1; i + 1 < via_poses_.size(); ++i) {
    const double span_s = via_poses_[i + 1].t_s - via_poses_[i - 1].t_s;
    if (via_poses_[i].pass_through && span_s > 0.0) via_rates_[i] = (via_coords_[i + 1] - via_coords_[i - 1]) / span_s;
  }
}

void Tremor::validate() const {
  requireFiniteIn("Tremor", "swing_amplitude_rad", swing_amplitude_rad, 0.0, 0.3, "rad");
  requireFiniteIn("Tremor", "elbow_amplitude_rad", elbow_amplitude_rad, 0.0, 0.3, "rad");
  requireFiniteIn("Tremor", "frequency_hz", frequency_hz, 0.0, 20.0, "Hz", /*open_low=*/true);
  requireFiniteIn("Tremor", "start_s", start_s, -1e9, 1e9, "s");
  requireFiniteIn("Tremor", "ramp_s", ramp_s, 0.0, 100.0, "s");
  for (const double phase : phase_rad) requireFiniteIn("Tremor", "phase_rad", phase, -1e3, 1e3, "rad");
}

void ArmTrajectory::setTremor(const Tremor& tremor) {
  assert(!uniform_);
  tremor.validate();
  tremor_ = tremor;
}

void TrunkSway::validate() const {
  for (const double amplitude : amplitude_rad) requireFiniteIn("TrunkSway", "amplitude_rad", amplitude, 0.0, 0.2, "rad");
  requireFiniteIn("TrunkSway", "frequency_hz", frequency_hz, 0.0, 2.0, "Hz", /*open_low=*/true);
  for (const double phase : phase_rad) requireFiniteIn("TrunkSway", "phase_rad", phase, -1e3, 1e3, "rad");
  requireFiniteIn("TrunkSway", "pivot_below_shoulder_m", pivot_below_shoulder_m, 0.0, 2.0, "m");
  requireFiniteIn("TrunkSway", "start_s", start_s, -1e9, 1e9, "s");
  requireFiniteIn("TrunkSway", "ramp_s", ramp_s, 0.0, 100.0, "s");
}

void ArmTrajectory::setTrunkSway(const TrunkSway& sway) {
  assert(!uniform_);
  sway.validate();
  sway_ = sway;
}

Eigen::Quaterniond ArmTrajectory::q_G_from_trunk(double t_s) const {
  const double since_s = t_s - sway_.start_s;
  const bool still = sway_.amplitude_rad == std::array<double, 3>{};
  if (since_s <= 0.0 || still) return Eigen::Quaterniond::Identity();
  const double ramp = sway_.ramp_s > 0.0 ? minimumJerk(std::min(1.0, since_s / sway_.ramp_s)) : 1.0;
  const double wt = 2.0 * kPi * sway_.frequency_hz * since_s;
  Eigen::Vector3d rotation_G_rad;
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    rotation_G_rad(i) = ramp * sway_.amplitude_rad[axis] * std::sin(wt + sway_.phase_rad[axis]);
  }
  return so3::exp(rotation_G_rad);
}

Eigen::Vector3d ArmTrajectory::shoulder_G_m(double t_s) const {
  const Eigen::Vector3d shoulder_from_pivot_G_m(0.0, 0.0, sway_.pivot_below_shoulder_m);
  return q_G_from_trunk(t_s) * shoulder_from_pivot_G_m - shoulder_from_pivot_G_m;
}

ArmTrajectory ArmTrajectory::uniformRotation(const Eigen::Vector3d& rate_G_rad_s, double elbow_rad) {
  ArmTrajectory trajectory;
  trajectory.uniform_ = true;
  trajectory.uniform_rate_G_rad_s_ = rate_G_rad_s;
  trajectory.uniform_elbow_rad_ = elbow_rad;
  return trajectory;
}

ArmTrajectory::Coords ArmTrajectory::coordsAt(double t_s) const {
  Coords planned;
  if (!(t_s > via_poses_.front().t_s)) {
    planned = via_coords_.front();
  } else if (t_s >= via_poses_.back().t_s) {
    planned = via_coords_.back();
  } else {
    // First via-pose strictly after t; the segment is [next − 1, next].
    const auto next = std::upper_bound(via_poses_.begin(), via_poses_.end(), t_s,
                                       [](double t, const ViaPose& via) { return t < via.t_s; });
    const std::size_t i = static_cast<std::size_t>(next - via_poses_.begin());
    const double t0 = via_poses_[i - 1].t_s;
    const double duration_s = via_poses_[i].t_s - t0;
    const double s = std::clamp((t_s - t0) / duration_s, 0.0, 1.0);
    // Quintic Hermite with zero end accelerations (header); h3 is the minimum-jerk profile.
    const double s3 = s * s * s;
    const double h3 = minimumJerk(s);
    const double h1 = s + s3 * (-6.0 + s * (8.0 - 3.0 * s));
    const double h2 = s3 * (-4.0 + s * (7.0 - 3.0 * s));
    planned = via_coords_[i - 1] + (via_coords_[i] - via_coords_[i - 1]) * h3 +
              duration_s * (via_rates_[i - 1] * h1 + via_rates_[i] * h2);
  }
  const double since_s = t_s - tremor_.start_s;
  if (since_s <= 0.0 || (tremor_.swing_amplitude_rad == 0.0 && tremor_.elbow_amplitude_rad == 0.0)) return planned;
  const double ramp = tremor_.ramp_s > 0.0 ? minimumJerk(std::min(1.0, since_s / tremor_.ramp_s)) : 1.0;
  const double wt = 2.0 * kPi * tremor_.frequency_hz * since_s;
  for (int c = 0; c < 4; ++c) {
    const double amplitude_rad = c == 3 ? tremor_.elbow_amplitude_rad : tremor_.swing_amplitude_rad;
    planned[c] += ramp * amplitude_rad * std::sin(wt + tremor_.phase_rad[static_cast<std::size_t>(c)]);
  }
  return planned;
}

JointPose ArmTrajectory::poseAt(double t_s) const {
  assert(!uniform_);
  const Coords coords = coordsAt(t_s);
  JointPose pose;
  pose.elevation_rad = std::clamp(std::hypot(coords[0], coords[1]), 0.0, kElevationMaxRad);
  pose.plane_rad = pose.elevation_rad > 0.0 ? std::atan2(coords[1], coords[0]) : 0.0;
  pose.axial_rad = std::clamp(coords[2], -kAxialMaxRad, kAxialMaxRad);
  pose.elbow_rad = std::clamp(coords[3], kElbowMinRad, kElbowMaxRad);
  return pose;
}

double ArmTrajectory::nextRestTime_s(double t_s) const {
  assert(!uniform_);
  if (!(t_s > via_poses_.front().t_s) || t_s >= via_poses_.back().t_s) return t_s;
  const auto next = std::upper_bound(via_poses_.begin(), via_poses_.end(), t_s,
                                     [](double t, const ViaPose& via) { return t < via.t_s; });
  std::size_t i = static_cast<std::size_t>(next - via_poses_.begin());
  const bool hold = via_coords_[i - 1] == via_coords_[i] && via_rates_[i - 1].isZero(0.0) && via_rates_[i].isZero(0.0);
  if (hold) return t_s;
  while (i + 1 < via_poses_.size() && !via_rates_[i].isZero(0.0)) ++i;
  return via_poses_[i].t_s;
}

Eigen::Quaterniond ArmTrajectory::q_G_from_upperarm(double t_s) const {
  if (uniform_) return so3::exp(uniform_rate_G_rad_s_ * t_s);
  const Coords coords = coordsAt(t_s);
  return (q_G_from_trunk(t_s) * rotationFromCoords(coords[0], coords[1], coords[2])).normalized();
}

double ArmTrajectory::elbow_rad(double t_s) const {
  if (uniform_) return uniform_elbow_rad_;
  return std::clamp(coordsAt(t_s)[3], kElbowMinRad, kElbowMaxRad);
}

Eigen::Vector3d ArmTrajectory::angularVelocity_upperarm_rad_s(double t_s) const {
  constexpr double kStepS = 1e-4;
  const Eigen::Quaterniond q_before = q_G_from_upperarm(t_s - kStepS);
  const Eigen::Quaterniond q_after = q_G_from_upperarm(t_s + kStepS);
  // Body frame: q(t+h) = q(t−h) ⊗ exp(ω_body · 2h).
  return so3::log(q_before.conjugate() * q_after) / (2.0 * kStepS);
}

}  // namespace armtracker::sim
