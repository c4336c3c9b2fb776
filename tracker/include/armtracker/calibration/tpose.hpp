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
#include <string>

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

// Whether a window of samples is a still T-pose, as tracking needs its reference window to be
// (tracking/tpose_window_search.hpp: the first such window of tpose_alignment_s defines G). Without
// this check a recording that starts with the arm moving, or held still but hanging, gives a
// G that is no T-pose, and every later pose is wrong by that offset (a 97° reach read as 0°).
struct TPoseWindowParams {
  // Motion detection (gyro_bias.hpp): tposeStillnessParams(). Its limits sit well above a
  // UM7's noise at rest (gyro ~0.1 °/s RMS, accelerometer ~0.02 m/s² RMS at 100 Hz, i.e. 20×
  // and 7× below the std limits) because a person holding an arm out adds postural sway and
  // 8–12 Hz tremor (~0.5–1 °/s, ~0.05 m/s²); a deliberate arm motion is far above them.
  StillnessParams stillness = tposeStillnessParams();
  // Largest angle of the upper arm's long axis from horizontal, rad. Default 20°: in a T-pose
  // gravity is perpendicular to the upper arm, so the accelerometer's direction in the sensor
  // frame is perpendicular to the bone axis; the strap's tilt on the bone (a few degrees) and a
  // person's T-pose held a little low or high (10–15°) fit in 20°, an arm hanging (−90°) or
  // half raised (−45°) does not. Range (0, π/2].
  double max_arm_tilt_rad = 20.0 * kRadPerDeg;
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

enum class TPoseWindowStatus {
  kOk,
  kTooShort,       // fewer usable samples than the stillness check needs
  kMoving,         // the arm moved: see TPoseWindowCheck::stillness.motion
  kNotHorizontal,  // still, but the upper arm is more than max_arm_tilt_rad from horizontal
};

struct TPoseWindowCheck {
  TPoseWindowStatus status = TPoseWindowStatus::kTooShort;
  StillnessResult stillness = {};
  // The upper arm's long axis above horizontal, rad (negative: below), from the mean specific
  // force; 0 when there was no usable sample.
  double upper_arm_elevation_rad = 0.0;
};

// `samples`: the window, as the filter sees them (sensor corrections applied);
// `upper_arm_axis_sensor`: the unit vector from shoulder to elbow in the sensor frame as the
// IMU is mounted (+x on a right arm, −x on a left one, arm_kinematics.hpp).
TPoseWindowCheck checkTPoseWindow(std::span<const ImuSample> samples, const Eigen::Vector3d& upper_arm_axis_sensor,
                                  const TPoseWindowParams& params = {});

// The person-facing reason a window is not a still T-pose ("Hold the arm still ...", "Raise
// the arm to the side, horizontal (now 40° below)."); empty for kOk.
std::string tposeWindowReason(TPoseWindowStatus status, double upper_arm_elevation_rad);

// `samples`: the IMU during the T-pose; `elbow_angles_rad`: the calibrated elbow angle
// readings over the same period (potentiometer.hpp), in any number.
TPoseResult estimateTPoseReference(std::span<const ImuSample> samples, std::span<const double> elbow_angles_rad,
                                   const TPoseParams& params = {});

}  // namespace armtracker::calibration
