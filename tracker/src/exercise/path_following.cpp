#include "armtracker/exercise/path_following.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/exercise/body_model.hpp"
#include "armtracker/filter/param_checks.hpp"

namespace armtracker::exercise {

namespace {

constexpr double kWindowFraction = 0.2;  // of the path's length, each side (header)

struct ShapeEntry {
  PathShape shape;
  const char* name;
};
constexpr ShapeEntry kShapes[] = {
    {PathShape::kCircle, "circle"}, {PathShape::kFigureEight, "figure_eight"}, {PathShape::kLine, "line"}};

// Nearest point of segment [a, b] to p, as the fraction along it.
double segmentFraction(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

void projectOnSegment(const ExercisePath& path, std::size_t i, const Eigen::Vector3d& p, PathProjection& best) {
  const std::size_t j = (i + 1) % path.points_G_m.size();
  const Eigen::Vector3d& a = path.points_G_m[i];
  const Eigen::Vector3d& b = path.points_G_m[j];
  const double f = segmentFraction(a, b, p);
  const Eigen::Vector3d q = a + f * (b - a);
  const double d = (p - q).norm();
  if (d >= best.deviation_m) return;
  const double arc_end = j == 0 ? path.length_m : path.arc_m[j];
  best.deviation_m = d;
  best.nearest_G_m = q;
  best.arc_m = path.arc_m[i] + f * (arc_end - path.arc_m[i]);
  if (path.closed && best.arc_m >= path.length_m) best.arc_m -= path.length_m;
}

PathProjection noProjection() {
  PathProjection p;
  p.deviation_m = std::numeric_limits<double>::infinity();
  return p;
}

}  // namespace

const char* pathShapeName(PathShape shape) {
  for (const auto& e : kShapes) {
    if (e.shape == shape) return e.name;
  }
  throw std::invalid_argument("PathShape = " + std::to_string(static_cast<int>(shape)) + ", not a shape");
}

PathShape parsePathShape(const char* name) {
  for (const auto& e : kShapes) {
    if (std::strcmp(e.name, name) == 0) return e.shape;
  }
  throw std::invalid_argument(std::string("path shape '") + name + "' is unknown, expected circle, figure_eight or line");
}

void PathParams::validate() const {
  pathShapeName(shape);
  requireInRange("PathParams.scale", scale, 0.3, 1.3);
  requireInRange("PathParams.tolerance_m", tolerance_m, 0.005, 0.3);
  requireInRange("PathParams.polyline_segments", polyline_segments, 16, 100000);
}

PathParams pathParamsForLevel(PathShape shape, int level) {
  checkLevel("path level", level);
  constexpr double kScale[] = {0.8, 1.0, 1.2};
  constexpr double kToleranceM[] = {0.06, 0.04, 0.025};
  PathParams p;
  p.shape = shape;
  p.scale = kScale[level - 1];
  p.tolerance_m = kToleranceM[level - 1];
  return p;
}

ExercisePath makeExercisePath(const PathParams& params, const ArmGeometry& geometry) {
  params.validate();
  geometry.validate();
  const double r = armReach_m(geometry);
  const double s = lateralSign(geometry.side);
  const double k = params.scale;
  ExercisePath path;
  path.closed = params.shape != PathShape::kLine;
  const int n = params.polyline_segments;
  const int vertices = path.closed ? n : n + 1;
  for (int i = 0; i < vertices; ++i) {
    const double u = 2.0 * kPi * i / n;
    Eigen::Vector3d p;
    switch (params.shape) {
      case PathShape::kCircle: {
        const double radius = 0.22 * r * k;
        p = Eigen::Vector3d(0.10 * s * r + s * radius * std::cos(u), 0.55 * r + radius * std::sin(u), -0.15 * r);
        break;
      }
      case PathShape::kFigureEight: {
        const double w = 0.25 * r * k, h = 0.15 * r * k;
        p = Eigen::Vector3d(0.05 * s * r + s * w * std::cos(u), 0.60 * r, -0.05 * r + h * std::sin(2.0 * u));
        break;
      }
      case PathShape::kLine: {
        const Eigen::Vector3d a(0.15 * s * r, 0.30 * r, -0.40 * r), b(0.15 * s * r, 0.65 * r, 0.05 * r);
        p = a + k * (b - a) * (static_cast<double>(i) / n);
        break;
      }
    }
    path.points_G_m.push_back(p);
  }
  path.arc_m.push_back(0.0);
  for (std::size_t i = 1; i < path.points_G_m.size(); ++i) {
    path.arc_m.push_back(path.arc_m.back() + (path.points_G_m[i] - path.points_G_m[i - 1]).norm());
  }
  path.length_m = path.arc_m.back() + (path.closed ? (path.points_G_m.front() - path.points_G_m.back()).norm() : 0.0);
  return path;
}

PathProjection nearestOnPath(const ExercisePath& path, const Eigen::Vector3d& p_G_m) {
  PathProjection best = noProjection();
  for (std::size_t i = 0; i < path.segmentCount(); ++i) projectOnSegment(path, i, p_G_m, best);
  return best;
}

PathProjection nearestOnPathWithin(const ExercisePath& path, const Eigen::Vector3d& p_G_m, double centre_arc_m,
                                   double half_window_m) {
  PathProjection best = noProjection();
  const double length = path.length_m;
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const double a0 = path.arc_m[i];
    const double a1 = i + 1 < path.arc_m.size() ? path.arc_m[i + 1] : length;
    // Distance in arc from the centre to the segment's arc interval (wrapped when closed).
    double gap;
    if (path.closed) {
      const double mid = std::remainder(0.5 * (a0 + a1) - centre_arc_m, length);
      gap = std::max(0.0, std::abs(mid) - 0.5 * (a1 - a0));
    } else {
      gap = centre_arc_m < a0 ? a0 - centre_arc_m : (centre_arc_m > a1 ? centre_arc_m - a1 : 0.0);
    }
    if (gap <= half_window_m) projectOnSegment(path, i, p_G_m, best);
  }
  return best;
}

double PathStats::rmsDeviation_m() const { return samples > 0 ? std::sqrt(sum_sq_deviation_m2 / samples) : 0.0; }

PathExercise::PathExercise(const PathParams& params, const ArmGeometry& geometry)
    : params_(params), path_(makeExercisePath(params, geometry)), out_and_back_(RepCounterParams{0.9, 0.1}) {}

void PathExercise::update(const ExerciseInput& input) {
  if (!input.wrist_G_m.allFinite()) return;  // a lost sample
  const PathProjection global = nearestOnPath(path_, input.wrist_G_m);
  PathProjection chosen = global;
  if (last_) {
    const PathProjection local =
        nearestOnPathWithin(path_, input.wrist_G_m, last_->arc_m, kWindowFraction * path_.length_m);
    // Otherwise a jump: the global point, and no progress added.
    if (local.deviation_m <= global.deviation_m + 2.0 * params_.tolerance_m) {
      chosen = local;
      if (path_.closed) unwrapped_m_ += std::remainder(chosen.arc_m - last_->arc_m, path_.length_m);
    }
  }
  last_ = chosen;
  // Deviation is the global nearest distance (the definition), whichever branch progress uses.
  ++stats_.samples;
  stats_.sum_sq_deviation_m2 += global.deviation_m * global.deviation_m;
  stats_.max_deviation_m = std::max(stats_.max_deviation_m, global.deviation_m);
  if (global.deviation_m <= params_.tolerance_m) ++stats_.within_tolerance;
  if (!path_.closed) out_and_back_.update(progress());
}

double PathExercise::progress() const {
  if (path_.length_m <= 0.0) return 0.0;
  if (!path_.closed) return last_ ? last_->arc_m / path_.length_m : 0.0;
  return unwrapped_m_ / path_.length_m;
}

int PathExercise::repetitions() const {
  if (!path_.closed) return out_and_back_.count();
  return static_cast<int>(std::floor(std::abs(progress())));
}

int PathExercise::score() const { return static_cast<int>(std::lround(kPathMaxScore * stats_.withinFraction())); }

}  // namespace armtracker::exercise
