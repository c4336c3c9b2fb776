#include "armtracker/calibration/gyro_bias.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armtracker::calibration {

namespace {

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

bool paramsValid(const StillnessParams& params) {
  const SensorLimits& limits = params.limits;
  return positiveFinite(params.max_gyro_std_rad_s) && positiveFinite(params.max_accel_std_mps2) &&
         positiveFinite(params.max_gyro_deviation_rad_s) && positiveFinite(params.max_accel_deviation_mps2) &&
         (!params.max_mag_std_ut || positiveFinite(*params.max_mag_std_ut)) &&
         positiveFinite(params.min_duration_s) && params.min_samples >= 2 &&
         positiveFinite(limits.gyro_saturation_rad_s) && positiveFinite(limits.accel_saturation_mps2) &&
         positiveFinite(limits.mag_saturation_ut);
}

// Sample standard deviation per axis from a sum of squared deviations.
Eigen::Vector3d stdFromScatter(const Eigen::Vector3d& sum_sq_dev, std::size_t count) {
  if (count < 2) return Eigen::Vector3d::Zero();
  return (sum_sq_dev / static_cast<double>(count - 1)).cwiseSqrt();
}

// Keeps the finding that exceeds its limit by the largest factor, so the UI reports the
// worst offender rather than whichever test happened to run first.
void consider(MotionFinding& worst, double& worst_ratio, MotionSensor sensor, MotionMeasure measure,
              const Eigen::Vector3d& measured, double limit) {
  for (int axis = 0; axis < 3; ++axis) {
    const double ratio = measured[axis] / limit;
    if (ratio > 1.0 && ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = MotionFinding{sensor, measure, axis, measured[axis], limit};
    }
  }
}

}  // namespace

StillnessResult checkStillness(std::span<const ImuSample> samples, const StillnessParams& params) {
  StillnessResult result;
  if (!paramsValid(params)) {
    result.status = StillnessStatus::kInvalidParams;
    return result;
  }
  StillnessStats& stats = result.stats;

  // Two passes (mean, then spread and largest deviation): numerically safer than sums of
  // squares, and the deviation test needs the mean anyway.
  Eigen::Vector3d gyro_sum_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_sum_ut = Eigen::Vector3d::Zero();
  double t_min_s = std::numeric_limits<double>::infinity();
  double t_max_s = -std::numeric_limits<double>::infinity();
  auto usable = [&params](const ImuSample& sample, SampleValidity& validity) {
    validity = checkSample(sample, params.limits);
    return validity.time_ok && validity.gyro_ok && validity.accel_ok;
  };
  for (const ImuSample& sample : samples) {
    SampleValidity validity;
    if (!usable(sample, validity)) {
      ++stats.rejected_samples;
      continue;
    }
    ++stats.used_samples;
    gyro_sum_rad_s += sample.gyro_sensor_rad_s;
    accel_sum_mps2 += sample.accel_sensor_mps2;
    if (validity.mag_ok) {
      ++stats.mag_samples;
      mag_sum_ut += sample.mag_sensor_ut;
    }
    t_min_s = std::min(t_min_s, sample.t_s);
    t_max_s = std::max(t_max_s, sample.t_s);
  }
  if (stats.used_samples == 0) {
    result.status = StillnessStatus::kTooShort;
    return result;
  }
  stats.duration_s = t_max_s - t_min_s;
  const double used = static_cast<double>(stats.used_samples);
  stats.gyro_mean_sensor_rad_s = gyro_sum_rad_s / used;
  stats.accel_mean_sensor_mps2 = accel_sum_mps2 / used;
  if (stats.mag_samples > 0) stats.mag_mean_sensor_ut = mag_sum_ut / static_cast<double>(stats.mag_samples);

  Eigen::Vector3d gyro_sq_dev = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sq_dev = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_sq_dev = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_max_dev_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_max_dev_mps2 = Eigen::Vector3d::Zero();
  for (const ImuSample& sample : samples) {
    SampleValidity validity;
    if (!usable(sample, validity)) continue;
    const Eigen::Vector3d gyro_dev_rad_s = sample.gyro_sensor_rad_s - stats.gyro_mean_sensor_rad_s;
    const Eigen::Vector3d accel_dev_mps2 = sample.accel_sensor_mps2 - stats.accel_mean_sensor_mps2;
    gyro_sq_dev += gyro_dev_rad_s.cwiseAbs2();
    accel_sq_dev += accel_dev_mps2.cwiseAbs2();
    gyro_max_dev_rad_s = gyro_max_dev_rad_s.cwiseMax(gyro_dev_rad_s.cwiseAbs());
    accel_max_dev_mps2 = accel_max_dev_mps2.cwiseMax(accel_dev_mps2.cwiseAbs());
    if (validity.mag_ok) mag_sq_dev += (sample.mag_sensor_ut - stats.mag_mean_sensor_ut).cwiseAbs2();
  }
  stats.gyro_std_sensor_rad_s = stdFromScatter(gyro_sq_dev, stats.used_samples);
  stats.accel_std_sensor_mps2 = stdFromScatter(accel_sq_dev, stats.used_samples);
  stats.mag_std_sensor_ut = stdFromScatter(mag_sq_dev, stats.mag_samples);

  if (stats.used_samples < params.min_samples || !(stats.duration_s >= params.min_duration_s)) {
    result.status = StillnessStatus::kTooShort;
    return result;
  }

  double worst_ratio = 1.0;
  consider(result.motion, worst_ratio, MotionSensor::kGyro, MotionMeasure::kStd, stats.gyro_std_sensor_rad_s,
           params.max_gyro_std_rad_s);
  consider(result.motion, worst_ratio, MotionSensor::kAccel, MotionMeasure::kStd, stats.accel_std_sensor_mps2,
           params.max_accel_std_mps2);
  consider(result.motion, worst_ratio, MotionSensor::kGyro, MotionMeasure::kDeviation, gyro_max_dev_rad_s,
           params.max_gyro_deviation_rad_s);
  consider(result.motion, worst_ratio, MotionSensor::kAccel, MotionMeasure::kDeviation, accel_max_dev_mps2,
           params.max_accel_deviation_mps2);
  // With the check on, a window without two usable field readings cannot be shown still.
  if (params.max_mag_std_ut) {
    if (stats.mag_samples < 2) {
      result.status = StillnessStatus::kTooShort;
      return result;
    }
    consider(result.motion, worst_ratio, MotionSensor::kMag, MotionMeasure::kStd, stats.mag_std_sensor_ut,
             *params.max_mag_std_ut);
  }
  result.status =
      result.motion.sensor == MotionSensor::kNone ? StillnessStatus::kOk : StillnessStatus::kMotionDetected;
  return result;
}

GyroBiasResult estimateGyroBias(std::span<const ImuSample> samples, const StillnessParams& params) {
  const StillnessResult stillness = checkStillness(samples, params);
  GyroBiasResult result;
  result.status = stillness.status;
  result.noise_std_sensor_rad_s = stillness.stats.gyro_std_sensor_rad_s;
  result.duration_s = stillness.stats.duration_s;
  result.used_samples = stillness.stats.used_samples;
  result.rejected_samples = stillness.stats.rejected_samples;
  result.motion = stillness.motion;
  if (stillness.status == StillnessStatus::kOk) result.bias_sensor_rad_s = stillness.stats.gyro_mean_sensor_rad_s;
  return result;
}

}  // namespace armtracker::calibration
