#include "armtracker/exercise/session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "armtracker/conventions.hpp"

namespace armtracker::exercise {

namespace {

RomParams romParamsFor(const ExerciseConfig& config) {
  config.validate();
  return romParamsForLevel(config.movement, config.level, config.geometry.side);
}

double movementNormal_deg(RomMovement movement) {
  switch (movement) {
    case RomMovement::kShoulderFlexion: return kNormalFlexionDeg;
    case RomMovement::kShoulderAbduction: return kNormalAbductionDeg;
    case RomMovement::kElbowFlexion: return kNormalElbowFlexionDeg;
  }
  return kNormalFlexionDeg;
}

double movementMax_deg(RomMovement movement, const RomExtremes& e) {
  switch (movement) {
    case RomMovement::kShoulderFlexion: return e.flexion_max_deg;
    case RomMovement::kShoulderAbduction: return e.abduction_max_deg;
    case RomMovement::kElbowFlexion: return e.elbow_flexion_max_deg;
  }
  return 0.0;
}

// Overlay colours (linear RGB): the active target (green: "reach the green target"), the
// same target with the wrist inside it (lighter), a touched one (faint), the guide line, the
// path, the nearest point.
const Eigen::Vector4f kActiveRgba(0.05f, 0.85f, 0.12f, 0.85f);
const Eigen::Vector4f kInsideRgba(0.6f, 1.0f, 0.6f, 0.95f);
const Eigen::Vector4f kTouchedRgba(0.3f, 0.5f, 0.3f, 0.35f);
const Eigen::Vector4f kGuideRgba(0.1f, 0.9f, 0.2f, 1.0f);
const Eigen::Vector4f kPathRgba(0.3f, 0.6f, 1.0f, 0.8f);
const Eigen::Vector4f kOffPathRgba(1.0f, 0.25f, 0.2f, 0.9f);

}  // namespace

const char* exerciseKindName(ExerciseKind kind) {
  switch (kind) {
    case ExerciseKind::kReach: return "reach";
    case ExerciseKind::kRangeOfMotion: return "rom";
    case ExerciseKind::kPathFollowing: return "path";
  }
  throw std::invalid_argument("ExerciseKind = " + std::to_string(static_cast<int>(kind)) + ", not an exercise");
}

ExerciseKind parseExerciseKind(const std::string& name) {
  if (name == "reach") return ExerciseKind::kReach;
  if (name == "rom") return ExerciseKind::kRangeOfMotion;
  if (name == "path") return ExerciseKind::kPathFollowing;
  throw std::invalid_argument("exercise '" + name + "' is unknown, expected reach, rom or path");
}

void ExerciseConfig::validate() const {
  exerciseKindName(kind);
  checkLevel("ExerciseConfig.level", level);
  romMovementName(movement);
  pathShapeName(shape);
  geometry.validate();
}

ExerciseSession::ExerciseSession(const ExerciseConfig& config) : config_(config), rom_(romParamsFor(config)) {
  if (config.kind == ExerciseKind::kReach) {
    ReachParams p = reachParamsForLevel(config.level);
    p.seed = config.seed;
    reach_.emplace(p, config.geometry);
  } else if (config.kind == ExerciseKind::kPathFollowing) {
    path_.emplace(pathParamsForLevel(config.shape, config.level), config.geometry);
  }
}

void ExerciseSession::update(const ExerciseInput& input) {
  if (!std::isfinite(input.t_s)) return;
  rom_.update(input);
  if (reach_) reach_->update(input);
  if (path_) path_->update(input);
  ExerciseSampleRecord r;
  r.t_s = input.t_s;
  const RomAngles& a = rom_.angles();
  r.plane_of_elevation_deg = a.isb.plane_of_elevation_rad * kDegPerRad;
  r.elevation_deg = a.isb.elevation_rad * kDegPerRad;
  r.axial_rotation_deg = a.isb.axial_rotation_rad * kDegPerRad;
  r.elbow_flexion_deg = a.elbow_flexion_deg;
  r.flexion_extension_deg = a.flexion_extension_deg;
  r.abduction_adduction_deg = a.abduction_adduction_deg;
  r.wrist_G_m = input.wrist_G_m;
  r.deviation_m = std::numeric_limits<double>::quiet_NaN();
  if (reach_) r.deviation_m = reach_->distanceToTarget_m();
  if (path_ && path_->last()) r.deviation_m = path_->last()->deviation_m;
  r.repetitions = repetitions();
  r.score = score();
  samples_.push_back(r);
}

bool ExerciseSession::finished() const { return reach_ && reach_->finished(); }

int ExerciseSession::repetitions() const {
  if (reach_) return reach_->touchedCount();
  if (path_) return path_->repetitions();
  return rom_.repetitions();
}

// reach: the targets' points; path: % of samples within tolerance; rom: the counted
// movement's session maximum as % of its normal range (at most kRomMaxScore).
int ExerciseSession::score() const {
  if (reach_) return reach_->score();
  if (path_) return path_->score();
  const double fraction = movementMax_deg(config_.movement, rom_.extremes()) / movementNormal_deg(config_.movement);
  return static_cast<int>(std::lround(kRomMaxScore * std::clamp(fraction, 0.0, 1.0)));
}

int ExerciseSession::scoreMax() const {
  if (reach_) return reach_->maxScore();
  if (path_) return kPathMaxScore;
  return kRomMaxScore;
}

ExerciseSummary ExerciseSession::summary() const {
  ExerciseSummary s;
  s.config = config_;
  s.samples = static_cast<int>(samples_.size());
  if (!samples_.empty()) {
    s.start_t_s = samples_.front().t_s;
    s.duration_s = samples_.back().t_s - samples_.front().t_s;
  }
  s.repetitions = repetitions();
  s.score = score();
  s.score_max = scoreMax();
  s.rom = rom_.extremes();
  if (reach_) {
    s.targets = reach_->results();
    s.time_limit_s = reach_->params().time_limit_s;
  }
  if (path_) {
    s.path = path_->path();
    s.path_stats = path_->stats();
    s.tolerance_m = path_->params().tolerance_m;
  }
  return s;
}

ExerciseOverlay ExerciseSession::overlay() const {
  ExerciseOverlay o;
  if (reach_) {
    const auto& results = reach_->results();
    for (const ReachTargetResult& r : results) {
      if (r.touched_t_s) o.markers.push_back({r.target.position_G_m, 0.5 * r.target.radius_m, kTouchedRgba});
    }
    if (const auto active = reach_->activeTarget()) {
      const ReachTarget& t = results[*active].target;
      const bool inside = reach_->distanceToTarget_m() <= t.radius_m;
      o.markers.push_back({t.position_G_m, t.radius_m, inside ? kInsideRgba : kActiveRgba});
      if (!samples_.empty() && !inside) {
        o.guide_G_m = {samples_.back().wrist_G_m, t.position_G_m};
        o.guide_rgba = kGuideRgba;
      }
    } else if (!reach_->finished() && !results.empty()) {
      o.markers.push_back({results.front().target.position_G_m, results.front().target.radius_m, kActiveRgba});
    }
  }
  if (path_) {
    o.path_G_m = path_->path().points_G_m;
    o.path_closed = path_->path().closed;
    o.path_rgba = kPathRgba;
    if (const auto& last = path_->last()) {
      const bool on_path = last->deviation_m <= path_->params().tolerance_m;
      o.markers.push_back({last->nearest_G_m, 0.015, on_path ? kInsideRgba : kOffPathRgba});
    }
  }
  return o;
}

ExerciseProgress ExerciseSession::progress() const {
  ExerciseProgress p;
  if (!samples_.empty()) {
    p.t_s = samples_.back().t_s;
    p.start_t_s = samples_.front().t_s;
  }
  p.score = score();
  p.repetitions = repetitions();
  p.finished = finished();
  if (reach_) {
    const auto& results = reach_->results();
    p.target_count = static_cast<int>(results.size());
    p.max_score = 100 * p.target_count;
    p.touched = reach_->touchedCount();
    p.missed = reach_->missedCount();
    p.target_time_limit_s = reach_->params().time_limit_s;
    if (const auto active = reach_->activeTarget()) {
      p.active_target = static_cast<int>(*active);
      const ReachTargetResult& r = results[*active];
      if (r.shown_t_s) p.target_remaining_s = std::max(0.0, p.target_time_limit_s - (p.t_s - *r.shown_t_s));
      p.inside_target = reach_->distanceToTarget_m() <= r.target.radius_m;
    }
    for (const ReachTargetResult& r : results) {
      if (r.touched_t_s && (!p.last_touch_t_s || *r.touched_t_s >= *p.last_touch_t_s)) {
        p.last_touch_t_s = r.touched_t_s;
        p.last_touch_points = r.points;
        p.last_touch_G_m = r.target.position_G_m;
      }
    }
  }
  if (path_ && path_->last()) p.on_path = path_->last()->deviation_m <= path_->params().tolerance_m;
  return p;
}

std::vector<RomGauge> ExerciseSession::gauges() const {
  const RomAngles& a = rom_.angles();
  const RomExtremes& e = rom_.extremes();
  return {
      {"shoulder flexion", std::max(0.0, a.flexion_extension_deg), e.flexion_max_deg, kNormalFlexionDeg},
      {"shoulder extension", std::max(0.0, -a.flexion_extension_deg), e.extension_max_deg, kNormalExtensionDeg},
      {"shoulder abduction", std::max(0.0, a.abduction_adduction_deg), e.abduction_max_deg, kNormalAbductionDeg},
      {"shoulder adduction", std::max(0.0, -a.abduction_adduction_deg), e.adduction_max_deg, std::nullopt},
      {"elbow flexion", a.elbow_flexion_deg, e.elbow_flexion_max_deg, kNormalElbowFlexionDeg},
  };
}

}  // namespace armtracker::exercise
