#pragma once
// Range-of-motion exercise: clinical shoulder and elbow angles per sample from the ISB angles
// (kinematics/isb_angles.hpp: plane of elevation φ, elevation β, axial rotation γ; elbow θ),
// their session extremes beside normal ranges, and repetitions of one chosen movement.
//
// Clinical angles from (φ, β). Goniometry measures elevation within the plane the arm moves
// in; the ISB plane of elevation says which plane that is. Each sample's elevation β is given
// to the movement whose plane sector holds φ (sectors ±45° wide, left arms already mirrored
// into the right-arm convention by isbArmAngles):
//   flexion       φ ∈ [45°, 135°]      (forward, sagittal plane),   flexion_extension = +β
//   extension     φ ∈ [−135°, −45°]    (behind the body),           flexion_extension = −β
//   abduction     φ ∈ (−45°, 45°)      (lateral, frontal plane),    abduction_adduction = +β
//   adduction     |φ| > 135°           (across the body's midline), abduction_adduction = −β
// and the other signed angle is 0 for that sample (the arm is not in its plane). The plane of
// elevation is ill conditioned near the hanging arm and near overhead (both gimbal locks of
// ISB's Y–X–Y sequence: a millimetre of elbow motion swings φ by sin β⁻¹), so the sector is
// only re-chosen while sin β ≥ kRomSectorMinSinElevation (β ∈ [30°, 150°]); outside that band
// the previous sample's sector is kept (the T-pose's abduction before any), so an arm raised
// overhead in the frontal plane stays abduction. Below kRomMinElevationDeg (5°) both signed
// angles are 0. Elbow flexion is θ (ISB: flexion about Z_h).
//
// Normal adult ranges (issue 10; AAOS "Joint motion: method of measuring and recording",
// 1965): shoulder flexion 180°, extension 60°, abduction 180°, elbow flexion 150°; adduction
// in the frontal plane has no agreed normal value here (reported without one).
//
// Repetitions: hysteresis (rep_counter.hpp) on the chosen movement's angle, in degrees:
// a rep is reaching target_deg, then returning below return_deg.
#include <optional>

#include "armtracker/exercise/exercise_input.hpp"
#include "armtracker/exercise/rep_counter.hpp"
#include "armtracker/kinematics/isb_angles.hpp"

namespace armtracker::exercise {

inline constexpr double kRomMinElevationDeg = 5.0;
inline constexpr double kRomSectorMinSinElevation = 0.5;

enum class RomMovement { kShoulderFlexion, kShoulderAbduction, kElbowFlexion };
// "shoulder_flexion", "shoulder_abduction", "elbow_flexion"; parse throws
// std::invalid_argument naming the text and the valid names.
const char* romMovementName(RomMovement movement);
RomMovement parseRomMovement(const char* name);

// The movement plane a sample's elevation is given to (header).
enum class RomPlane { kFlexion, kExtension, kAbduction, kAdduction };

struct RomAngles {
  IsbArmAngles isb;                    // rad
  RomPlane plane = RomPlane::kAbduction;
  double flexion_extension_deg = 0.0;  // + flexion, − extension (header)
  double abduction_adduction_deg = 0.0;  // + abduction, − adduction
  double elbow_flexion_deg = 0.0;
};

// The clinical angles of one pose; side says which arm (isbArmAngles' mirroring). `previous`
// is the previous sample's result (its φ is isbArmAngles' plane hint, its plane the sector
// kept near the gimbal locks); a default RomAngles for the first sample.
RomAngles romAngles(const Eigen::Quaterniond& q_G_from_upperarm, double elbow_rad, ArmSide side,
                    const RomAngles& previous = RomAngles{});

struct RomParams {
  RomMovement movement = RomMovement::kShoulderFlexion;
  // A repetition reaches target_deg and returns below return_deg (< target_deg), degrees.
  // Defaults (level 1): 90 and 30.
  double target_deg = 90.0;
  double return_deg = 30.0;
  ArmSide side = ArmSide::kRight;
  void validate() const;
};

// Level 1/2/3 targets: 50 / 70 / 85 % of the movement's normal range, return at 30 %
// of it below the target (shoulder 90/126/153°, elbow 75/105/127.5°).
RomParams romParamsForLevel(RomMovement movement, int level, ArmSide side);

// The rom exercise's score: the counted movement's session maximum as a share of its normal
// range, in percent, capped at kRomMaxScore (the normal range reached or exceeded).
inline constexpr int kRomMaxScore = 100;

// Normal range of each signed angle's positive and negative side, deg (header).
inline constexpr double kNormalFlexionDeg = 180.0;
inline constexpr double kNormalExtensionDeg = 60.0;
inline constexpr double kNormalAbductionDeg = 180.0;
inline constexpr double kNormalElbowFlexionDeg = 150.0;

struct RomExtremes {
  // Session extremes over every finite sample, deg; all 0 before the first. The signed angles
  // are 0 outside their plane (header), so each maximum is ≥ 0.
  double flexion_max_deg = 0.0;
  double extension_max_deg = 0.0;  // the largest −flexion_extension
  double abduction_max_deg = 0.0;
  double adduction_max_deg = 0.0;  // the largest −abduction_adduction
  double elbow_flexion_max_deg = 0.0;
  double elbow_flexion_min_deg = 0.0;  // the least flexion (the most extended elbow)
  double elevation_max_deg = 0.0;
  int samples = 0;
};

class RomExercise {
 public:
  explicit RomExercise(const RomParams& params);  // validates
  void update(const ExerciseInput& input);
  // The angles of the last update (zero before the first).
  const RomAngles& angles() const { return angles_; }
  // The chosen movement's angle of the last update, deg (the rep counter's signal).
  double movementAngle_deg() const;
  const RomExtremes& extremes() const { return extremes_; }
  int repetitions() const { return counter_.count(); }
  const RomParams& params() const { return params_; }

 private:
  RomParams params_;
  RepCounter counter_;
  RomAngles angles_;
  RomExtremes extremes_;
};

}  // namespace armtracker::exercise
