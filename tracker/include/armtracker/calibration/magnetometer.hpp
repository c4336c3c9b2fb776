#pragma once
// Hard- and soft-iron magnetometer calibration from raw readings taken while the arm moves
// through many orientations.
//
// Model: raw = S · field + h + noise, where the Earth's field has constant norm, h is the
// hard iron (a field fixed to the sensor: magnetised parts, currents) and S the soft iron
// (induced fields, sensitivity and cross-axis errors). The readings then lie on the ellipsoid
// (raw − h)ᵀ M (raw − h) = 1. A constrained least-squares ellipsoid fit (Li & Griffiths,
// "Least squares ellipsoid specific fitting", GMP 2004, with k = 4) gives h = the centre and
// M; the correction W = r · M^½ (symmetric positive definite) maps the ellipsoid onto a
// sphere of radius r, the geometric mean of the semi-axes (det W = 1, so the output stays in
// the raw unit, µT). A rotation of the field is not observable from norms alone: W is the
// symmetric choice, so a symmetric S is recovered as S⁻¹ up to a scale.
#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace armtracker::calibration {

struct MagCalibrationParams {
  // Fewest usable readings. The quadric has 10 coefficients; default 20 leaves a margin so
  // noise does not fit exactly. Range [10, ∞).
  std::size_t min_samples = 20;
  // Fewest of sphereCoverageFraction()'s 48 equal-area sectors that the calibrated directions
  // must reach, as a fraction. One hemisphere gives 0.5 and leaves the centre poorly
  // determined along its axis; default 0.6. Range (0, 1].
  double min_coverage_fraction = 0.6;
  // Largest RMS of (|calibrated| − field norm) relative to the field norm. Sensor noise is
  // ~1 % of the Earth's field; a field that changed during the recording (iron moved nearby,
  // a disturbance) leaves much more. Default 0.05. Range (0, 1].
  double max_relative_rms_residual = 0.05;
  // Largest ratio of the fitted ellipsoid's longest to shortest semi-axis. Real soft iron
  // distorts by tens of percent; a much more elongated fit means the readings did not
  // constrain a direction (near-planar motion). Default 3. Range [1, ∞).
  double max_axis_ratio = 3.0;
  // Readings with a non-finite component or a component at or beyond this, µT, are rejected
  // (the magnetometer's saturation). Default 2000 µT, as SensorLimits. Range (0, ∞).
  double mag_saturation_ut = 2000.0;
};

// calibrated_ut = soft_iron_correction · (raw_ut − hard_iron_ut).
struct MagCalibration {
  Eigen::Vector3d hard_iron_ut = Eigen::Vector3d::Zero();
  // W: symmetric positive definite, det W = 1; identity = no soft iron.
  Eigen::Matrix3d soft_iron_correction = Eigen::Matrix3d::Identity();
  // |calibrated| at the fit, µT: the geometric mean of the fitted semi-axes.
  double field_norm_ut = 0.0;
};

enum class MagCalibrationStatus {
  kOk,
  kInvalidParams,   // a MagCalibrationParams field is outside its range
  kTooFewSamples,   // fewer than min_samples usable readings
  kNotEllipsoid,    // the readings are degenerate (e.g. planar) or the fit is not a real
                    // ellipsoid, or one more elongated than max_axis_ratio
  kPoorCoverage,    // the readings cover too few directions: "turn the arm more ways"
  kPoorFit,         // the residual is too large: the field changed during the recording
};

struct MagCalibrationResult {
  MagCalibrationStatus status = MagCalibrationStatus::kTooFewSamples;
  // The fitted calibration, filled whenever a fit exists (kOk, kPoorCoverage, kPoorFit, and
  // kNotEllipsoid from the axis-ratio check) for diagnostics; trustworthy only with kOk.
  MagCalibration calibration = {};
  double rms_residual_ut = 0.0;      // RMS of |calibrated| − field_norm_ut over used readings
  double coverage_fraction = 0.0;    // sphereCoverageFraction() of the calibrated readings
  double axis_ratio = 0.0;           // longest / shortest fitted semi-axis (≥ 1)
  std::size_t used_samples = 0;
  std::size_t rejected_samples = 0;  // non-finite or saturated readings
};

MagCalibrationResult calibrateMagnetometer(std::span<const Eigen::Vector3d> mag_raw_ut,
                                           const MagCalibrationParams& params = {});

Eigen::Vector3d applyMagCalibration(const MagCalibration& calibration, const Eigen::Vector3d& mag_raw_ut);

// Fraction, in [0, 1], of 48 equal-area sectors of the sphere hit by the directions of
// `vectors` (zero vectors are skipped): 6 bands of equal height in z (equal area by
// Archimedes' hat-box theorem) × 8 sectors of azimuth. 0 for no vectors.
double sphereCoverageFraction(std::span<const Eigen::Vector3d> vectors);

}  // namespace armtracker::calibration
