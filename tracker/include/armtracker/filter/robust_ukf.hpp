#pragma once
// The default orientation filter: an unscented Kalman filter on SO(3) × R³ (attitude, gyro
// bias) that fixes what the paper reports as its weak points (Section IV) — rapid
// accelerations and magnetic disturbances — and the drift of an unestimated gyro bias.
//
//  - The gyroscope drives the process as an input (strapdown, bias-corrected), not as a
//    measurement of a rate state: no lag in rapid motion, and the bias becomes observable.
//  - Accelerometer: gravity's direction is taken from the accelerometer low-pass filtered in
//    a frame that the gyroscope keeps fixed in space (as VQF does, Laidig & Seel 2023): there
//    the linear acceleration of a bounded motion averages out (∫a dt = Δv), while in the
//    sensor frame it would not. Its noise grows with |‖a‖ − g| (adaptive R).
//  - Magnetometer: a heading-only update. Its gain on the inclination is zero by
//    construction (a Schmidt "consider" update: the tilt uncertainty enters the innovation
//    covariance but the field never tilts the estimate). A field whose norm or dip departs
//    from the reference is rejected; a new field that stays consistent while the sensor
//    moves becomes the reference (a room whose field differs from where the filter started).
//  - Rest detection: when gyro and accelerometer are steady, the low-passed gyro measures the
//    bias directly.
//
// Per sample, in this order: predict (gyro), correctAccel, correctMag, correctRest.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "armtracker/filter/lowpass.hpp"
#include "armtracker/filter/mag_trust.hpp"
#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/filter/unscented.hpp"

namespace armtracker {

struct RobustUkfParams {
  ukf::UnscentedParams unscented{};
  // Process noise. Gyro angle random walk plus what the strapdown model misses (scale and
  // axis errors in fast rotation), rad/√s; > 0.
  double gyro_noise_rad_per_sqrt_s = 0.0015;
  // Rate-proportional process noise for the gyro's scale-factor and axis errors, which grow
  // with the rate: σ = gain · |ω| adds to the density above, rad/√s per rad/s; ≥ 0.
  double gyro_rate_noise_gain = 0.005;
  // Gyro bias random walk, rad/s/√s; > 0.
  double bias_walk_rad_s_per_sqrt_s = 2e-5;
  double initial_attitude_std_rad = 0.1;     // after the acc+mag initialisation; > 0
  double initial_bias_std_rad_s = 0.01;      // turn-on bias of a MEMS gyro, ~0.5 °/s; > 0

  // Accelerometer. Time constant of the (2nd-order Butterworth) low-pass in the gyro-fixed
  // frame, s; 0 uses the raw reading. [0, 60]
  double accel_lowpass_s = 2.0;
  // Std of the measured gravity direction (unit vector, ≈ rad), at ‖a‖ = g; > 0.
  double accel_direction_noise = 0.03;
  // Added std per unit of |‖a‖ − g| / g (adaptive R for rapid accelerations); ≥ 0.
  double accel_norm_noise_gain = 1.0;

  // Magnetometer heading update. Std of the heading measurement, rad; > 0.
  double mag_heading_noise_rad = 0.6;
  // A field is disturbed when its norm differs from the reference by more than this
  // fraction, or its dip by more than mag_dip_threshold_rad. (0, 1], (0, π/2].
  double mag_norm_threshold = 0.1;
  double mag_dip_threshold_rad = 10.0 * 3.14159265358979323846 / 180.0;
  // Norm and dip are low-passed with this time constant before the tests, so that sensor
  // noise alone does not trip them, s. [0, 10]
  double mag_test_lowpass_s = 0.05;
  // After a disturbance, the field must stay consistent this long before it is used again:
  // a field that passes the norm and dip tests only now and then is still disturbed. [0, 60]
  double mag_settle_s = 0.3;
  // A new, self-consistent field becomes the reference after this much time in motion, s.
  double mag_new_field_s = 20.0;
  double mag_new_field_min_rate_rad_s = 20.0 * 3.14159265358979323846 / 180.0;  // "in motion"
  // Innovation gate: reject a heading innovation with NIS above this (χ²₁); > 0.
  double mag_nis_gate = 25.0;

  // Rest detection and the bias measurement at rest.
  double rest_gyro_threshold_rad_s = 2.0 * 3.14159265358979323846 / 180.0;  // > 0
  double rest_accel_threshold_mps2 = 0.5;                                    // > 0
  double rest_min_duration_s = 1.5;                                          // ≥ 0
  double rest_lowpass_s = 0.5;                                               // > 0
  double rest_bias_noise_rad_s = 0.01;  // std of one low-passed gyro sample as a bias reading; > 0

  // Divergence monitor (robust_ukf_divergence.cpp). The accel NIS / 3 and the heading NIS / 1
  // are each low-passed with divergence_window_s over the updates that computed them; a
  // consistent filter keeps these means near 1 (χ²/dof). When either stays above
  // divergence_nis_ratio for divergence_hold_s, the filter has lost the state it claims
  // (a heading 180° off that the mag gate now rejects for good, a gyro scale far off) and
  // re-initialises from the next sample with gyro, accel and mag all valid, keeping its
  // output frame (G stays G). (0, 60], > 1, (0, 1e6].
  double divergence_window_s = 2.0;
  double divergence_nis_ratio = 10.0;
  double divergence_hold_s = 3.0;

  InitMode init_mode = InitMode::kAccMag;
  SensorLimits limits{};
  SampleClockParams clock{};

  void validate() const;
};

struct RobustUkfModel {
  struct State {
    Eigen::Quaterniond q_world_from_sensor = Eigen::Quaterniond::Identity();  // world = ENU
    Eigen::Vector3d gyro_bias_sensor_rad_s = Eigen::Vector3d::Zero();
  };
  static constexpr int kDim = 6;  // [δθ_world (left perturbation), δb]
  // x ⊕ δ = (exp(δθ) ⊗ q, second + δ₂); not renormalised (see normalize).
  static State retract(const State& x, const ukf::Vec<6>& delta);
  static State normalize(const State& x) { return {x.q_world_from_sensor.normalized(), x.gyro_bias_sensor_rad_s}; }
  static ukf::Vec<6> localCoordinates(const State& x, const State& y);
};

struct RobustUkfState {
  RobustUkfModel::State x{};
  ukf::Mat<6, 6> covariance = ukf::Mat<6, 6>::Identity();
  bool initialized = false;
  // Output frame: ENU, or the T-pose frame G = the IMU frame at the start.
  Eigen::Quaterniond q_output_from_world = Eigen::Quaterniond::Identity();
  // Accelerometer low-pass, in the frame I that the bias-corrected gyro keeps fixed.
  Eigen::Quaterniond q_inertial_from_sensor = Eigen::Quaterniond::Identity();
  ButterworthLowpass3 accel_inertial_lp{};  // in m/s²
  double gravity_norm_mps2 = 9.80665;
  // Magnetic reference and the candidate for a new one.
  double mag_norm_ref = 0.0;
  double mag_dip_ref_rad = 0.0;
  double mag_candidate_norm = 0.0;
  double mag_candidate_dip_rad = 0.0;
  double mag_candidate_s = 0.0;
  double mag_norm_lp = 0.0;       // low-passed field norm and dip under test
  double mag_dip_lp_rad = 0.0;
  double mag_consistent_s = 0.0;  // time since the field last failed the norm/dip test
  // Rest detection.
  Eigen::Vector3d rest_gyro_lp_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_accel_lp_mps2 = Eigen::Vector3d::Zero();
  double rest_s = 0.0;

  SampleClock clock{};
  RejectionCounts rejections{};
  std::uint64_t mag_disturbed = 0;   // samples whose field was rejected (norm/dip/gate)
  std::uint64_t covariance_repairs = 0;
  // Divergence monitor: low-passed NIS / dof, time spent above the bound, a pending re-init.
  double accel_nis_ratio_lp = 1.0;
  double mag_nis_ratio_lp = 1.0;
  double diverged_s = 0.0;
  bool reinit_pending = false;
  std::uint64_t divergence_resets = 0;  // re-initialisations after a detected divergence
};

struct RobustUkfDiagnostics {
  double accel_nis = 0.0;
  double mag_nis = 0.0;
  double heading_innovation_rad = 0.0;
  bool accel_used = false;
  bool mag_used = false;
  MagTrust mag_trust = MagTrust::kNotReported;  // why the field was or was not used
  bool at_rest = false;
  bool covariance_repaired = false;
  bool divergence_detected = false;  // this sample ended a divergence: re-init from the next usable one
  bool reinitialised = false;        // this sample re-initialised the state after a divergence
};

class RobustUkf final : public OrientationFilter {
 public:
  explicit RobustUkf(const RobustUkfParams& params = {});
  void update(const ImuSample& sample) override;
  Eigen::Quaterniond orientation() const override { return state_.q_output_from_world * state_.x.q_world_from_sensor; }
  bool initialized() const override { return state_.initialized; }
  const RejectionCounts& rejections() const override { return state_.rejections; }
  void reset() override;

  const RobustUkfParams& params() const { return params_; }
  const RobustUkfState& state() const { return state_; }
  void setState(const RobustUkfState& state) { state_ = state; }
  const RobustUkfDiagnostics& diagnostics() const { return diagnostics_; }
  std::uint64_t divergenceResets() const override { return state_.divergence_resets; }

  void predict(const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s);
  void correctAccel(const Eigen::Vector3d& accel_sensor_mps2, double dt_s);
  void correctMag(const Eigen::Vector3d& mag_sensor, const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s);
  void correctRest(const Eigen::Vector3d& gyro_sensor_rad_s, const Eigen::Vector3d& accel_sensor_mps2, double dt_s);

 private:
  void initialize(const ImuSample& sample);
  void repairCovariance();
  void monitorDivergence(double dt_s);
  void reinitialiseAfterDivergence(const ImuSample& sample);

  RobustUkfParams params_;
  ukf::SigmaWeights<3> attitude_weights_;  // 3-D marginals: gyro bias (predict), attitude (accel)
  RobustUkfState state_;
  RobustUkfDiagnostics diagnostics_;
};

}  // namespace armtracker
