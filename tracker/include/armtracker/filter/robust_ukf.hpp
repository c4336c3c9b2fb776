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
//    covariance but the field never tilts the estimate). A field model learns the residual
//    hard iron online and tests whether the field turns as the gyro says; a field that turns
//    against the gyro, or whose norm or dip departs from the reference, is not used, and a
//    new field that stays consistent while the sensor moves becomes the reference (a magnet
//    that stays, a room whose field differs from where the filter started).
//  - Rest detection: when gyro and accelerometer are steady, the low-passed gyro measures the
//    bias directly.
//
// Per sample, in this order: predict (gyro), correctAccel, correctMag, correctRest.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "armtracker/filter/lowpass.hpp"
#include "armtracker/filter/mag_trust.hpp"
#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/filter/sphere_fit.hpp"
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

  // Magnetometer (robust_ukf_mag.cpp).
  // White noise per axis of one reading, µT; > 0. The UM7's HMC5883L has ~0.2 plus its
  // quantisation; BROAD's sensor shows 0.69 at rest, which the default covers.
  double mag_noise_ut = 0.7;
  // What the model leaves out and that turns with the sensor — residual soft iron, scale and
  // axis errors, the gyro's and magnetometer's relative timing — as a further error per axis
  // once the sensor has turned a radian, µT; ≥ 0. (BROAD: the field in I departs from its
  // quarter-second mean by 0.8 µT at 1 rad/s, 1.1 at 2, 2.0 beyond 4.)
  double mag_model_error_ut = 1.8;
  // Online hard iron: a recursive sphere fit (‖z − h‖ constant, filter/sphere_fit.hpp) over
  // the trusted readings taken in motion, forgetting with this time constant, s, from a prior
  // of zero with this std, µT (what the wizard's calibration left). (0, 1e6], > 0.
  double mag_hard_iron_memory_s = 120.0;
  double mag_initial_hard_iron_std_ut = 1.5;
  // The fit is used only while its weighted squared residual per reading stays below this (a
  // room whose field strength varies from place to place breaks the sphere); > 0.
  double mag_fit_max_residual = 2.0;
  // A magnet that stays on the sensor is a new hard iron: while the field is distrusted a
  // second fit, with this prior std, µT, runs on the readings in motion and replaces the
  // first once it has mag_new_field_s of motion behind it and fits as well; > 0.
  double mag_candidate_std_ut = 20.0;
  // The turning test: the field in the gyro-fixed frame I against its mean over
  // mag_turn_window_s; the squared difference over its modelled variance, per axis and
  // low-passed over 50 ms, above mag_turn_nis_threshold means the field turns against the gyro.
  double mag_turn_window_s = 0.25;      // (0, 10]
  double mag_turn_nis_threshold = 5.0;  // > 1
  // Heading update. Std floor of the heading measurement, rad, added to what the field model
  // says (noise, model error and hard-iron uncertainty over the horizontal field); > 0.
  double mag_heading_noise_rad = 0.6;
  // A field is disturbed when its norm differs from the reference by more than this
  // fraction, or its dip by more than mag_dip_threshold_rad. (0, 1], (0, π/2].
  double mag_norm_threshold = 0.1;
  double mag_dip_threshold_rad = 10.0 * 3.14159265358979323846 / 180.0;
  // Norm and dip are low-passed with this time constant before the tests, so that sensor
  // noise alone does not trip them, s. [0, 10]
  double mag_test_lowpass_s = 0.05;
  // After a disturbance, the field must pass the tests this long before it is used again:
  // a field that passes only now and then is still disturbed. [0, 60]
  double mag_settle_s = 0.3;
  // A new field (a magnet that stays, a room whose field differs) becomes the reference once
  // it has stayed consistent with the gyro (the turning test) through mag_new_field_s of
  // motion faster than the minimum rate.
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
  // What "heading 0" means as the online hard iron is refined (robust_ukf_mag.cpp).
  //  kMagneticNorth: the corrected field's north, so the world becomes true ENU (an absolute
  //    reference compares with it);
  //  kInitialHeading: the heading the world had when the reference field was taken, so a
  //    frame fixed from the output early on (the tracker's T-pose G) stays valid.
  enum class HeadingReference { kMagneticNorth, kInitialHeading };
  HeadingReference heading_reference = HeadingReference::kMagneticNorth;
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
  // Magnetometer (robust_ukf_mag.cpp): the hard-iron fits and their estimate in use.
  RecursiveSphereFit mag_fit{};
  RecursiveSphereFit mag_candidate_fit{};  // a new hard iron under test while distrusted
  double mag_candidate_fit_s = 0.0;        // motion the candidate fit has seen, s
  double mag_norm_initial_ut = 0.0;        // the first reading's strength: the fits' radius prior
  int mag_fit_countdown = 0;               // readings until the next solve
  Eigen::Vector3d mag_hard_iron_ut = Eigen::Vector3d::Zero();  // sensor frame
  Eigen::Matrix3d mag_hard_iron_covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mag_field_inertial_lp_ut = Eigen::Vector3d::Zero();  // the turning test's mean, in I
  Eigen::Vector3d mag_field_inertial_ref_ut = Eigen::Vector3d::Zero(); // the last trusted field, in I
  Eigen::Quaterniond mag_ref_q_inertial_from_sensor = Eigen::Quaterniond::Identity();  // the attitude then
  double mag_turn_stat_lp = 1.0;
  double mag_noise_var_ut2 = 0.0;  // the turning test's variances, learned (learnTurnNoise)
  double mag_model_var_ut2 = 0.0;
  Eigen::Matrix2d mag_noise_information = Eigen::Matrix2d::Zero();  // their fit's data
  Eigen::Vector2d mag_noise_moment = Eigen::Vector2d::Zero();
  double mag_distrusted_s = 0.0;    // since the field was last trusted
  double mag_candidate_s = 0.0;     // time in motion a distrusted field has stayed steady
  double mag_heading_ref_rad = 0.0;  // heading of the reference field in the world frame
  // The reading and attitude the reference was taken from (its heading follows the hard iron).
  Eigen::Quaterniond mag_anchor_q_world_from_sensor = Eigen::Quaterniond::Identity();
  Eigen::Vector3d mag_anchor_sensor_ut = Eigen::Vector3d::Zero();
  double mag_norm_ref = 0.0;
  double mag_dip_ref_rad = 0.0;
  double mag_norm_lp = 0.0;       // low-passed field norm and dip under test
  double mag_dip_lp_rad = 0.0;
  double mag_consistent_s = 0.0;  // time since the field last failed a test
  // Rest detection.
  Eigen::Vector3d rest_gyro_lp_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_accel_lp_mps2 = Eigen::Vector3d::Zero();
  double rest_s = 0.0;

  SampleClock clock{};
  RejectionCounts rejections{};
  std::uint64_t mag_disturbed = 0;   // samples whose field was rejected (turning/norm/dip/gate)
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
  // The state's δθ is in the world (ENU); orientation() is in the output frame, so it turns.
  std::optional<Eigen::Matrix3d> attitudeCovariance() const override {
    if (!state_.initialized) return std::nullopt;
    const Eigen::Matrix3d r_output_from_world = state_.q_output_from_world.toRotationMatrix();
    return r_output_from_world * state_.covariance.topLeftCorner<3, 3>() * r_output_from_world.transpose();
  }

  void predict(const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s);
  void correctAccel(const Eigen::Vector3d& accel_sensor_mps2, double dt_s);
  void correctMag(const Eigen::Vector3d& mag_sensor, const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s);
  void correctRest(const Eigen::Vector3d& gyro_sensor_rad_s, const Eigen::Vector3d& accel_sensor_mps2, double dt_s);

 private:
  void initialize(const ImuSample& sample);
  // robust_ukf_mag.cpp
  void initializeMagModel(const Eigen::Vector3d& mag_sensor_ut);
  void learnTurnNoise(double departure_sq_per_axis, double turned_rad, double dt_s);
  double fitReadingStd() const;
  // Adds a reading to a hard-iron fit (forgetting with memory_s) and, every few readings,
  // solves it from a prior of zero with prior_std_ut: the estimate if the sphere holds.
  std::optional<RecursiveSphereFit::Estimate> feedFit(RecursiveSphereFit& fit, const Eigen::Vector3d& mag_sensor_ut,
                                                      double memory_s, double prior_std_ut, double dt_s);
  void fitHardIron(const Eigen::Vector3d& mag_sensor_ut, double rate_rad_s, double dt_s);
  void fitCandidateHardIron(const Eigen::Vector3d& mag_sensor_ut, double rate_rad_s, double dt_s);
  void useHardIron(const RecursiveSphereFit::Estimate& estimate, const Eigen::Vector3d& mag_sensor_ut);
  void adoptField(const Eigen::Vector3d& mag_sensor_ut);
  void updateHeading(const Eigen::Vector3d& mag_sensor_ut);
  void repairCovariance();
  void monitorDivergence(double dt_s);
  void reinitialiseAfterDivergence(const ImuSample& sample);

  RobustUkfParams params_;
  ukf::SigmaWeights<3> attitude_weights_;  // 3-D marginals: gyro bias (predict), attitude (accel)
  RobustUkfState state_;
  RobustUkfDiagnostics diagnostics_;
};

}  // namespace armtracker
