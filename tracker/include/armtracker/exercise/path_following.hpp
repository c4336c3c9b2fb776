#pragma once
// Path-following exercise: the wrist traces a 3-D path placed in front of the body, scaled
// to the arm's reach R = l_u + l_f. Frame G with the shoulder at the origin (body_model.hpp);
// s = lateralSign(side) mirrors every shape for the left arm. u ∈ [0, 2π) runs along it.
//   circle        horizontal, centre (0.10 s R, 0.55 R, −0.15 R), radius 0.22 R·scale:
//                 c + (s r cos u, r sin u, 0); closed.
//   figure_eight  in a frontal plane, centre (0.05 s R, 0.60 R, −0.05 R), half-width
//                 w = 0.25 R·scale, half-height h = 0.15 R·scale: c + (s w cos u, 0, h sin 2u);
//                 closed, starts at the lateral tip and crosses itself at c (u = π/2, 3π/2).
//   line          from A = (0.15 s R, 0.30 R, −0.40 R) toward B = (0.15 s R, 0.65 R, 0.05 R):
//                 A + scale·(B − A)·u/2π; open.
// Every point lies within 0.9 R of the shoulder for scale ≤ 1.3 and outside the default torso.
//
// The path is a polyline of `polyline_segments` segments. Deviation = distance from the wrist
// to the nearest point of the polyline (exact point-to-segment distance; the polyline's own
// error is the chord's sagitta, below 1e-5 m for the defaults). Progress is the arc length
// at the nearest point found within ±0.2 of the path's length around the previous one (so
// at the figure-eight's crossing the wrist stays on its own branch); the first sample, and a
// sample whose windowed deviation exceeds the global one by more than 2·tolerance (the wrist
// left for another part of the path), take the global nearest point, and such a jump adds no
// progress. A first sample right at the figure-eight's crossing is ambiguous (both branches
// are nearest): it may take the other branch, and the jump back then costs the progress made
// until it; the shapes start away from the crossing for that reason.
//
// Repetitions: closed paths count laps, floor(|arc travelled since the first sample| /
// length), in either direction: noise moves the progress back and forth by a little and can
// never add a lap, only a full further traversal can. Open paths count out-and-back by hysteresis (rep_counter.hpp) on the fraction
// travelled: reach 0.9, return below 0.1.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "armtracker/exercise/exercise_input.hpp"
#include "armtracker/exercise/rep_counter.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker::exercise {

enum class PathShape { kCircle, kFigureEight, kLine };
// "circle", "figure_eight", "line"; parse throws std::invalid_argument naming the text.
const char* pathShapeName(PathShape shape);
PathShape parsePathShape(const char* name);

inline constexpr int kPathMaxScore = 100;

struct PathParams {
  PathShape shape = PathShape::kCircle;
  // Size relative to the header's shapes. Default 1, range [0.3, 1.3].
  double scale = 1.0;
  // Deviation still counted as on the path, m. Default 0.05, range [0.005, 0.3].
  double tolerance_m = 0.05;
  // Polyline resolution. Default 512, range [16, 100000].
  int polyline_segments = 512;
  void validate() const;
};

// Level 1: scale 0.8, tolerance 0.06 m; 2: 1.0, 0.04 m; 3: 1.2, 0.025 m.
PathParams pathParamsForLevel(PathShape shape, int level);

struct ExercisePath {
  std::vector<Eigen::Vector3d> points_G_m;  // polyline vertices; a closed path does not repeat the first
  std::vector<double> arc_m;                // arc length at each vertex (arc_m[0] = 0)
  bool closed = false;
  double length_m = 0.0;
  std::size_t segmentCount() const { return closed ? points_G_m.size() : points_G_m.size() - 1; }
};

// Validates params and geometry (std::invalid_argument).
ExercisePath makeExercisePath(const PathParams& params, const ArmGeometry& geometry);

struct PathProjection {
  double deviation_m = 0.0;
  double arc_m = 0.0;  // arc length of the nearest point, [0, length)
  Eigen::Vector3d nearest_G_m = Eigen::Vector3d::Zero();
};

// The nearest polyline point to p over the whole path, or over the segments that overlap
// arc ∈ [centre − half_window, centre + half_window] (wrapped on a closed path).
PathProjection nearestOnPath(const ExercisePath& path, const Eigen::Vector3d& p_G_m);
PathProjection nearestOnPathWithin(const ExercisePath& path, const Eigen::Vector3d& p_G_m, double centre_arc_m,
                                   double half_window_m);

struct PathStats {
  int samples = 0;
  double sum_sq_deviation_m2 = 0.0;
  double max_deviation_m = 0.0;
  int within_tolerance = 0;
  double rmsDeviation_m() const;
  double withinFraction() const { return samples > 0 ? static_cast<double>(within_tolerance) / samples : 0.0; }
};

class PathExercise {
 public:
  PathExercise(const PathParams& params, const ArmGeometry& geometry);
  void update(const ExerciseInput& input);
  const ExercisePath& path() const { return path_; }
  // Last update's projection; empty before the first finite sample.
  const std::optional<PathProjection>& last() const { return last_; }
  // Progress in path lengths. Closed: signed arc travelled since the first sample (+ in the
  // direction of increasing u), in laps. Open: the fraction of the line at the nearest point.
  double progress() const;
  int repetitions() const;
  const PathStats& stats() const { return stats_; }
  // round(kPathMaxScore · fraction of samples within tolerance): kPathMaxScore when every
  // sample is within tolerance.
  int score() const;
  const PathParams& params() const { return params_; }

 private:
  PathParams params_;
  ExercisePath path_;
  std::optional<PathProjection> last_;
  double unwrapped_m_ = 0.0;  // closed paths: signed arc travelled since the first sample
  RepCounter out_and_back_;
  PathStats stats_;
};

}  // namespace armtracker::exercise
