#include "armtracker/exercise/reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/param_checks.hpp"

namespace armtracker::exercise {

void ReachParams::validate() const {
  requireInRange("ReachParams.target_count", target_count, 1, 100);
  requireInRange("ReachParams.target_radius_m", target_radius_m, 0.01, 0.3);
  requireInRange("ReachParams.min_distance_fraction", min_distance_fraction, 0.0, 1.0, true);
  requireInRange("ReachParams.max_distance_fraction", max_distance_fraction, min_distance_fraction, 1.0);
  requireInRange("ReachParams.hold_s", hold_s, 0.0, 10.0);
  requireInRange("ReachParams.time_limit_s", time_limit_s, hold_s, 600.0, true);
  requireInRange("ReachParams.min_plane_deg", min_plane_deg, -180.0, 180.0);
  requireInRange("ReachParams.max_plane_deg", max_plane_deg, min_plane_deg, 180.0);
  requireInRange("ReachParams.min_elevation_deg", min_elevation_deg, 0.0, 180.0);
  requireInRange("ReachParams.max_elevation_deg", max_elevation_deg, min_elevation_deg, 180.0);
  requireInRange("ReachParams.torso_clearance_m", torso_clearance_m, 0.0, 0.5);
  body.validate();
}

ReachParams reachParamsForLevel(int level) {
  checkLevel("reach level", level);
  ReachParams p;
  if (level == 2) {
    p.target_radius_m = 0.06;
    p.min_distance_fraction = 0.65;
    p.max_distance_fraction = 0.85;
    p.hold_s = 0.5;
    p.time_limit_s = 7.0;
  } else if (level == 3) {
    p.target_radius_m = 0.04;
    p.min_distance_fraction = 0.80;
    p.max_distance_fraction = 0.95;
    p.hold_s = 0.8;
    p.time_limit_s = 5.0;
    p.min_plane_deg = -30.0;
    p.max_plane_deg = 130.0;
    p.min_elevation_deg = 30.0;
    p.max_elevation_deg = 150.0;
  }
  return p;
}

std::vector<ReachTarget> placeReachTargets(const ReachParams& params, const ArmGeometry& geometry) {
  params.validate();
  geometry.validate();
  constexpr int kMaxDraws = 10000;
  const double reach_m = armReach_m(geometry);
  const double s = lateralSign(geometry.side);
  std::mt19937 rng(params.seed);
  std::uniform_real_distribution<double> plane(params.min_plane_deg * kRadPerDeg, params.max_plane_deg * kRadPerDeg);
  std::uniform_real_distribution<double> elevation(params.min_elevation_deg * kRadPerDeg,
                                                   params.max_elevation_deg * kRadPerDeg);
  std::uniform_real_distribution<double> distance(params.min_distance_fraction * reach_m,
                                                  params.max_distance_fraction * reach_m);
  std::vector<ReachTarget> targets;
  for (int i = 0; i < params.target_count; ++i) {
    bool placed = false;
    for (int draw = 0; draw < kMaxDraws && !placed; ++draw) {
      const double phi = plane(rng), beta = elevation(rng), d = distance(rng);
      const Eigen::Vector3d p =
          d * Eigen::Vector3d(s * std::sin(beta) * std::cos(phi), std::sin(beta) * std::sin(phi), -std::cos(beta));
      if (insideTorso(p, geometry.side, params.body, params.target_radius_m + params.torso_clearance_m)) continue;
      if (!targets.empty() && (p - targets.back().position_G_m).norm() < 0.15 * reach_m) continue;
      targets.push_back({p, params.target_radius_m});
      placed = true;
    }
    if (!placed) {
      throw std::runtime_error("reach: target " + std::to_string(i + 1) + " could not be placed in " +
                               std::to_string(kMaxDraws) + " draws: the direction and distance ranges lie inside the torso");
    }
  }
  return targets;
}

ReachExercise::ReachExercise(const ReachParams& params, const ArmGeometry& geometry)
    : params_(params), distance_m_(std::numeric_limits<double>::quiet_NaN()) {
  for (const ReachTarget& target : placeReachTargets(params, geometry)) {
    ReachTargetResult result;
    result.target = target;
    results_.push_back(result);
  }
}

std::optional<std::size_t> ReachExercise::activeTarget() const {
  if (!started_ || finished()) return std::nullopt;
  return active_;
}

namespace {
// Time stamps on a sample grid (t = i·dt) carry rounding: a hold of 0.3 s measured as
// 0.29999999999 must still count. 1 µs is far below any sample period.
constexpr double kTimeSlackS = 1e-6;
}  // namespace

void ReachExercise::update(const ExerciseInput& input) {
  distance_m_ = std::numeric_limits<double>::quiet_NaN();
  if (finished() || !std::isfinite(input.t_s)) return;
  const double t = input.t_s;
  if (!started_) {
    started_ = true;
    results_[0].shown_t_s = t;
  }
  ReachTargetResult& r = results_[active_];
  const auto next = [&] {
    r.ended_t_s = t;
    inside_since_t_s_.reset();
    if (++active_ < results_.size()) results_[active_].shown_t_s = t;
  };
  if (!input.wrist_G_m.allFinite()) {
    // A lost sample neither touches nor holds; the clock still runs out.
    inside_since_t_s_.reset();
    if (t - *r.shown_t_s >= params_.time_limit_s - kTimeSlackS) next();
    return;
  }
  distance_m_ = (input.wrist_G_m - r.target.position_G_m).norm();
  if (distance_m_ <= r.target.radius_m) {
    if (!inside_since_t_s_) inside_since_t_s_ = t;
    if (t - *inside_since_t_s_ >= params_.hold_s - kTimeSlackS) {
      r.entered_t_s = *inside_since_t_s_;
      r.touched_t_s = t;
      const double fraction = std::clamp(*r.reachTime_s() / params_.time_limit_s, 0.0, 1.0);
      r.points = static_cast<int>(
          std::lround(kReachTargetMinPoints + (kReachTargetMaxPoints - kReachTargetMinPoints) * (1.0 - fraction)));
      next();
      return;
    }
  } else {
    inside_since_t_s_.reset();
  }
  if (t - *r.shown_t_s >= params_.time_limit_s - kTimeSlackS) next();
}

int ReachExercise::score() const {
  int sum = 0;
  for (const auto& r : results_) sum += r.points;
  return sum;
}

int ReachExercise::touchedCount() const {
  int n = 0;
  for (const auto& r : results_) n += r.touched_t_s.has_value() ? 1 : 0;
  return n;
}

int ReachExercise::missedCount() const {
  int n = 0;
  for (const auto& r : results_) n += (r.ended_t_s && !r.touched_t_s) ? 1 : 0;
  return n;
}

}  // namespace armtracker::exercise
