#include "armtracker/calibration/tpose.hpp"

#include <cmath>

#include "armtracker/filter/initialization.hpp"

namespace armtracker::calibration {

TPoseResult estimateTPoseReference(std::span<const ImuSample> samples, std::span<const double> elbow_angles_rad,
                                   const TPoseParams& params) {
  TPoseResult result;
  if (!(std::isfinite(params.max_elbow_angle_std_rad) && params.max_elbow_angle_std_rad > 0.0) ||
      params.min_elbow_samples < 2) {
    result.status = TPoseStatus::kInvalidParams;
    return result;
  }
  result.stillness = checkStillness(samples, params.stillness);
  const StillnessStats& stats = result.stillness.stats;
  result.reference.accel_g_mps2 = stats.accel_mean_sensor_mps2;
  result.reference.mag_g_ut = stats.mag_mean_sensor_ut;

  double angle_sum_rad = 0.0;
  for (const double angle_rad : elbow_angles_rad) {
    if (std::isfinite(angle_rad)) {
      angle_sum_rad += angle_rad;
      ++result.used_elbow_samples;
    } else {
      ++result.rejected_elbow_samples;
    }
  }
  if (result.used_elbow_samples > 0) {
    result.reference.elbow_angle0_rad = angle_sum_rad / static_cast<double>(result.used_elbow_samples);
    double sum_sq_dev_rad2 = 0.0;
    for (const double angle_rad : elbow_angles_rad) {
      if (std::isfinite(angle_rad)) {
        const double dev_rad = angle_rad - result.reference.elbow_angle0_rad;
        sum_sq_dev_rad2 += dev_rad * dev_rad;
      }
    }
    if (result.used_elbow_samples > 1) {
      result.elbow_angle_std_rad = std::sqrt(sum_sq_dev_rad2 / static_cast<double>(result.used_elbow_samples - 1));
    }
  }
  if (stats.mag_samples > 0) {
    result.reference.q_enu_from_sensor = orientationFromAccMag(stats.accel_mean_sensor_mps2, stats.mag_mean_sensor_ut);
  }

  switch (result.stillness.status) {
    case StillnessStatus::kOk:
      break;
    case StillnessStatus::kInvalidParams:
      result.status = TPoseStatus::kInvalidParams;
      return result;
    case StillnessStatus::kTooShort:
      result.status = TPoseStatus::kTooShort;
      return result;
    case StillnessStatus::kMotionDetected:
      result.status = TPoseStatus::kMotionDetected;
      return result;
  }
  if (stats.mag_samples < params.stillness.min_samples) {
    result.status = TPoseStatus::kNoMagnetometer;
  } else if (result.used_elbow_samples < params.min_elbow_samples) {
    result.status = TPoseStatus::kNoElbowAngle;
  } else if (result.elbow_angle_std_rad > params.max_elbow_angle_std_rad) {
    result.status = TPoseStatus::kElbowMoving;
  } else {
    result.status = TPoseStatus::kOk;
  }
  return result;
}

}  // namespace armtracker::calibration
