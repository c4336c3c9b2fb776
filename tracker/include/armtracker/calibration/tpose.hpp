#pragma once
// The paper's T-pose reference (Section II.B, Fig. 1). Tracking starts from a standard
// T-pose in which the global frame G is defined as the IMU frame, so the upper arm's
// orientation there is q_u,0 = [1 0 0 0]; the paper's θ0 = 0 is measured instead, because
// the elbow may not be fully extended during the T-pose (paper, §IV: θ0 ≠ 0).
//
// From a still T-pose window this gives the references a filter initialised in G needs: the
// mean accelerometer g0 and mean field b0 (both in G, i.e. the sensor frame at the T-pose),
// the mean elbow angle θ0, and, for filters that work in east-north-up, the sensor's
// orientation in ENU at the T-pose. Pass samples corrected as the filter will see them
// (gyro bias, accelerometer and magnetometer calibration applied), so g0 and b0 are in the
// filter's units.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <span>

#include "armtracker/calibration/gyro_bias.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker::calibration {

// Stillness for a person holding a T-pose: looser than gyro bias defaults (a sensor at rest
// on a table), because postural sway and physiological tremor (8–12 Hz) add to the sensor
// noise, and the means the T-pose needs are only slightly disturbed by tremor that averages
// out. A slow drift of the arm still fails: it shows in the std and the deviations.
inline StillnessParams tposeStillnessParams() {
  StillnessParams params;
  params.max_gyro_std_rad_s = 2.0 * kRadPerDeg;
  params.max_accel_std_mps2 = 0.15;
  params.max_gyro_deviation_rad_s = 8.0 * kRadPerDeg;
  params.max_accel_deviation_mps2 = 1.0;
  params.min_duration_s = 1.0;
  return params;
}

struct TPoseParams {
  // Motion detection for the IMU window (see gyro_bias.hpp for each field).
  StillnessParams stillness = tposeStillnessParams();
  // Largest standard deviation of the elbow angle readings, rad. Default 2°: a few ADC
  // counts of noise at ~0.15–2 °/count; a bending elbow exceeds it. Range (0, ∞).
  double max_elbow_angle_std_rad = 2.0 * kRadPerDeg;
  // Fewest finite elbow angle readings. Default 10. Range [2, ∞).
  std::size_t min_elbow_samples = 10;
};

struct TPoseReference {
  // g0: mean specific force in G (= the sensor frame at the T-pose), m/s².
  Eigen::Vector3d accel_g_mps2 = Eigen::Vector3d::Zero();
  // b0: mean magnetic field in G, in the samples' unit (µT).
  Eigen::Vector3d mag_g_ut = Eigen::Vector3d::Zero();
  // θ0: mean elbow angle during the T-pose, rad.
  double elbow_angle0_rad = 0.0;
  // q_u,0: the upper arm (IMU) in G at the T-pose; identity by the paper's definition of G.
  Eigen::Quaterniond q_g_from_sensor0 = Eigen::Quaterniond::Identity();
  // The sensor in east-north-up at the T-pose, from g0 and b0 (orientationFromAccMag);
  // since G is the sensor frame there, this is also q_enu_from_g. Empty when g0 and b0 are
  // (nearly) parallel and give no heading.
  std::optional<Eigen::Quaterniond> q_enu_from_sensor = std::nullopt;
};

enum class TPoseStatus {
  kOk,
  kInvalidParams,    // a TPoseParams field (or its stillness params) is outside its range
  kTooShort,         // the IMU window is too short (see StillnessStatus::kTooShort)
  kMotionDetected,   // the arm moved: see TPoseResult::stillness.motion; "hold still and repeat"
  kNoMagnetometer,   // fewer than stillness.min_samples usable field readings
  kNoElbowAngle,     // fewer than min_elbow_samples finite elbow angle readings
  kElbowMoving,      // the elbow angle's std exceeds max_elbow_angle_std_rad
};

struct TPoseResult {
  TPoseStatus status = TPoseStatus::kTooShort;
  // Filled as far as it could be computed; trustworthy only with kOk.
  TPoseReference reference = {};
  StillnessResult stillness = {};    // the IMU window's stillness check and statistics
  double elbow_angle_std_rad = 0.0;
  std::size_t used_elbow_samples = 0;
  std::size_t rejected_elbow_samples = 0;  // non-finite readings
};

// `samples`: the IMU during the T-pose; `elbow_angles_rad`: the calibrated elbow angle
// readings over the same period (potentiometer.hpp), in any number.
TPoseResult estimateTPoseReference(std::span<const ImuSample> samples, std::span<const double> elbow_angles_rad,
                                   const TPoseParams& params = {});

}  // namespace armtracker::calibration
