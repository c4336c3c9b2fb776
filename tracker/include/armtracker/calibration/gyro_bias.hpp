#pragma once
// Gyroscope bias from a still period, and the motion detection that decides whether a period
// was still. The T-pose reference (tpose.hpp) and any other "hold still" step reuse
// checkStillness(), so every such step rejects motion by the same rules.
//
// Why a still period: at rest the gyro reads its bias plus white noise, so the window mean is
// the bias (std error σ/√N). Any motion in the window biases that mean, so the window is
// rejected rather than averaged when it shows more spread than the sensor's noise allows.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>

#include "armtracker/conventions.hpp"
#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker::calibration {

// What counts as "still". Spreads are per axis, over the samples that pass checkSample().
struct StillnessParams {
  // Largest per-axis standard deviation of the gyro, rad/s. Default 0.6 °/s: a MEMS gyro at
  // rest shows ~0.05 °/s RMS (MPU-6000 datasheet PS-MPU-6000A-00 §6.1, 100 Hz bandwidth), so this is ~10× the
  // noise yet well below a deliberate motion. Range (0, ∞).
  double max_gyro_std_rad_s = 0.6 * kRadPerDeg;
  // Largest per-axis standard deviation of the accelerometer, m/s². Default 0.05: a
  // 400 µg/√Hz accelerometer (same datasheet, §6.2) at 100 Hz bandwidth shows ~0.04 m/s²;
  // raise it for a noisier sensor. Range (0, ∞).
  double max_accel_std_mps2 = 0.05;
  // Largest distance of any one gyro sample from the window mean, per axis, rad/s. Catches a
  // brief jolt that a long window's std would dilute. Default 2 °/s (≈ 40σ of the noise
  // above, so noise alone never trips it). Range (0, ∞).
  double max_gyro_deviation_rad_s = 2.0 * kRadPerDeg;
  // The same for the accelerometer, m/s². Default 0.5 (≈ 12σ of the noise above). Range (0, ∞).
  double max_accel_deviation_mps2 = 0.5;
  // Largest per-axis standard deviation of the magnetometer, µT, or unset (std::nullopt, the
  // default) for no magnetometer check. A slow turn about the vertical leaves the
  // accelerometer unchanged and may hide in the gyro's bias; only the field direction shows
  // it. Off by default because the field's noise near a PC or a desk varies widely.
  // Range (0, ∞).
  std::optional<double> max_mag_std_ut = std::nullopt;
  // Shortest usable window, s (last minus first usable stamp). Default 1 s: at 0.05 °/s noise
  // and 100 Hz that bounds the bias' std error to ~0.005 °/s. Range (0, ∞).
  double min_duration_s = 1.0;
  // Fewest usable samples, whatever their span. Default 10. Range [2, ∞).
  std::size_t min_samples = 10;
  // Readings at or beyond these are saturated and rejected (as non-finite ones are).
  SensorLimits limits = {};
};

enum class StillnessStatus {
  kOk,
  kInvalidParams,   // a StillnessParams field is outside its range
  kTooShort,        // fewer than min_samples usable samples, shorter than min_duration_s, or
                    // (with max_mag_std_ut set) fewer than 2 usable field readings
  kMotionDetected,  // see StillnessResult::motion: "motion detected, hold still and repeat"
};

enum class MotionSensor { kNone, kGyro, kAccel, kMag };
enum class MotionMeasure { kNone, kStd, kDeviation };

// The test that failed by the largest factor, for the UI's message. `measured` and `limit`
// are in the sensor's unit: rad/s (gyro), m/s² (accel) or µT (mag).
struct MotionFinding {
  MotionSensor sensor = MotionSensor::kNone;
  MotionMeasure measure = MotionMeasure::kNone;
  int axis = -1;  // 0, 1, 2 = sensor x, y, z; -1 when no motion was found
  double measured = 0.0;
  double limit = 0.0;
};

// Statistics of the usable samples (all zero when there are none). Std is the sample
// standard deviation (N − 1).
struct StillnessStats {
  std::size_t used_samples = 0;
  std::size_t rejected_samples = 0;  // non-finite stamp, or gyro / accel non-finite or saturated
  double duration_s = 0.0;
  Eigen::Vector3d gyro_mean_sensor_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_std_sensor_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mean_sensor_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_std_sensor_mps2 = Eigen::Vector3d::Zero();
  // Over the used samples whose magnetometer reading is also usable (mag_samples of them).
  std::size_t mag_samples = 0;
  Eigen::Vector3d mag_mean_sensor_ut = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_std_sensor_ut = Eigen::Vector3d::Zero();
};

struct StillnessResult {
  StillnessStatus status = StillnessStatus::kTooShort;
  StillnessStats stats = {};
  MotionFinding motion = {};  // set when status == kMotionDetected
};

// Decides whether `samples` (time order not required) were taken at rest. A sample is used
// only if its stamp, gyro and accelerometer pass checkSample(); the magnetometer part of a
// sample is used only for the mag statistics.
StillnessResult checkStillness(std::span<const ImuSample> samples, const StillnessParams& params = {});

struct GyroBiasResult {
  StillnessStatus status = StillnessStatus::kTooShort;
  // The gyro's reading at rest, sensor frame, rad/s; subtract it from every reading. Zero
  // unless status == kOk.
  Eigen::Vector3d bias_sensor_rad_s = Eigen::Vector3d::Zero();
  // Per-axis noise standard deviation seen in the window, rad/s (also filled on failure, as a
  // diagnostic).
  Eigen::Vector3d noise_std_sensor_rad_s = Eigen::Vector3d::Zero();
  double duration_s = 0.0;
  std::size_t used_samples = 0;
  std::size_t rejected_samples = 0;
  MotionFinding motion = {};  // set when status == kMotionDetected
};

GyroBiasResult estimateGyroBias(std::span<const ImuSample> samples, const StillnessParams& params = {});

}  // namespace armtracker::calibration
