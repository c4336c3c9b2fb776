#pragma once
// One exercise session: the chosen exercise (reach, range of motion or path following) fed
// per sample, every sample's angles and scores logged for the report, the session summary,
// and the scene overlay the viewer draws (targets as spheres, the path as a line), all in
// the paper's frame G. The viewer calls update() with each new pipeline state, overlay()
// once per frame and summary() at the end; `armtracker exercise` does the same over a
// tracked recording. The ISB / clinical angles (range_of_motion.hpp) are computed for every
// exercise, so each report can plot them.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/exercise/exercise_input.hpp"
#include "armtracker/exercise/path_following.hpp"
#include "armtracker/exercise/range_of_motion.hpp"
#include "armtracker/exercise/reach.hpp"

namespace armtracker::exercise {

enum class ExerciseKind { kReach, kRangeOfMotion, kPathFollowing };
// "reach", "rom", "path"; parse throws std::invalid_argument naming the text.
const char* exerciseKindName(ExerciseKind kind);
ExerciseKind parseExerciseKind(const std::string& name);

struct ExerciseConfig {
  ExerciseKind kind = ExerciseKind::kReach;
  int level = 1;                                            // 1..3 (each exercise's *ForLevel)
  unsigned seed = 1;                                        // reach: target placement
  RomMovement movement = RomMovement::kShoulderFlexion;     // rom: the counted movement
  PathShape shape = PathShape::kCircle;                     // path
  ArmGeometry geometry{};                                   // l_u, l_f, side
  void validate() const;
};

// One logged sample. Angles in degrees (files and plots), positions in m, in G.
struct ExerciseSampleRecord {
  double t_s = 0.0;
  double plane_of_elevation_deg = 0.0;
  double elevation_deg = 0.0;
  double axial_rotation_deg = 0.0;
  double elbow_flexion_deg = 0.0;
  double flexion_extension_deg = 0.0;
  double abduction_adduction_deg = 0.0;
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();
  // path: wrist to the path (deviation); reach: wrist to the active target's centre; rom:
  // NaN. m.
  double deviation_m = 0.0;
  int repetitions = 0;
  int score = 0;
};

struct ExerciseSummary {
  ExerciseConfig config;
  int samples = 0;
  double start_t_s = 0.0;
  double duration_s = 0.0;
  int repetitions = 0;
  int score = 0;
  // The most `score` can be: reach kReachTargetMaxPoints per target, path kPathMaxScore,
  // rom kRomMaxScore (reach.hpp, path_following.hpp, range_of_motion.hpp).
  int score_max = 0;
  RomExtremes rom;                              // every exercise
  std::vector<ReachTargetResult> targets;       // reach
  double time_limit_s = 0.0;                    // reach: a target's time limit
  std::optional<ExercisePath> path;             // path
  PathStats path_stats;                         // path
  double tolerance_m = 0.0;                     // path
};

struct OverlayMarker {
  Eigen::Vector3d position_G_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  Eigen::Vector4f rgba = Eigen::Vector4f::Ones();  // linear RGB + opacity
};

struct ExerciseOverlay {
  std::vector<OverlayMarker> markers;
  std::vector<Eigen::Vector3d> path_G_m;  // empty unless path following
  bool path_closed = false;
  Eigen::Vector4f path_rgba = Eigen::Vector4f::Ones();
  // Reach: a guide from the wrist to the active target's centre (two points), so the patient
  // sees which way to go; empty without an active target or before the first sample.
  std::vector<Eigen::Vector3d> guide_G_m;
  Eigen::Vector4f guide_rgba = Eigen::Vector4f::Ones();
};

// How long a viewer confirms a touched target (the patient view's ring and "Well done!"), s.
inline constexpr double kTouchConfirmationS = 1.0;

// Where a session stands, for the patient-facing view (engine/ui patient_view.hpp): the
// score against its maximum, the newest sample's time and, for reach, the active target, its
// time left and the latest touch (the confirmation is shown for a while after it). Times are
// sample times (s); NaN before the first sample.
struct ExerciseProgress {
  double t_s = std::numeric_limits<double>::quiet_NaN();        // newest sample
  double start_t_s = std::numeric_limits<double>::quiet_NaN();  // first sample
  int score = 0;
  // reach: 100 per target; rom: 100 (% of the movement's normal range); path: 100 (% of the
  // samples within tolerance).
  int max_score = 100;
  int repetitions = 0;
  bool finished = false;  // reach: every target touched or missed
  // reach
  int target_count = 0, touched = 0, missed = 0;
  std::optional<int> active_target;  // index of the target shown now
  double target_time_limit_s = 0.0;
  double target_remaining_s = std::numeric_limits<double>::quiet_NaN();  // active target's time left
  bool inside_target = false;          // the wrist is inside the active target
  std::optional<double> last_touch_t_s;  // when the latest target was touched
  int last_touch_points = 0;
  Eigen::Vector3d last_touch_G_m = Eigen::Vector3d::Zero();
  // path: the wrist within tolerance of the path at the newest sample
  bool on_path = false;
};

// One live gauge of the range-of-motion panel: the angle now, the session's extreme, and the
// normal range beside it (range_of_motion.hpp), degrees.
struct RomGauge {
  const char* name = "";             // "shoulder flexion", ...
  double current_deg = 0.0;
  double session_max_deg = 0.0;
  std::optional<double> normal_deg;  // empty where no normal value is agreed (adduction)
};

class ExerciseSession {
 public:
  explicit ExerciseSession(const ExerciseConfig& config);  // validates (std::invalid_argument)
  void update(const ExerciseInput& input);
  // Reach: every target has been touched or missed. Others never finish on their own.
  bool finished() const;
  const std::vector<ExerciseSampleRecord>& samples() const { return samples_; }
  ExerciseSummary summary() const;
  ExerciseOverlay overlay() const;
  // Flexion, extension, abduction, adduction, elbow flexion: for every exercise (a panel reads
  // them per frame; all 0 before the first sample).
  std::vector<RomGauge> gauges() const;
  ExerciseProgress progress() const;
  const ExerciseConfig& config() const { return config_; }
  // The reach and path exercises inside (empty for the other kinds): the targets and their
  // state, the path; what a simulated patient paces itself by (sim/patient.hpp).
  const std::optional<ReachExercise>& reach() const { return reach_; }
  const std::optional<PathExercise>& path() const { return path_; }

 private:
  ExerciseConfig config_;
  RomExercise rom_;
  std::optional<ReachExercise> reach_;
  std::optional<PathExercise> path_;
  std::vector<ExerciseSampleRecord> samples_;
  int repetitions() const;
  int score() const;
  int scoreMax() const;
};

}  // namespace armtracker::exercise
