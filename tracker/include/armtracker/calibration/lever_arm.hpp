#pragma once
// The upper arm's long axis in the IMU frame, from the accelerometer's lever arm: a
// functional calibration of the one part of the IMU's mounting a still T-pose cannot see.
//
// Why. The T-pose's gravity gives the IMU's tilt on the arm (tiltAlignment,
// tracking/tpose_window_search.hpp), but not its turn about the vertical, which is the hinge
// axis z there: the case may sit a degree or two askew along the arm, and every elbow
// position then errs by up to l_u times twice that angle, however good the filter. Gravity and
// the field are world vectors and cannot tell the bone from the case; only the arm's own
// motion can.
//
// How. The shoulder is the fixed point the paper's kinematics assume (eqs. 5–6), so the
// IMU at r (sensor frame, from the shoulder joint centre) feels, besides gravity, the
// acceleration of a point on a rotating body:
//     f − R(q)ᵀ g = (ω̇× + ω×ω×) r + b,
// linear in r and in the accelerometer bias b (the joint-position estimate of Seel, Raisch
// & Schauer, "IMU-based joint angle measurement for gait analysis", Sensors 2014, for one
// segment about a fixed joint). ω comes from the gyro, ω̇ from its differences, q from the
// orientation filter's pass. The paper's mechanics fix where the case sits: on the lateral
// upper arm, its z_IMU aligned with the potentiometer's axis, i.e. the hinge (§II.B, §III).
// So r = a·x_bone + d·n, with n the case's outward normal, z_IMU give or take its tilt — the
// radial offset lies in the plane of the bone and z_IMU, and the bone axis is the direction
// in that plane which is horizontal in the T-pose. That direction is what this returns, as a
// yaw about the tilt-aligned z.
//
// How much to believe it. The fit is sharp in brisk motions (centripetal terms of several
// m/s²) and worthless in slow ones, where the lever signal is smaller than the accelerometer's
// residual errors and the filter's tilt error leaking gravity. The yaw's standard error
// combines a jackknife over blocks of the recording (noise and motion-dependent error) with a
// systematic floor: a residual accelerometer error of systematic_accel_mps2 set against the
// signal the yaw produces. The yaw applied is the posterior mean under a zero-mean prior of
// prior_yaw_std_rad, so a weak fit moves the alignment little and a sharp one fully.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker::calibration {

struct LeverArmParams {
  // Prior standard deviation of the case's yaw about the hinge axis relative to the bone,
  // rad. Default 3°: the case and the potentiometer holder's upper link are strapped along
  // the upper arm by eye. Range (0, π/4].
  double prior_yaw_std_rad = 3.0 * kRadPerDeg;
  // Residual accelerometer error the fit cannot model, m/s² RMS: scale and cross-axis errors
  // left after calibration (0.5 %, 0.3° of g ≈ 0.05 each) and the filter's tilt error (0.3°
  // of g ≈ 0.05) leaking gravity into the lever signal. Default 0.08. Range (0, 10].
  double systematic_accel_mps2 = 0.08;
  // Largest fitted yaw believed, rad. A case turned further than this on the arm shows by eye;
  // a sharp fit (more than 3 standard errors out) beyond it says the lever is not where the
  // model puts it (the case sits off the hinge's line, so its offset from the bone has a part
  // across z_IMU that reads as yaw) and is refused rather than applied. Default 8° (2.7 prior standard deviations). Range (0, π/2].
  double max_yaw_rad = 8.0 * kRadPerDeg;
  // Jackknife blocks: the fewest consecutive parts of the fitted motion (LeverArmEstimator keeps
  // between this and twice this many). Default 10. Range [3, 100].
  std::size_t jackknife_blocks = 10;
  // The fitted distance along the bone, as a fraction of l_u, must lie in this range; outside
  // it the motion is not a rotation about a fixed shoulder (the trunk moved, or the sensor is
  // not on an upper arm) and the fit is refused. Defaults 0.15 and 1.0.
  double min_lever_fraction = 0.15;
  double max_lever_fraction = 1.0;
  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

struct LeverArmFit {
  bool valid = false;
  // Why the fit was refused (empty when valid).
  std::string refusal;
  // r: the IMU's position from the shoulder joint centre, sensor frame, m.
  Eigen::Vector3d lever_sensor_m = Eigen::Vector3d::Zero();
  // b: the accelerometer bias fitted alongside, sensor frame, m/s².
  Eigen::Vector3d accel_bias_sensor_mps2 = Eigen::Vector3d::Zero();
  // The bone axis's yaw in the tilt-aligned frame (about its z, from ±x toward +y), rad:
  // the least-squares value, its standard error, and the posterior mean that is applied.
  double yaw_fit_rad = 0.0;
  double yaw_std_rad = 0.0;
  double yaw_applied_rad = 0.0;
  // RMS of the acceleration a unit yaw of r produces, m/s² per rad: the fit's signal.
  double yaw_signal_mps2 = 0.0;
  std::size_t samples = 0;
};

// The fit as the motion comes, for the live tracker (tracking/arm_tracker.hpp): add() each
// interval between two samples, fit() whenever an estimate is wanted. It keeps the normal
// equations per block of consecutive intervals for the jackknife: blocks of 10 intervals at
// first, and whenever there are twice jackknife_blocks full ones, neighbours merge pairwise
// (blocks twice as long), so the jackknife always has between jackknife_blocks and twice that
// many parts, each a stretch of the motion, at a fixed cost per interval.
class LeverArmEstimator {
 public:
  // gyro_bias_rad_s: the bias to remove from the gyro; gravity_mps2: the magnitude the T-pose
  // measured; q_arm_from_imu_tilt: the T-pose's tilt alignment. Validates params (throws
  // std::invalid_argument naming the field).
  LeverArmEstimator(const Eigen::Vector3d& gyro_bias_rad_s, double gravity_mps2,
                    const Eigen::Quaterniond& q_arm_from_imu_tilt, const ArmGeometry& geometry,
                    const LeverArmParams& params);
  // The interval from `sample` (q_enu_from_imu: the filter's orientation after it) to `next`.
  // The gyro readings are each the mean rate over the interval that ends at their time
  // (sensor_model.hpp), so ω(t) ≈ (ω + ω_next)/2 and ω̇(t) ≈ (ω_next − ω)/Δt. An interval with a
  // non-finite reading or a time step outside (0, 0.1] s is skipped.
  void add(const ImuSample& sample, const Eigen::Quaterniond& q_enu_from_imu, const ImuSample& next);
  // The fit over every interval added so far. Never throws: without enough signal, or with an
  // implausible lever, valid = false and a refusal naming why.
  LeverArmFit fit() const;

 private:
  // Normal equations of f − Rᵀg = A r + b, unknowns (r, b).
  struct Normal {
    Eigen::Matrix<double, 6, 6> lhs = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  };
  Eigen::Vector3d gyro_bias_rad_s_;
  Eigen::Vector3d gravity_enu_mps2_;
  Eigen::Quaterniond q_arm_from_imu_tilt_;
  ArmGeometry geometry_;
  LeverArmParams params_;
  std::vector<Normal> blocks_;         // the last one may be partly filled
  std::size_t block_intervals_ = 10;   // a full block's intervals
  std::size_t in_last_block_ = 0;
  std::size_t intervals_ = 0;
};

}  // namespace armtracker::calibration
