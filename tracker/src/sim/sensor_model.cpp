#include "armtracker/sim/sensor_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "armtracker/sim/range_check.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker::sim {

namespace {

// One sensor's fixed errors: reading = matrix · truth + bias.
struct AxisErrors {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
};

class Draws {
 public:
  explicit Draws(unsigned seed) : rng_(seed) {}
  double uniform() { return uniform_(rng_); }  // [−1, 1)
  double normal() { return normal_(rng_); }    // N(0, 1)
  Eigen::Vector3d uniform3() {
    const double x = uniform();
    const double y = uniform();
    return {x, y, uniform()};
  }
  Eigen::Vector3d normal3() {
    const double x = normal();
    const double y = normal();
    return {x, y, normal()};
  }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

AxisErrors drawAxisErrors(Draws& draws, double turn_on_bias, double scale_error, double misalignment_rad) {
  AxisErrors errors;
  errors.bias = turn_on_bias * draws.uniform3();
  const Eigen::Vector3d scale = scale_error * draws.uniform3();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      errors.matrix(i, j) = i == j ? 1.0 + scale(i) : misalignment_rad * draws.uniform();
    }
  }
  return errors;
}

Eigen::Vector3d randomUnit(Draws& draws) {
  Eigen::Vector3d v = draws.normal3();
  // A zero draw has probability 0; fall back to +x so the result stays finite regardless.
  return v.norm() > 0.0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitX();
}

double quantise(double value, double lsb, bool enabled) {
  return enabled && lsb > 0.0 ? std::round(value / lsb) * lsb : value;
}

Eigen::Vector3d finishReading(const Eigen::Vector3d& value, double lsb, bool enabled, double range) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out(i) = std::clamp(quantise(value(i), lsb, enabled), -range, range);
  return out;
}

Eigen::Vector3d rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) { return q * v; }

}  // namespace

void SensorModelParams::validate() const {
  requireFiniteIn("SensorModelParams", "rate_hz", rate_hz, 0.0, 1e4, "Hz", true);
  requireFiniteIn("SensorModelParams", "mounting_error_deg", mounting_error_deg, 0.0, 45.0, "deg");
  requireFiniteIn("SensorModelParams", "imu_lever_fraction", imu_lever_fraction, 0.0, 1.0, "");
  requireFiniteIn("SensorModelParams", "imu_radial_offset_m", imu_radial_offset_m, 0.0, 0.2, "m");
  requireFiniteIn("SensorModelParams", "imu_contact_angle_deg", imu_contact_angle_deg, 0.0, 45.0, "deg");
  requireFiniteIn("SensorModelParams", "gyro_noise_density_deg_s_rthz", gyro_noise_density_deg_s_rthz, 0.0, 1.0, "deg/s/sqrt(Hz)");
  requireFiniteIn("SensorModelParams", "gyro_bias_random_walk_deg_s_rts", gyro_bias_random_walk_deg_s_rts, 0.0, 1.0, "deg/s/sqrt(s)");
  requireFiniteIn("SensorModelParams", "gyro_turn_on_bias_deg_s", gyro_turn_on_bias_deg_s, 0.0, 50.0, "deg/s");
  requireFiniteIn("SensorModelParams", "gyro_scale_error", gyro_scale_error, 0.0, 0.2, "");
  requireFiniteIn("SensorModelParams", "gyro_misalignment_deg", gyro_misalignment_deg, 0.0, 10.0, "deg");
  requireFiniteIn("SensorModelParams", "gyro_lsb_deg_s", gyro_lsb_deg_s, 0.0, 1.0, "deg/s");
  requireFiniteIn("SensorModelParams", "gyro_range_deg_s", gyro_range_deg_s, 0.0, 1e4, "deg/s", true);
  requireFiniteIn("SensorModelParams", "accel_noise_density_mps2_rthz", accel_noise_density_mps2_rthz, 0.0, 1.0, "m/s^2/sqrt(Hz)");
  requireFiniteIn("SensorModelParams", "accel_bias_random_walk_mps2_rts", accel_bias_random_walk_mps2_rts, 0.0, 1.0, "m/s^2/sqrt(s)");
  requireFiniteIn("SensorModelParams", "accel_turn_on_bias_mps2", accel_turn_on_bias_mps2, 0.0, 5.0, "m/s^2");
  requireFiniteIn("SensorModelParams", "accel_scale_error", accel_scale_error, 0.0, 0.2, "");
  requireFiniteIn("SensorModelParams", "accel_misalignment_deg", accel_misalignment_deg, 0.0, 10.0, "deg");
  requireFiniteIn("SensorModelParams", "accel_lsb_mps2", accel_lsb_mps2, 0.0, 1.0, "m/s^2");
  requireFiniteIn("SensorModelParams", "accel_range_mps2", accel_range_mps2, 0.0, 2000.0, "m/s^2", true);
  requireFiniteIn("SensorModelParams", "mag_field_ut", mag_field_ut, 0.0, 100.0, "uT", true);
  requireFiniteIn("SensorModelParams", "mag_dip_deg", mag_dip_deg, -90.0, 90.0, "deg");
  requireFiniteIn("SensorModelParams", "mag_north_heading_deg", mag_north_heading_deg, -360.0, 360.0, "deg");
  requireFiniteIn("SensorModelParams", "mag_hard_iron_ut", mag_hard_iron_ut, 0.0, 100.0, "uT");
  requireFiniteIn("SensorModelParams", "mag_soft_iron", mag_soft_iron, 0.0, 0.3, "");
  requireFiniteIn("SensorModelParams", "mag_noise_ut", mag_noise_ut, 0.0, 50.0, "uT");
  requireFiniteIn("SensorModelParams", "mag_lsb_ut", mag_lsb_ut, 0.0, 10.0, "uT");
  requireFiniteIn("SensorModelParams", "mag_range_ut", mag_range_ut, 0.0, 2000.0, "uT", true);
  for (std::size_t i = 0; i < mag_disturbances.size(); ++i) {
    mag_disturbances[i].validate("SensorModelParams.mag_disturbances[" + std::to_string(i) + "]");
  }
  requireFiniteIn("SensorModelParams", "pot_max_counts", pot_max_counts, 0.0, 65535.0, "counts", true);
  requireFiniteIn("SensorModelParams", "pot_offset_counts", pot_offset_counts, 0.0, pot_max_counts, "counts");
  requireFiniteIn("SensorModelParams", "pot_gain_counts_per_rad", pot_gain_counts_per_rad, -2000.0, 2000.0, "counts/rad");
  if (pot_gain_counts_per_rad == 0.0) {
    throw std::invalid_argument("SensorModelParams.pot_gain_counts_per_rad = 0 counts/rad, expected a non-zero "
                                "value in [-2000, 2000] counts/rad");
  }
  requireFiniteIn("SensorModelParams", "pot_nonlinearity_counts", pot_nonlinearity_counts, -200.0, 200.0, "counts");
  requireFiniteIn("SensorModelParams", "pot_noise_counts", pot_noise_counts, 0.0, 100.0, "counts");
  requireFiniteIn("SensorModelParams", "pot_axis_tilt_deg", pot_axis_tilt_deg, 0.0, 30.0, "deg");
  requireFiniteIn("SensorModelParams", "pot_tilt_azimuth_deg", pot_tilt_azimuth_deg, -360.0, 360.0, "deg");
}

double MagDisturbance::weight(double t_s) const {
  if (!(t_s >= start_s && t_s < end_s())) return 0.0;
  if (ramp_s <= 0.0) return 1.0;
  const auto raisedCosine = [](double s) { return 0.5 * (1.0 - std::cos(kPi * std::min(1.0, s))); };
  const double rise = raisedCosine((t_s - start_s) / ramp_s);
  return stays() ? rise : std::min(rise, raisedCosine((end_s() - t_s) / ramp_s));
}

void MagDisturbance::validate(std::string_view name) const {
  requireFiniteIn(name, "start_s", start_s, -1e9, 1e9, "s");
  if (!stays()) requireFiniteIn(name, "duration_s", duration_s, 0.0, 1e9, "s");
  for (int k = 0; k < 3; ++k) requireFiniteIn(name, "field_G_ut", field_G_ut(k), -1e4, 1e4, "uT");
  requireFiniteIn(name, "ramp_s", ramp_s, 0.0, stays() ? 1e9 : 0.5 * duration_s, "s");
}

MagDisturbance headingTurningDisturbance(const Eigen::Vector3d& earth_field_G_ut, double magnitude_ut,
                                         double start_s, double duration_s, double ramp_s) {
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(earth_field_G_ut);
  assert(across.norm() > 0.0);
  MagDisturbance disturbance;
  disturbance.start_s = start_s;
  disturbance.duration_s = duration_s;
  disturbance.ramp_s = ramp_s;
  disturbance.field_G_ut = magnitude_ut * across.normalized();
  return disturbance;
}

Eigen::Vector3d earthField_G_ut(const SensorModelParams& params) {
  const double dip_rad = params.mag_dip_deg * kRadPerDeg;
  const double heading_rad = params.mag_north_heading_deg * kRadPerDeg;
  return params.mag_field_ut * Eigen::Vector3d(-std::sin(heading_rad) * std::cos(dip_rad),
                                               std::cos(heading_rad) * std::cos(dip_rad), -std::sin(dip_rad));
}

SensorModelParams SensorModelParams::ideal() {
  SensorModelParams params;
  params.mounting_error_deg = 0.0;
  params.imu_contact_angle_deg = 0.0;
  params.gyro_noise_density_deg_s_rthz = 0.0;
  params.gyro_bias_random_walk_deg_s_rts = 0.0;
  params.gyro_turn_on_bias_deg_s = 0.0;
  params.gyro_scale_error = 0.0;
  params.gyro_misalignment_deg = 0.0;
  params.gyro_quantise = false;
  params.accel_noise_density_mps2_rthz = 0.0;
  params.accel_bias_random_walk_mps2_rts = 0.0;
  params.accel_turn_on_bias_mps2 = 0.0;
  params.accel_scale_error = 0.0;
  params.accel_misalignment_deg = 0.0;
  params.accel_quantise = false;
  params.mag_hard_iron_ut = 0.0;
  params.mag_soft_iron = 0.0;
  params.mag_noise_ut = 0.0;
  params.mag_quantise = false;
  params.pot_nonlinearity_counts = 0.0;
  params.pot_noise_counts = 0.0;
  params.pot_axis_tilt_deg = 0.0;
  return params;
}

Eigen::Vector3d specificForce_G_mps2(const ArmTrajectory& trajectory, const Eigen::Vector3d& lever_upperarm_m,
                                     double t_s) {
  // h = 1e-3 s: truncation h²/12·|p⁗| ≈ 1e-5 m/s² at 8 rad/s, rounding eps·|p|/h² ≈ 1e-10.
  constexpr double kStepS = 1e-3;
  const auto point_G_m = [&](double t) {
    return Eigen::Vector3d(trajectory.shoulder_G_m(t) + rotate(trajectory.q_G_from_upperarm(t), lever_upperarm_m));
  };
  const Eigen::Vector3d p_before = point_G_m(t_s - kStepS);
  const Eigen::Vector3d p_now = point_G_m(t_s);
  const Eigen::Vector3d p_after = point_G_m(t_s + kStepS);
  const Eigen::Vector3d accel_G_mps2 = (p_after - 2.0 * p_now + p_before) / (kStepS * kStepS);
  // Specific force = acceleration − gravity, gravity = −g z_G.
  return accel_G_mps2 + Eigen::Vector3d(0.0, 0.0, kStandardGravityMps2);
}

double potentiometerCountsNoiseFree(const SensorModelParams& params, double elbow_rad) {
  // The pot's shaft: z_upperarm tilted by pot_axis_tilt_deg about an axis in the x–y plane.
  const double azimuth_rad = params.pot_tilt_azimuth_deg * kRadPerDeg;
  const Eigen::Vector3d tilt_axis(std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0);
  const Eigen::Vector3d shaft =
      Eigen::AngleAxisd(params.pot_axis_tilt_deg * kRadPerDeg, tilt_axis) * Eigen::Vector3d::UnitZ();
  // Forearm direction in the upper-arm frame (right arm, arm_kinematics.hpp), and the reference
  // (straight arm), both projected onto the plane normal to the shaft.
  const Eigen::Vector3d forearm(std::cos(elbow_rad), std::sin(elbow_rad), 0.0);
  const Eigen::Vector3d reference = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d forearm_p = forearm - forearm.dot(shaft) * shaft;
  const Eigen::Vector3d reference_p = reference - reference.dot(shaft) * shaft;
  const double pot_angle_rad = std::atan2(shaft.dot(reference_p.cross(forearm_p)), reference_p.dot(forearm_p));

  // Cubic bow through the ends of the elbow range, peak |·| = 1: max of u(1−u)(1−2u) on
  // [0, 1] is √3/18 at u = (3 − √3)/6.
  const double u = pot_angle_rad / kElbowMaxRad;
  const double bow = u * (1.0 - u) * (1.0 - 2.0 * u) * 18.0 / std::sqrt(3.0);
  return params.pot_offset_counts + params.pot_gain_counts_per_rad * pot_angle_rad +
         params.pot_nonlinearity_counts * bow;
}

struct SensorSimulator::Instance {
  explicit Instance(unsigned seed) : draws(seed) {}
  Draws draws;
  Eigen::Quaterniond q_upperarm_from_imu = Eigen::Quaterniond::Identity();
  AxisErrors gyro, accel;
  Eigen::Vector3d hard_iron_ut = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  Eigen::Vector3d lever_upperarm_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_G_ut = Eigen::Vector3d::Zero();
  // Coefficients: discrete white-noise std = density·√rate; random-walk step std = rw·√dt.
  double dt_s = 0.0, gyro_noise_rad_s = 0.0, gyro_walk_rad_s = 0.0, accel_noise_mps2 = 0.0, accel_walk_mps2 = 0.0;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
};

SensorSimulator::SensorSimulator(const SensorModelParams& params, const ArmGeometry& geometry, unsigned seed)
    : params_(params), geometry_(geometry) {
  params_.validate();
  geometry_.validate();
  instance_ = std::make_unique<Instance>(seed);
  Instance& in = *instance_;

  // The sensor instance, drawn in a fixed order so that one seed gives one instance.
  Draws& draws = in.draws;
  const Eigen::Vector3d mounting_axis = randomUnit(draws);
  in.q_upperarm_from_imu = so3::exp(params.mounting_error_deg * kRadPerDeg * mounting_axis);
  in.gyro = drawAxisErrors(draws, params.gyro_turn_on_bias_deg_s * kRadPerDeg, params.gyro_scale_error,
                           params.gyro_misalignment_deg * kRadPerDeg);
  in.accel = drawAxisErrors(draws, params.accel_turn_on_bias_mps2, params.accel_scale_error,
                            params.accel_misalignment_deg * kRadPerDeg);
  in.hard_iron_ut = params.mag_hard_iron_ut * randomUnit(draws);
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const double e = params.mag_soft_iron * draws.uniform();
      in.soft_iron(i, j) += e;
      if (i != j) in.soft_iron(j, i) += e;
    }
  }

  in.dt_s = 1.0 / params.rate_hz;
  in.gyro_noise_rad_s = params.gyro_noise_density_deg_s_rthz * kRadPerDeg * std::sqrt(params.rate_hz);
  in.gyro_walk_rad_s = params.gyro_bias_random_walk_deg_s_rts * kRadPerDeg * std::sqrt(in.dt_s);
  in.accel_noise_mps2 = params.accel_noise_density_mps2_rthz * std::sqrt(params.rate_hz);
  in.accel_walk_mps2 = params.accel_bias_random_walk_mps2_rts * std::sqrt(in.dt_s);

  in.field_G_ut = earthField_G_ut(params);

  // The case's position: along the bone, then out from it where its normal z_IMU points
  // (that normal's part across the bone), rocked about the bone by the contact angle. The
  // contact angle has its own stream, so that it left every other draw of a seed unchanged.
  const double axis_sign = geometry.side == ArmSide::kRight ? 1.0 : -1.0;
  Draws contact_draws(seed ^ 0x5bd1e995u);
  const double contact_rad = params.imu_contact_angle_deg * kRadPerDeg * contact_draws.uniform();
  const Eigen::Vector3d normal_upperarm = in.q_upperarm_from_imu * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d radial_upperarm(0.0, normal_upperarm.y(), normal_upperarm.z());
  radial_upperarm = radial_upperarm.norm() > 0.0 ? Eigen::Vector3d(radial_upperarm.normalized()) : Eigen::Vector3d::UnitZ();
  radial_upperarm = Eigen::AngleAxisd(contact_rad, Eigen::Vector3d::UnitX()) * radial_upperarm;
  in.lever_upperarm_m = Eigen::Vector3d(axis_sign * params.imu_lever_fraction * geometry.upper_arm_length_m, 0.0, 0.0) +
                        params.imu_radial_offset_m * radial_upperarm;

  in.gyro_bias_rad_s = in.gyro.bias;
  in.accel_bias_mps2 = in.accel.bias;
}

SensorSimulator::~SensorSimulator() = default;
SensorSimulator::SensorSimulator(SensorSimulator&&) noexcept = default;
SensorSimulator& SensorSimulator::operator=(SensorSimulator&&) noexcept = default;

SimSample SensorSimulator::sample(const ArmTrajectory& trajectory, double t_s, bool first) {
  Instance& in = *instance_;
  const SensorModelParams& params = params_;
  SimSample sample;
  sample.t_s = t_s;
  sample.imu.t_s = t_s;

  const Eigen::Quaterniond q_G_from_upperarm = trajectory.q_G_from_upperarm(t_s).normalized();
  const Eigen::Quaterniond q_G_from_imu = (q_G_from_upperarm * in.q_upperarm_from_imu).normalized();
  const Eigen::Quaterniond q_imu_from_G = q_G_from_imu.conjugate();
  const double elbow_rad = trajectory.elbow_rad(t_s);

  // Noise draws in a fixed order, whether or not their std is 0.
  const Eigen::Vector3d gyro_white = in.draws.normal3();
  const Eigen::Vector3d gyro_step = in.draws.normal3();
  const Eigen::Vector3d accel_white = in.draws.normal3();
  const Eigen::Vector3d accel_step = in.draws.normal3();
  const Eigen::Vector3d mag_white = in.draws.normal3();
  const double pot_white = in.draws.normal();

  // A MEMS gyro's internal low-pass and decimation report, in effect, the mean rate over the
  // sample interval that ends now — its delta angle over dt — not a point sample of a rate
  // that keeps changing; a strapdown step over that interval then integrates it exactly.
  // The very first sample has no interval behind it: the instantaneous rate.
  const Eigen::Vector3d rate_upperarm_rad_s =
      first ? trajectory.angularVelocity_upperarm_rad_s(t_s)
            : so3::log(trajectory.q_G_from_upperarm(t_s - in.dt_s).normalized().conjugate() * q_G_from_upperarm) / in.dt_s;
  const Eigen::Vector3d rate_imu_rad_s = in.q_upperarm_from_imu.conjugate() * rate_upperarm_rad_s;
  const Eigen::Vector3d gyro_reading =
      in.gyro.matrix * rate_imu_rad_s + in.gyro_bias_rad_s + in.gyro_noise_rad_s * gyro_white;
  sample.imu.gyro_sensor_rad_s = finishReading(gyro_reading, params.gyro_lsb_deg_s * kRadPerDeg, params.gyro_quantise,
                                               params.gyro_range_deg_s * kRadPerDeg);

  const Eigen::Vector3d force_imu_mps2 = q_imu_from_G * specificForce_G_mps2(trajectory, in.lever_upperarm_m, t_s);
  const Eigen::Vector3d accel_reading =
      in.accel.matrix * force_imu_mps2 + in.accel_bias_mps2 + in.accel_noise_mps2 * accel_white;
  sample.imu.accel_sensor_mps2 =
      finishReading(accel_reading, params.accel_lsb_mps2, params.accel_quantise, params.accel_range_mps2);

  Eigen::Vector3d total_field_G_ut = in.field_G_ut;
  for (const MagDisturbance& disturbance : params.mag_disturbances) {
    total_field_G_ut += disturbance.weight(t_s) * disturbance.field_G_ut;
  }
  const Eigen::Vector3d mag_reading =
      in.soft_iron * (q_imu_from_G * total_field_G_ut) + in.hard_iron_ut + params.mag_noise_ut * mag_white;
  sample.imu.mag_sensor_ut = finishReading(mag_reading, params.mag_lsb_ut, params.mag_quantise, params.mag_range_ut);

  const double pot_counts = potentiometerCountsNoiseFree(params, elbow_rad) + params.pot_noise_counts * pot_white;
  sample.pot_raw = static_cast<int>(std::clamp(std::round(pot_counts), 0.0, std::floor(params.pot_max_counts)));

  const ArmPose pose = armPose(q_G_from_upperarm, elbow_rad, geometry_);
  sample.truth.q_G_from_upperarm = q_G_from_upperarm;
  sample.truth.q_G_from_imu = q_G_from_imu;
  sample.truth.elbow_rad = elbow_rad;
  sample.truth.elbow_G_m = pose.elbow_world_m;
  sample.truth.wrist_G_m = pose.wrist_world_m;
  sample.truth.gyro_bias_sensor_rad_s = in.gyro_bias_rad_s;

  in.gyro_bias_rad_s += in.gyro_walk_rad_s * gyro_step;
  in.accel_bias_mps2 += in.accel_walk_mps2 * accel_step;
  return sample;
}

std::vector<SimSample> simulate(const ArmTrajectory& trajectory, const SensorModelParams& params,
                                const ArmGeometry& geometry, double duration_s, unsigned seed) {
  SensorSimulator sensors(params, geometry, seed);
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    throw std::invalid_argument("simulate: duration_s = " + shortestNumber(duration_s) +
                                " s, expected a finite value ≥ 0 s");
  }
  const double dt_s = 1.0 / params.rate_hz;
  const auto count = static_cast<std::size_t>(std::floor(duration_s * params.rate_hz + 1e-9)) + 1;
  std::vector<SimSample> samples;
  samples.reserve(count);
  for (std::size_t k = 0; k < count; ++k) samples.push_back(sensors.sample(trajectory, static_cast<double>(k) * dt_s, k == 0));
  return samples;
}

ArmRecording toRecording(const std::vector<SimSample>& samples) {
  ArmRecording out;
  out.samples.reserve(samples.size());
  out.pot_raw.reserve(samples.size());
  out.truth.reserve(samples.size());
  for (const SimSample& s : samples) {
    out.samples.push_back(s.imu);
    out.pot_raw.push_back(s.pot_raw);
    out.truth.push_back({s.truth.q_G_from_upperarm, s.truth.elbow_rad, s.truth.elbow_G_m, s.truth.wrist_G_m});
  }
  return out;
}

}  // namespace armtracker::sim
