#include "armtracker/sim/patient.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/sim/range_check.hpp"

namespace armtracker::sim {

namespace {

JointPose poseDeg(double plane_deg, double elevation_deg, double axial_deg, double elbow_deg) {
  return {plane_deg * kRadPerDeg, elevation_deg * kRadPerDeg, axial_deg * kRadPerDeg, elbow_deg * kRadPerDeg};
}

// The impaired pace (header).
PersonParams impairedPace(const PatientParams& params) {
  PersonParams pace = params.person;
  pace.reaction_s *= 1.0 + params.impairment;
  pace.move_base_s *= 1.0 + params.impairment;
  pace.move_rate_rad_s *= 1.0 - 0.6 * params.impairment;
  return pace;
}

// A motion under construction: the via-poses so far, the trajectory through them with the
// patient's tremor, and the pace.
class Plan {
 public:
  Plan(const PatientParams& params, std::mt19937& rng) : pace_(impairedPace(params)) {
    const JointPose tpose = poseDeg(0.0, 90.0, 0.0, params.tpose_elbow_deg);
    via_ = {{0.0, tpose}, {params.tpose_s, tpose}};
    std::uniform_real_distribution<double> phase(-kPi, kPi);
    tremor_.swing_amplitude_rad = params.impairment * params.tremor_deg * kRadPerDeg;
    tremor_.elbow_amplitude_rad = 1.5 * tremor_.swing_amplitude_rad;
    tremor_.frequency_hz = params.tremor_hz;
    tremor_.start_s = params.tpose_s;
    for (double& p : tremor_.phase_rad) p = phase(rng);
  }
  const JointPose& lastPose() const { return via_.back().pose; }
  double endTime_s() const { return via_.back().t_s; }
  const PersonParams& pace() const { return pace_; }
  // A move from the last pose to `to`, ending at rest.
  void moveTo(const JointPose& to) { via_.push_back({endTime_s() + moveDuration_s(lastPose(), to, pace_), to}); }
  void hold(double duration_s) { via_.push_back({endTime_s() + duration_s, lastPose()}); }
  void passThrough(double t_s, const JointPose& pose) { via_.push_back({t_s, pose, true}); }
  void restAt(double t_s, const JointPose& pose) { via_.push_back({t_s, pose}); }
  // Drops what was planned after t_s, at which the arm is at rest.
  void cutAt(double t_s) {
    while (via_.size() > 1 && via_.back().t_s > t_s) via_.pop_back();
    if (via_.back().t_s < t_s) hold(t_s - endTime_s());
  }
  ArmTrajectory trajectory() const {
    ArmTrajectory trajectory(via_);
    trajectory.setTremor(tremor_);
    return trajectory;
  }

 private:
  PersonParams pace_;
  std::vector<ViaPose> via_;
  Tremor tremor_;
};

PatientMotion reachMotion(const exercise::ExerciseConfig& config, const PatientParams& params, const JointLimits& limits,
                          std::mt19937& rng) {
  Plan plan(params, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  exercise::ExerciseSession session(config);
  const exercise::ReachExercise& reach = *session.reach();
  const double end_limit_s =
      params.session_start_s + reach.params().target_count * reach.params().time_limit_s + 1.0;
  ArmTrajectory trajectory = plan.trajectory();
  std::optional<std::size_t> planned;
  auto k = static_cast<long long>(std::ceil(params.session_start_s * params.sample_rate_hz - 1e-9));
  double end_s = end_limit_s;
  for (;; ++k) {
    const double t_s = static_cast<double>(k) * (1.0 / params.sample_rate_hz);  // simulate()'s grid
    if (t_s > end_limit_s) break;
    const ArmPose arm = armPose(trajectory.q_G_from_upperarm(t_s), trajectory.elbow_rad(t_s), config.geometry);
    session.update(exercise::ExerciseInput{t_s, arm.q_world_from_upperarm, trajectory.elbow_rad(t_s),
                                           arm.elbow_world_m, arm.wrist_world_m});
    if (session.finished()) {
      end_s = t_s + 1.0;
      break;
    }
    const std::optional<std::size_t> active = reach.activeTarget();
    if (!active || active == planned) continue;
    const exercise::ReachTargetResult& shown = reach.results()[*active];
    if (t_s < *shown.shown_t_s + plan.pace().reaction_s || trajectory.nextRestTime_s(t_s) != t_s) continue;
    // The target appeared a reaction time ago and the arm is at rest: reach for it from here.
    plan.cutAt(t_s);
    const Eigen::Vector3d target_G_m = shown.target.position_G_m;
    const JointPose aim = poseForWrist(target_G_m, config.geometry, limits).pose;
    if (unit(rng) < params.overshoot_probability) {
      const Eigen::Vector3d from_G_m = wristOf(plan.lastPose(), config.geometry);
      const Eigen::Vector3d beyond_G_m = target_G_m + (target_G_m - from_G_m).normalized() * params.overshoot_radii *
                                                          shown.target.radius_m * (0.7 + 0.6 * unit(rng));
      plan.moveTo(poseForWrist(beyond_G_m, config.geometry, limits).pose);
    }
    plan.moveTo(aim);
    trajectory = plan.trajectory();
    planned = active;
  }
  return {trajectory, end_s};
}

PatientMotion romMotion(const exercise::ExerciseConfig& config, const PatientParams& params, const JointLimits& limits,
                        std::mt19937& rng) {
  Plan plan(params, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto poses = [&](double top_fraction) -> std::pair<JointPose, JointPose> {
    const double top_shoulder_rad = std::min(175.0 * kRadPerDeg, limits.elevation_max_rad) * top_fraction;
    const double rest_elbow_rad = limits.clamp(poseDeg(0.0, 0.0, 0.0, 10.0)).elbow_rad;
    switch (config.movement) {
      case exercise::RomMovement::kShoulderFlexion:
      case exercise::RomMovement::kShoulderAbduction: {
        const double plane_rad = config.movement == exercise::RomMovement::kShoulderFlexion ? 0.5 * kPi : 0.0;
        return {{plane_rad, 10.0 * kRadPerDeg, 0.0, rest_elbow_rad}, {plane_rad, top_shoulder_rad, 0.0, rest_elbow_rad}};
      }
      case exercise::RomMovement::kElbowFlexion: {
        const JointPose relaxed = poseDeg(kRelaxedPlaneDeg, kRelaxedElevationDeg, 0.0, 0.0);
        JointPose flexed = relaxed;
        flexed.elbow_rad = limits.elbow_max_rad * top_fraction;
        return {limits.clamp(relaxed), flexed};
      }
    }
    throw std::invalid_argument("RomMovement = " + std::to_string(static_cast<int>(config.movement)) + ", not a movement");
  };
  plan.moveTo(poses(1.0).first);
  while (plan.endTime_s() < params.duration_s) {
    const auto [rest, top] = poses(0.93 + 0.07 * unit(rng));
    plan.hold(0.3 + 0.4 * unit(rng));
    plan.moveTo(top);
    plan.hold(0.2 + 0.4 * unit(rng));
    plan.moveTo(rest);
  }
  return {plan.trajectory(), params.duration_s};
}

PatientMotion pathMotion(const exercise::ExerciseConfig& config, const PatientParams& params, const JointLimits& limits,
                         std::mt19937& rng) {
  Plan plan(params, rng);
  const exercise::ExerciseSession session(config);  // the path the scorer measures against
  const exercise::ExercisePath& path = session.path()->path();
  const double speed_mps = params.path_speed_mps * (1.0 - 0.6 * params.impairment);
  // The via-poses along one traversal: the path's vertices kPathViasPerLap apart in u, with
  // the arc length to each.
  const std::size_t n = path.points_G_m.size();
  const std::size_t stride = std::max<std::size_t>(1, n / kPathViasPerLap);
  std::vector<JointPose> lap;
  std::vector<double> arc_m;
  for (std::size_t i = 0; i < n; i += stride) {
    lap.push_back(poseForWrist(path.points_G_m[i], config.geometry, limits).pose);
    arc_m.push_back(path.arc_m[i]);
  }
  if (path.closed) {
    lap.push_back(lap.front());
    arc_m.push_back(path.length_m);
  } else if (arc_m.back() < path.length_m) {
    lap.push_back(poseForWrist(path.points_G_m.back(), config.geometry, limits).pose);
    arc_m.push_back(path.length_m);
  }
  plan.moveTo(lap.front());
  plan.hold(0.5);
  bool forward = true;
  while (plan.endTime_s() < params.duration_s) {
    const double t0_s = plan.endTime_s();
    for (std::size_t j = 1; j < lap.size(); ++j) {
      const std::size_t i = forward ? j : lap.size() - 1 - j;
      const double travelled_m = forward ? arc_m[i] : path.length_m - arc_m[i];
      const double t_s = t0_s + travelled_m / speed_mps;
      const bool last = j + 1 == lap.size();
      if (last && (!path.closed || t_s >= params.duration_s)) {
        plan.restAt(t_s, lap[i]);
      } else {
        plan.passThrough(t_s, lap[i]);
      }
    }
    if (!path.closed) {
      forward = !forward;
      plan.hold(0.3);
    }
  }
  return {plan.trajectory(), plan.endTime_s() + 0.5};
}

}  // namespace

void PatientParams::validate() const {
  requireFiniteIn("PatientParams", "impairment", impairment, 0.0, 1.0, "");
  person.validate();
  requireFiniteIn("PatientParams", "overshoot_probability", overshoot_probability, 0.0, 1.0, "");
  requireFiniteIn("PatientParams", "overshoot_radii", overshoot_radii, 0.0, 5.0, "");
  requireFiniteIn("PatientParams", "path_speed_mps", path_speed_mps, 0.01, 2.0, "m/s");
  requireFiniteIn("PatientParams", "tremor_deg", tremor_deg, 0.0, 10.0, "deg");
  requireFiniteIn("PatientParams", "tremor_hz", tremor_hz, 0.0, 20.0, "Hz", true);
  requireFiniteIn("PatientParams", "tpose_s", tpose_s, 0.0, 1e3, "s");
  requireFiniteIn("PatientParams", "tpose_elbow_deg", tpose_elbow_deg, 0.0, kElbowMaxRad * kDegPerRad, "deg");
  requireFiniteIn("PatientParams", "session_start_s", session_start_s, 0.0, 1e3, "s");
  requireFiniteIn("PatientParams", "sample_rate_hz", sample_rate_hz, 1.0, 1e4, "Hz");
  requireFiniteIn("PatientParams", "duration_s", duration_s, 0.0, 1e5, "s", true);
}

JointLimits patientLimits(double impairment) {
  requireFiniteIn("patientLimits", "impairment", impairment, 0.0, 1.0, "");
  const double f = 1.0 - 0.75 * impairment;
  constexpr double kElbowRestRad = 90.0 * kRadPerDeg;
  JointLimits limits;
  limits.elevation_max_rad = kElevationMaxRad * f;
  limits.axial_max_rad = kAxialMaxRad * f;
  limits.elbow_min_rad = kElbowRestRad * (1.0 - f);
  limits.elbow_max_rad = kElbowRestRad + (kElbowMaxRad - kElbowRestRad) * f;
  return limits;
}

PatientMotion patientMotion(const exercise::ExerciseConfig& exercise, const PatientParams& params) {
  params.validate();
  exercise.validate();
  if (exercise.geometry.side != ArmSide::kRight) {
    throw std::invalid_argument("ExerciseConfig.geometry.side = left, expected right: a simulated patient has a right arm");
  }
  const JointLimits limits = patientLimits(params.impairment);
  std::mt19937 rng(params.seed);
  switch (exercise.kind) {
    case exercise::ExerciseKind::kReach: return reachMotion(exercise, params, limits, rng);
    case exercise::ExerciseKind::kRangeOfMotion: return romMotion(exercise, params, limits, rng);
    case exercise::ExerciseKind::kPathFollowing: return pathMotion(exercise, params, limits, rng);
  }
  throw std::invalid_argument("ExerciseKind = " + std::to_string(static_cast<int>(exercise.kind)) + ", not an exercise");
}

}  // namespace armtracker::sim
