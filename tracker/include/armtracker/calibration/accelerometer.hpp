#pragma once
// Accelerometer bias, per-axis scale and (optionally) misalignment from static poses.
//
// At rest an ideal accelerometer reads specific force of norm g whatever its orientation, so
// with calibrated = S (raw − b) every static pose mean must satisfy |S (raw − b)| = g. The
// unknowns are found by Levenberg–Marquardt on the residuals |S (raw_i − b)| − g (the
// "multi-position" calibration; Tedaldi, Pretto & Menegatti, "A robust and easy to implement
// method for IMU calibration without external equipments", ICRA 2014, minimise the same
// residuals on squared norms, with the same triangular misalignment). The pose means come
// from still windows, e.g. checkStillness()'s stats.accel_mean_sensor_mps2 (gyro_bias.hpp).
//
// A rotation of S is not observable from norms, so S is taken upper triangular with a
// positive diagonal (any S = Q R, QR decomposition, and |Q R v| = |R v|): the calibrated z
// axis is the sensor's z axis, y lies in the sensor's y–z plane.
#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "armtracker/conventions.hpp"

namespace armtracker::calibration {

enum class AccelModel {
  kBiasScale,              // b and diagonal S: 6 unknowns, ≥ 6 poses (e.g. the six faces)
  kBiasScaleMisalignment,  // b and upper-triangular S: 9 unknowns, ≥ 9 poses, spread widely
};

struct AccelCalibrationParams {
  // Local gravity, m/s². Default standard gravity; the local value differs by up to 0.3 %
  // and only scales S. Range (0, ∞).
  double gravity_mps2 = kStandardGravityMps2;
  AccelModel model = AccelModel::kBiasScale;
  // Fewest usable pose means; never fewer than the model's unknowns (6 or 9) whatever this
  // says. Default 6. Range [1, ∞).
  std::size_t min_poses = 6;
  // Smallest reciprocal condition number (σ_min / σ_max) of the residuals' Jacobian, with the
  // bias in units of g so that its columns compare with the scale's. Below it some
  // combination of bias and scale is not determined by the poses (all poses in one plane, or
  // no pose with an axis pointing down). Six faces give 1. Default 0.05. Range (0, 1].
  double min_reciprocal_condition = 0.05;
  // Largest RMS residual (|calibrated| − g), m/s². A pose mean taken while moving, or a
  // 1–2 % cross-axis sensitivity (MPU-6000 datasheet §6.2) that kBiasScale leaves out, shows
  // here. With exactly as many poses as unknowns the residual is always ~0 and proves
  // nothing. Default 0.2 (2 % of g). Range (0, ∞).
  double max_rms_residual_mps2 = 0.2;
  // Levenberg–Marquardt iterations (each one linear solve). Default 100. Range [1, ∞).
  int max_iterations = 100;
  // Converged when a step changes no parameter by more than this (bias relative to g,
  // scale absolute). Default 1e-10. Range (0, 1).
  double step_tolerance = 1e-10;
  // Pose means with a non-finite component or a norm beyond this, m/s², are rejected.
  // Default 152 m/s² (15.5 g, as SensorLimits). Range (0, ∞).
  double accel_saturation_mps2 = 152.0;
};

// calibrated_mps2 = scale_misalignment · (raw_mps2 − bias_sensor_mps2).
struct AccelCalibration {
  Eigen::Vector3d bias_sensor_mps2 = Eigen::Vector3d::Zero();
  // S: upper triangular with a positive diagonal; diagonal only for kBiasScale. Identity =
  // no correction.
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Identity();
};

enum class AccelCalibrationStatus {
  kOk,
  kInvalidParams,     // an AccelCalibrationParams field is outside its range
  kTooFewPoses,       // fewer usable pose means than min_poses or the model's unknowns
  kDegeneratePoses,   // the poses do not determine every unknown (see min_reciprocal_condition)
  kNotConverged,      // max_iterations reached
  kPoorFit,           // RMS residual above max_rms_residual_mps2
};

struct AccelCalibrationResult {
  AccelCalibrationStatus status = AccelCalibrationStatus::kTooFewPoses;
  // Trustworthy only with kOk; filled for diagnostics from kNotConverged / kPoorFit.
  AccelCalibration calibration = {};
  double rms_residual_mps2 = 0.0;      // RMS of |calibrated pose mean| − g
  double max_abs_residual_mps2 = 0.0;  // the worst pose
  double reciprocal_condition = 0.0;   // at the starting point (what decides kDegeneratePoses)
  int iterations = 0;
  std::size_t used_poses = 0;
  std::size_t rejected_poses = 0;      // non-finite or saturated pose means
};

AccelCalibrationResult calibrateAccelerometer(std::span<const Eigen::Vector3d> pose_means_sensor_mps2,
                                              const AccelCalibrationParams& params = {});

Eigen::Vector3d applyAccelCalibration(const AccelCalibration& calibration, const Eigen::Vector3d& accel_raw_mps2);

}  // namespace armtracker::calibration
