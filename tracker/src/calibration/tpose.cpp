#include "armtracker/calibration/tpose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armtracker/filter/param_checks.hpp"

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

void TPoseWindowParams::validate() const {
  requireInRange("max_arm_tilt_rad", max_arm_tilt_rad, 0.0, kPi / 2.0, /*open_low=*/true);
}

TPoseWindowCheck checkTPoseWindow(std::span<const ImuSample> samples, const Eigen::Vector3d& upper_arm_axis_sensor,
                                  const TPoseWindowParams& params) {
  TPoseWindowCheck check;
  check.stillness = checkStillness(samples, params.stillness);
  const Eigen::Vector3d& accel_mps2 = check.stillness.stats.accel_mean_sensor_mps2;
  if (accel_mps2.norm() > 0.0) {
    // At rest the accelerometer reads "up"; the bone axis' component along up is the sine of
    // its elevation above horizontal (0 in a T-pose, −1 for an arm hanging down).
    const double up_along_axis = std::clamp(accel_mps2.normalized().dot(upper_arm_axis_sensor.normalized()), -1.0, 1.0);
    check.upper_arm_elevation_rad = std::asin(up_along_axis);
  }
  switch (check.stillness.status) {
    case StillnessStatus::kOk: break;
    case StillnessStatus::kMotionDetected: check.status = TPoseWindowStatus::kMoving; return check;
    case StillnessStatus::kInvalidParams:
    case StillnessStatus::kTooShort: check.status = TPoseWindowStatus::kTooShort; return check;
  }
  check.status = std::abs(check.upper_arm_elevation_rad) <= params.max_arm_tilt_rad ? TPoseWindowStatus::kOk
                                                                                     : TPoseWindowStatus::kNotHorizontal;
  return check;
}

std::string tposeWindowReason(TPoseWindowStatus status, double upper_arm_elevation_rad) {
  char text[160];
  const double elevation_deg = upper_arm_elevation_rad * kDegPerRad;
  switch (status) {
    case TPoseWindowStatus::kOk: return "";
    case TPoseWindowStatus::kTooShort: return "Hold still in the T-pose: the tracker is measuring it.";
    case TPoseWindowStatus::kMoving: return "Hold the arm still in the T-pose: it is moving.";
    case TPoseWindowStatus::kNotHorizontal:
      if (elevation_deg < 0.0) {
        std::snprintf(text, sizeof text, "Raise the arm to the side, horizontal (now %.0f° below).", -elevation_deg);
      } else {
        std::snprintf(text, sizeof text, "Lower the arm to the side, horizontal (now %.0f° above).", elevation_deg);
      }
      return text;
  }
  return "";
}

}  // namespace armtracker::calibration
