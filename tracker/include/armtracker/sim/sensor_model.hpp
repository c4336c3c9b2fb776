#pragma once
// Sensor model for the simulator: a UM7-class 9-axis IMU on the upper arm sampled at
// rate_hz, and the elbow potentiometer read by the Wixel's 12-bit ADC.
//
// Where the figures come from. The UM7 carries an InvenSense MPU-6000-class gyro/accelerometer
// and an HMC5883L-class magnetometer; its raw registers are the parts' 16-bit counts. The
// full-scale ranges and LSB sizes below are those parts' datasheet tables (gyro FS ±2000 °/s:
// 16.4 LSB per °/s; accelerometer FS ±8 g: 4096 LSB per g; magnetometer gain 1090 LSB per
// gauss = 100 µT). Noise densities are datasheet typicals; bias, scale and misalignment are
// what remains after the UM7's own calibration, kept at the pessimistic end.
//
// Frames. Truth is the upper-arm (bone) frame of arm_motion.hpp. The IMU frame ("sensor") is
// the bone frame turned by a small mounting rotation q_upperarm_from_imu (random axis, angle
// mounting_error_deg): a strap never sits exactly along the bone, so a T-pose initialisation
// makes q_G_from_imu, not q_G_from_upperarm, the identity. Gravity is −z in G.
//
// Not modelled: Earth's rotation (7.3e-5 rad/s, far below the gyro noise over a recording),
// temperature drift, the sensors' internal low-pass filters, sample-time jitter and dropouts,
// the magnetometer's lower output rate (every IMU sample gets a fresh magnetometer reading),
// soft-tissue motion of the strap beyond the fixed mounting and contact angle, and any motion
// of the shoulder joint centre but the trunk's sway (arm_motion.hpp, setTrunkSway: the
// accelerometer feels it, the gyro turns with it): the shoulder girdle's own motion (a shrug,
// protraction) is not modelled.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "armtracker/tracking/arm_recording.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sensors/imu_sample.hpp"
#include "armtracker/sim/arm_motion.hpp"

namespace armtracker::sim {

// A magnetic disturbance (a steel table, a phone brought near): a field added in G over
// [start_s, start_s + duration_s), weighted by weight(t): it rises over the first ramp_s by a
// raised cosine (1 − cos(π·s))/2, s = (t − start_s)/ramp_s, is whole in between and falls the
// same way over the last ramp_s, so with ramp_s > 0 the field has no step (an object moved
// near and away). ramp_s = 0 is a step on and off.
struct MagDisturbance {
  double start_s = 0.0;     // start time, s; any finite value
  // Length from the start of the rise to the end of the fall, s; [0, 1e9], or kStays.
  double duration_s = 0.0;
  Eigen::Vector3d field_G_ut = Eigen::Vector3d::Zero();  // added field in G, µT; each component [−1e4, 1e4]
  // Rise and fall time, s. Default 0 (a step). Range [0, duration_s / 2]; with kStays [0, 1e9].
  double ramp_s = 0.0;

  // duration_s of a disturbance that stays to the end of the run (it rises, never falls).
  static constexpr double kStays = std::numeric_limits<double>::infinity();
  bool stays() const { return duration_s == kStays; }
  // When the added field is gone, s: start_s + duration_s (∞ when it stays).
  double end_s() const { return start_s + duration_s; }
  // The fraction of field_G_ut present at t, [0, 1] (header comment).
  double weight(double t_s) const;
  // Throws std::invalid_argument as "NAME.FIELD = VALUE UNIT, expected …", NAME = `name`.
  void validate(std::string_view name) const;
};

// A disturbance that turns the field's heading while keeping its norm nearly constant, as a
// steel object beside the arm does: an added field of `magnitude_ut` (µT; its sign picks the
// side) along z_G × earth_field_G_ut, which is horizontal and perpendicular to the earth's
// field. The horizontal field then turns by atan(magnitude / |horizontal part|) about z_G
// and the norm grows only to second order, by the factor √(1 + (magnitude / |earth field|)²)
// (4.8 % at 15 µT on a 48 µT field). earth_field_G_ut must have a horizontal part.
MagDisturbance headingTurningDisturbance(const Eigen::Vector3d& earth_field_G_ut, double magnitude_ut,
                                         double start_s, double duration_s, double ramp_s);

struct SensorModelParams {
  // Output rate, Hz. Default 100 (the paper's UM7 rate). Range (0, 10000].
  double rate_hz = 100.0;
  // Angle of the IMU mounting error q_upperarm_from_imu, degrees; its axis is random per seed.
  // Default 2° (a strap placed with care). Range [0, 45]. 0 = IMU frame equals bone frame.
  double mounting_error_deg = 2.0;
  // IMU position along the upper arm from the shoulder, as a fraction of l_u (the
  // accelerometer's lever arm). Default 0.6 (mid upper arm). Range [0, 1].
  double imu_lever_fraction = 0.6;
  // The case sits on the skin, not on the bone: its centre is this far out from the humerus's
  // axis, m, in the direction its z_IMU (the case normal; the paper aligns it with the hinge,
  // so the case is on the lateral upper arm) points away from the bone. Default 0.045 (a
  // mid-upper-arm radius of ~4 cm plus half the case). Range [0, 0.2].
  double imu_radial_offset_m = 0.045;
  // Where the case touches the arm differs from where its normal points: soft tissue and the
  // case's curved bottom let it rock. The radial offset is turned about the bone axis by an
  // angle uniform in ±this, degrees, per seed. Default 3. Range [0, 45].
  double imu_contact_angle_deg = 3.0;

  // --- gyroscope ---
  // White rate noise density (angle random walk), °/s/√Hz; per-sample std = density·√rate_hz.
  // Default 0.005 (MPU-6000 typical). Range [0, 1].
  double gyro_noise_density_deg_s_rthz = 0.005;
  // Bias random walk, °/s/√s: the bias drifts by this std after 1 s. Default 0.002 (a few
  // hundredths of °/s over a minute). Range [0, 1].
  double gyro_bias_random_walk_deg_s_rts = 0.002;
  // Turn-on bias: each axis uniform in ±this, °/s, per seed. Default 1 (residual after the
  // UM7's zero-rate calibration; the raw part is ±20 °/s). Range [0, 50].
  double gyro_turn_on_bias_deg_s = 1.0;
  // Scale-factor error: each axis uniform in ±this, fraction. Default 0.005 (0.5 %).
  // Range [0, 0.2].
  double gyro_scale_error = 0.005;
  // Cross-axis misalignment: each off-diagonal term uniform in ±this, degrees. Default 0.3.
  // Range [0, 10].
  double gyro_misalignment_deg = 0.3;
  // Quantisation step, °/s per LSB. Default 1/16.4 (±2000 °/s range). Range [0, 1].
  double gyro_lsb_deg_s = 1.0 / 16.4;
  // Round to whole LSBs. Default true; false for an ideal, continuous reading.
  bool gyro_quantise = true;
  // Saturation, °/s: readings clip at ±this. Default 2000 (UM7 range). Range (0, 1e4].
  double gyro_range_deg_s = 2000.0;

  // --- accelerometer ---
  // White noise density, m/s²/√Hz. Default 0.0039 (400 µg/√Hz, MPU-6000 typical). Range [0, 1].
  double accel_noise_density_mps2_rthz = 400e-6 * 9.80665;
  // Bias random walk, m/s²/√s. Default 1e-4. Range [0, 1].
  double accel_bias_random_walk_mps2_rts = 1e-4;
  // Turn-on bias: each axis uniform in ±this, m/s², per seed. Default 0.1 (~10 mg after the
  // UM7's calibration; the raw part is ±60 mg). Range [0, 5].
  double accel_turn_on_bias_mps2 = 0.1;
  // Scale-factor error, each axis uniform in ±this, fraction. Default 0.005. Range [0, 0.2].
  double accel_scale_error = 0.005;
  // Cross-axis misalignment, off-diagonal terms uniform in ±this, degrees. Default 0.3.
  // Range [0, 10].
  double accel_misalignment_deg = 0.3;
  // Quantisation step, m/s² per LSB. Default g/4096 (±8 g range). Range [0, 1].
  double accel_lsb_mps2 = 9.80665 / 4096.0;
  bool accel_quantise = true;
  // Saturation, m/s². Default 8 g (UM7 range). Range (0, 2000].
  double accel_range_mps2 = 8.0 * 9.80665;

  // --- magnetometer ---
  // Local field magnitude, µT. Default 48 (mid-latitude Europe/Asia). Range (0, 100].
  double mag_field_ut = 48.0;
  // Inclination (dip) below the horizontal, degrees. Default 60 (northern mid-latitude, field
  // points down). Range [−90, 90].
  double mag_dip_deg = 60.0;
  // Heading of magnetic north in G: the angle ψ about +z_G with Rz(ψ)·(0, 1, 0) = north
  // (so3::headingAboutUp's convention), degrees. Default 30 (the T-pose faces anywhere).
  // Range [−360, 360].
  double mag_north_heading_deg = 30.0;
  // Residual hard iron: a constant sensor-frame offset of this norm, random direction per
  // seed, µT. Default 1. Range [0, 100].
  double mag_hard_iron_ut = 1.0;
  // Residual soft iron: a symmetric matrix I + E with entries of E uniform in ±this, fraction.
  // Default 0.01. Range [0, 0.3].
  double mag_soft_iron = 0.01;
  // White noise per sample, µT std. Default 0.2 (HMC5883L ~2 mG). Range [0, 50].
  double mag_noise_ut = 0.2;
  // Quantisation step, µT per LSB. Default 100/1090 (gain 1090 LSB/G). Range [0, 10].
  double mag_lsb_ut = 100.0 / 1090.0;
  bool mag_quantise = true;
  // Saturation, µT. Default 130 (±1.3 G at that gain). Range (0, 2000].
  double mag_range_ut = 130.0;
  // Disturbance episodes; default none.
  std::vector<MagDisturbance> mag_disturbances;

  // --- elbow potentiometer on the Wixel ADC (calibration/potentiometer.hpp) ---
  // Reading at true elbow angle 0 (straight arm), counts. Default 300. Range [0, 2047].
  double pot_offset_counts = 300.0;
  // Slope, counts per rad; negative when counts fall with flexion. Default 391 (a 300°
  // single-turn pot spread over the ADC's 0–2047, 3.3 V). Range [−2000, 2000], not 0.
  double pot_gain_counts_per_rad = 391.0;
  // Largest ADC reading, counts: readings clip to [0, this]. Default 2047 (12-bit,
  // single-ended: Wixel SDK adcRead()). Range (0, 65535].
  double pot_max_counts = 2047.0;
  // Nonlinearity: the peak deviation from the straight line through the ends of the elbow
  // range [0, 150°], counts, shaped as a cubic u(1−u)(1−2u) (u = angle/150°) scaled so its
  // peak is this. Default 8 (≈1.2°, a carbon-track pot's ±0.5 % of span). Range [−200, 200].
  double pot_nonlinearity_counts = 8.0;
  // ADC + wiper noise per sample, counts std. Default 1.5. Range [0, 100].
  double pot_noise_counts = 1.5;
  // Tilt between the pot's shaft and the true elbow hinge, degrees. The pot reads the angle
  // of the forearm direction projected onto the plane normal to its shaft; a tilt δ about the
  // upper arm's x axis gives atan2(sin θ cos δ, cos θ), a cosine-like error below δ²/2·sin 2θ.
  // Default 3. Range [0, 30].
  double pot_axis_tilt_deg = 3.0;
  // Direction of that tilt: the axis in the upper arm's x–y plane the shaft is tilted about,
  // angle from +x toward +y, degrees. Default 0 (the holder rolls about the upper arm).
  // Range [−360, 360].
  double pot_tilt_azimuth_deg = 0.0;

  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;

  // Every error source off: noise, biases, scale, misalignment, quantisation, mounting and
  // contact angle, hard and soft iron, nonlinearity, tilt (saturation, clipping and the
  // case's geometry — lever fraction, radial offset — stay). For tests.
  static SensorModelParams ideal();
};

struct SimTruth {
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();  // bone orientation
  Eigen::Quaterniond q_G_from_imu = Eigen::Quaterniond::Identity();       // incl. mounting
  double elbow_rad = 0.0;                                                 // true flexion
  Eigen::Vector3d elbow_G_m = Eigen::Vector3d::Zero();  // armPose, eq. (5)
  Eigen::Vector3d wrist_G_m = Eigen::Vector3d::Zero();  // armPose, eq. (6)
  Eigen::Vector3d gyro_bias_sensor_rad_s = Eigen::Vector3d::Zero();  // bias at this sample
};

struct SimSample {
  double t_s = 0.0;
  ImuSample imu;    // sensor frame: gyro rad/s, accel m/s², mag µT; imu.t_s = t_s
  int pot_raw = 0;  // ADC counts, [0, pot_max_counts]; the tracker must calibrate it
  SimTruth truth;
};

// One sensor instance worn through a run, sample by sample: what simulate() does in a loop,
// for a source that decides the motion as it goes (a simulated person following cues,
// pipeline/sample_source.hpp). The seed draws the instance (mounting, turn-on biases, scale,
// misalignment, iron, the case's contact angle); then every sample() draws its noise and
// steps the bias random walks, in a fixed order, so one seed and one sequence of calls give
// identical readings. The constructor validates params and geometry (throws
// std::invalid_argument).
class SensorSimulator {
 public:
  SensorSimulator(const SensorModelParams& params, const ArmGeometry& geometry, unsigned seed);
  ~SensorSimulator();
  SensorSimulator(SensorSimulator&&) noexcept;
  SensorSimulator& operator=(SensorSimulator&&) noexcept;
  // The reading at t_s of `trajectory`. The gyro reports the mean rate over the interval
  // [t_s − 1/rate_hz, t_s] of the same trajectory, so a trajectory that takes over from
  // another one must agree with it there (start from its pose, at rest); `first` (the first
  // sample of a run, no interval behind it) reports the instantaneous rate instead.
  SimSample sample(const ArmTrajectory& trajectory, double t_s, bool first);
  const SensorModelParams& params() const { return params_; }

 private:
  SensorModelParams params_;
  ArmGeometry geometry_;
  struct Instance;
  std::unique_ptr<Instance> instance_;  // the drawn errors and the noise state (keeps <random> out of the header)
};

// Samples at t = k / rate_hz for k = 0, 1, … while t ≤ duration_s. The trajectory's elbow angle
// is the truth; the IMU sits at imu_lever_fraction·l_u along the upper arm and
// imu_radial_offset_m out from it. The seed draws the
// sensor instance (mounting, turn-on biases, scale, misalignment, iron) and every noise sample
// (std::mt19937): same seed → identical output. Validates params and geometry (throws
// std::invalid_argument); duration_s must be finite and ≥ 0.
std::vector<SimSample> simulate(const ArmTrajectory& trajectory, const SensorModelParams& params,
                                const ArmGeometry& geometry, double duration_s, unsigned seed);

// The specific force at the IMU's mounting point in G, m/s²: the point's acceleration
// d²/dt²(s(t) + R(t)·r) (central difference, h = 1e-3 s, error ~1e-5 m/s² for rapid motions)
// minus gravity (−g z_G). r = lever_upperarm_m in the upper-arm frame, s the shoulder's
// position (trajectory.shoulder_G_m: zero unless the trunk sways).
Eigen::Vector3d specificForce_G_mps2(const ArmTrajectory& trajectory, const Eigen::Vector3d& lever_upperarm_m,
                                     double t_s);

// The samples as a recording in the project's format (readings, pot_raw and the truth), as
// `armtracker simulate` writes it and the tracking reads it.
ArmRecording toRecording(const std::vector<SimSample>& samples);

// The earth's field in G, µT: mag_field_ut at mag_dip_deg below the horizontal, its
// horizontal part toward mag_north_heading_deg (the fields' comments).
Eigen::Vector3d earthField_G_ut(const SensorModelParams& params);

// Counts the potentiometer would read with noise off (before rounding and clipping).
double potentiometerCountsNoiseFree(const SensorModelParams& params, double elbow_rad);

}  // namespace armtracker::sim
