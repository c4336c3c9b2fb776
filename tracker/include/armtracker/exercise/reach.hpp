#pragma once
// Reach exercise (paper, Sections IV–V: interactive post-stroke rehabilitation): targets
// appear one at a time inside the wrist's reachable workspace; a target is touched when the
// wrist stays within its radius for the hold time; a target not touched within the time
// limit is missed and the next one appears.
//
// Target placement (seeded, std::mt19937). Each target lies at distance d from the shoulder,
// d uniform in [min_distance_fraction, max_distance_fraction]·(l_u + l_f), in the direction
// (s·sin β cos φ, sin β sin φ, −cos β) of G (s = lateralSign: the ISB plane of elevation φ
// and elevation β, mirrored for the left arm), φ and β uniform in their ranges; a draw is
// rejected when the target sphere comes within torso_clearance_m of the torso
// (body_model.hpp) or lies within 0.15·reach of the previous target (so consecutive targets
// ask for a movement).
//
// Scoring. Reach time = time from a target's appearance to the wrist's entry into it that
// began the successful hold. A touched target scores round(50 + 50·(1 − reach_time /
// time_limit)) ∈ [kReachTargetMinPoints, kReachTargetMaxPoints] = [50, 100] points, a missed
// one 0, so a session's score is at most kReachTargetMaxPoints per target (a reach time under
// 1 % of the time limit rounds to it). Each touched target is one repetition.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "armtracker/exercise/body_model.hpp"
#include "armtracker/exercise/exercise_input.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker::exercise {

inline constexpr int kReachTargetMinPoints = 50;
inline constexpr int kReachTargetMaxPoints = 100;

struct ReachParams {
  // Targets in the session. Default 8, range [1, 100].
  int target_count = 8;
  // Radius of a target sphere, m. Default 0.08, range [0.01, 0.3].
  double target_radius_m = 0.08;
  // Target distance from the shoulder as a fraction of l_u + l_f. Defaults 0.50 .. 0.70,
  // range 0 < min ≤ max ≤ 1.
  double min_distance_fraction = 0.50;
  double max_distance_fraction = 0.70;
  // Time the wrist must stay inside a target, s. Default 0.3, range [0, 10].
  double hold_s = 0.3;
  // Time a target stays up before it counts as missed, s. Default 10, range (hold_s, 600].
  double time_limit_s = 10.0;
  // Direction range: plane of elevation (0 = lateral, 90 = forward) and elevation (0 = down,
  // 90 = horizontal, 180 = up), degrees. Defaults [−20, 110] and [40, 120].
  double min_plane_deg = -20.0;
  double max_plane_deg = 110.0;
  double min_elevation_deg = 40.0;
  double max_elevation_deg = 120.0;
  // Gap between a target sphere and the torso, m. Default 0.05, range [0, 0.5].
  double torso_clearance_m = 0.05;
  unsigned seed = 1;
  BodyModel body{};
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

// Level 1: 0.08 m targets at 50–70 % of the reach, hold 0.3 s, 10 s each; level 2: 0.06 m,
// 65–85 %, 0.5 s, 7 s; level 3: 0.04 m, 80–95 %, 0.8 s, 5 s and a wider direction range.
ReachParams reachParamsForLevel(int level);

struct ReachTarget {
  Eigen::Vector3d position_G_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

// The session's targets for that arm. Throws std::invalid_argument for bad params or
// geometry, std::runtime_error if a target cannot be placed in 10000 draws (a workspace
// that the torso fills).
std::vector<ReachTarget> placeReachTargets(const ReachParams& params, const ArmGeometry& geometry);

struct ReachTargetResult {
  ReachTarget target;
  std::optional<double> shown_t_s;       // when it appeared; empty = not shown yet
  std::optional<double> entered_t_s;     // entry that began the successful hold
  std::optional<double> touched_t_s;     // hold completed; empty = missed
  std::optional<double> ended_t_s;       // touched or timed out; empty while active
  int points = 0;
  std::optional<double> reachTime_s() const {
    return entered_t_s && shown_t_s ? std::optional<double>(*entered_t_s - *shown_t_s) : std::nullopt;
  }
};

class ReachExercise {
 public:
  // Validates params and geometry, places the targets (placeReachTargets' errors).
  ReachExercise(const ReachParams& params, const ArmGeometry& geometry);
  void update(const ExerciseInput& input);

  bool finished() const { return active_ >= results_.size(); }
  // Index of the target now shown; empty before the first update and after the last target.
  std::optional<std::size_t> activeTarget() const;
  // Wrist to the active target's centre at the last update, m; NaN when none is active.
  double distanceToTarget_m() const { return distance_m_; }
  // Every target: those already shown carry their times.
  const std::vector<ReachTargetResult>& results() const { return results_; }
  int score() const;
  // kReachTargetMaxPoints per target (header).
  int maxScore() const { return kReachTargetMaxPoints * static_cast<int>(results_.size()); }
  int touchedCount() const;
  int missedCount() const;
  const ReachParams& params() const { return params_; }

 private:
  ReachParams params_;
  std::vector<ReachTargetResult> results_;
  std::size_t active_ = 0;
  bool started_ = false;
  std::optional<double> inside_since_t_s_;
  double distance_m_;
};

}  // namespace armtracker::exercise
