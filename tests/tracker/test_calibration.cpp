// Calibration maths: planted errors are recovered within stated tolerances, and every failure
// status is reachable. Noise levels follow the MPU-6000 datasheet (PS-MPU-6000A-00 §6.1–6.2)
// with margin: gyro 0.1 °/s, accelerometer 0.03 m/s² per sample; magnetometer 0.3 µT.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "armtracker/calibration/accelerometer.hpp"
#include "armtracker/calibration/gyro_bias.hpp"
#include "armtracker/calibration/magnetometer.hpp"
#include "armtracker/calibration/potentiometer.hpp"
#include "armtracker/calibration/tpose.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"
#include "support/test_support.hpp"

namespace {

using armtracker::ImuSample;
using armtracker::kPi;
using armtracker::kDegPerRad;
using armtracker::kRadPerDeg;
using armtracker::kStandardGravityMps2;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
namespace cal = armtracker::calibration;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kGyroNoiseRadS = 0.1 * kRadPerDeg;
constexpr double kAccelNoiseMps2 = 0.03;
constexpr double kMagNoiseUt = 0.3;
// Earth field in ENU (µT), mid-latitude: 20 µT north, 43 µT down.
const Vector3d kFieldEnuUt(0.0, 20.0, -43.0);
const Vector3d kGravityUpEnuMps2(0.0, 0.0, kStandardGravityMps2);

Vector3d gaussian3(std::mt19937& rng, double std_dev) {
  std::normal_distribution<double> normal(0.0, std_dev);
  return {normal(rng), normal(rng), normal(rng)};
}

Vector3d randomUnit(std::mt19937& rng) { return gaussian3(rng, 1.0).normalized(); }

// A sensor at rest at q_enu_from_sensor: the gyro reads its bias, the accelerometer +g up and
// the magnetometer the Earth field, each with white noise.
std::vector<ImuSample> stillSamples(std::mt19937& rng, int count, double rate_hz, const Quaterniond& q_enu_from_sensor,
                                    const Vector3d& gyro_bias_rad_s) {
  std::vector<ImuSample> samples(static_cast<std::size_t>(count));
  const Quaterniond q_sensor_from_enu = q_enu_from_sensor.conjugate();
  for (int i = 0; i < count; ++i) {
    ImuSample& sample = samples[static_cast<std::size_t>(i)];
    sample.t_s = i / rate_hz;
    sample.gyro_sensor_rad_s = gyro_bias_rad_s + gaussian3(rng, kGyroNoiseRadS);
    sample.accel_sensor_mps2 = q_sensor_from_enu * kGravityUpEnuMps2 + gaussian3(rng, kAccelNoiseMps2);
    sample.mag_sensor_ut = q_sensor_from_enu * kFieldEnuUt + gaussian3(rng, kMagNoiseUt);
  }
  return samples;
}

const Quaterniond kTableOrientation = Quaterniond::Identity();

// ---------------------------------------------------------------------------------------
// Gyro bias and stillness

TEST_CASE("Calibration: gyro bias and noise are recovered from a still period") {
  const std::uint32_t seed = 20240601;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const Vector3d bias_rad_s = Vector3d(0.8, -1.2, 0.5) * kRadPerDeg;
  const std::vector<ImuSample> samples = stillSamples(rng, 300, 100.0, kTableOrientation, bias_rad_s);

  const cal::GyroBiasResult result = cal::estimateGyroBias(samples);
  REQUIRE(result.status == cal::StillnessStatus::kOk);
  CHECK(result.used_samples == 300);
  CHECK(result.rejected_samples == 0);
  CHECK(result.duration_s == doctest::Approx(2.99).epsilon(1e-12));
  // Std error of a 300-sample mean of 0.1 °/s noise is 0.006 °/s; 0.03 °/s is 5σ.
  CHECK((result.bias_sensor_rad_s - bias_rad_s).cwiseAbs().maxCoeff() < 0.03 * kRadPerDeg);
  // A sample std over 300 samples scatters by σ/√(2N) ≈ 4 %; 15 % is ~3.5σ.
  for (int axis = 0; axis < 3; ++axis) {
    CHECK(result.noise_std_sensor_rad_s[axis] == doctest::Approx(kGyroNoiseRadS).epsilon(0.15));
  }
}

TEST_CASE("Calibration: gyro bias rejects and counts NaN and saturated samples") {
  const std::uint32_t seed = 7;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const Vector3d bias_rad_s = Vector3d(-0.4, 0.3, 1.1) * kRadPerDeg;
  std::vector<ImuSample> samples = stillSamples(rng, 250, 100.0, kTableOrientation, bias_rad_s);
  // 7 NaN gyro readings, 3 NaN stamps, 2 saturated accelerometer readings: each would wreck
  // the mean if used (a NaN poisons it, a rail value of 200 m/s² trips the motion test).
  for (int i = 0; i < 7; ++i) samples[static_cast<std::size_t>(10 + 20 * i)].gyro_sensor_rad_s.y() = kNan;
  for (int i = 0; i < 3; ++i) samples[static_cast<std::size_t>(15 + 30 * i)].t_s = kNan;
  samples[100].accel_sensor_mps2.x() = 200.0;
  samples[101].accel_sensor_mps2.z() = -200.0;

  const cal::GyroBiasResult result = cal::estimateGyroBias(samples);
  REQUIRE(result.status == cal::StillnessStatus::kOk);
  CHECK(result.rejected_samples == 12);
  CHECK(result.used_samples == 238);
  CHECK(result.bias_sensor_rad_s.allFinite());
  // As above: 5σ of a ~240-sample mean.
  CHECK((result.bias_sensor_rad_s - bias_rad_s).cwiseAbs().maxCoeff() < 0.035 * kRadPerDeg);

  for (ImuSample& sample : samples) sample.gyro_sensor_rad_s.x() = kNan;
  const cal::GyroBiasResult all_bad = cal::estimateGyroBias(samples);
  CHECK(all_bad.status == cal::StillnessStatus::kTooShort);
  CHECK(all_bad.used_samples == 0);
  CHECK(all_bad.rejected_samples == 250);
  CHECK(all_bad.bias_sensor_rad_s.isZero(0.0));
}

TEST_CASE("Calibration: motion detection triggers on a moving segment and not on a still one") {
  const std::uint32_t seed = 424242;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const Vector3d bias_rad_s = Vector3d(0.5, 0.5, -0.5) * kRadPerDeg;
  const std::vector<ImuSample> still = stillSamples(rng, 300, 100.0, kTableOrientation, bias_rad_s);
  REQUIRE(cal::checkStillness(still).status == cal::StillnessStatus::kOk);

  SUBCASE("an arm swing in the middle") {
    // 0.5 s swing about sensor y, peak 20 °/s (a half sine), which also tilts gravity.
    std::vector<ImuSample> moving = still;
    double angle_rad = 0.0;
    for (int i = 100; i < 150; ++i) {
      const double rate_rad_s = 20.0 * kRadPerDeg * std::sin(kPi * (i - 100) / 50.0);
      angle_rad += rate_rad_s * 0.01;
      ImuSample& sample = moving[static_cast<std::size_t>(i)];
      sample.gyro_sensor_rad_s.y() += rate_rad_s;
      const Quaterniond q_enu_from_sensor(Eigen::AngleAxisd(angle_rad, Vector3d::UnitY()));
      sample.accel_sensor_mps2 = q_enu_from_sensor.conjugate() * kGravityUpEnuMps2 + gaussian3(rng, kAccelNoiseMps2);
    }
    const cal::GyroBiasResult result = cal::estimateGyroBias(moving);
    CHECK(result.status == cal::StillnessStatus::kMotionDetected);
    CHECK(result.motion.sensor == cal::MotionSensor::kGyro);
    CHECK(result.motion.axis == 1);
    CHECK(result.motion.measured > result.motion.limit);
    CHECK(result.bias_sensor_rad_s.isZero(0.0));  // never report a bias from motion
  }
  SUBCASE("a one-sample jolt that the window's std dilutes") {
    std::vector<ImuSample> jolted = stillSamples(rng, 500, 100.0, kTableOrientation, bias_rad_s);
    jolted[250].gyro_sensor_rad_s.x() += 3.0 * kRadPerDeg;
    const cal::StillnessResult result = cal::checkStillness(jolted);
    // The std (≈0.17 °/s) stays under 0.6 °/s; only the deviation test sees the jolt.
    CHECK(result.stats.gyro_std_sensor_rad_s.x() < cal::StillnessParams{}.max_gyro_std_rad_s);
    CHECK(result.status == cal::StillnessStatus::kMotionDetected);
    CHECK(result.motion.sensor == cal::MotionSensor::kGyro);
    CHECK(result.motion.measure == cal::MotionMeasure::kDeviation);
    CHECK(result.motion.axis == 0);
    CHECK(result.motion.measured == doctest::Approx(3.0 * kRadPerDeg).epsilon(0.1));
  }
  SUBCASE("a translation the gyro cannot see") {
    // 0.4 s push of 0.3 m/s² along x: no rotation at all.
    std::vector<ImuSample> pushed = still;
    for (int i = 120; i < 160; ++i) pushed[static_cast<std::size_t>(i)].accel_sensor_mps2.x() += 0.3;
    const cal::StillnessResult result = cal::checkStillness(pushed);
    CHECK(result.status == cal::StillnessStatus::kMotionDetected);
    CHECK(result.motion.sensor == cal::MotionSensor::kAccel);
    CHECK(result.motion.measure == cal::MotionMeasure::kStd);
    CHECK(result.motion.axis == 0);
  }
  SUBCASE("a slow turn about the vertical only the magnetometer sees") {
    // 3 °/s about up for 3 s: constant rate (looks like bias), gravity unchanged.
    std::vector<ImuSample> turning = still;
    for (std::size_t i = 0; i < turning.size(); ++i) {
      const double yaw_rad = 3.0 * kRadPerDeg * turning[i].t_s;
      const Quaterniond q_enu_from_sensor(Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()));
      turning[i].gyro_sensor_rad_s.z() += 3.0 * kRadPerDeg;
      turning[i].mag_sensor_ut = q_enu_from_sensor.conjugate() * kFieldEnuUt + gaussian3(rng, kMagNoiseUt);
    }
    CHECK(cal::checkStillness(turning).status == cal::StillnessStatus::kOk);  // why the option exists
    cal::StillnessParams params;
    params.max_mag_std_ut = 0.5;
    const cal::StillnessResult result = cal::checkStillness(turning, params);
    CHECK(result.status == cal::StillnessStatus::kMotionDetected);
    CHECK(result.motion.sensor == cal::MotionSensor::kMag);
    CHECK(cal::checkStillness(still, params).status == cal::StillnessStatus::kOk);
  }
}

TEST_CASE("Calibration: gyro bias window too short, and invalid params") {
  const std::uint32_t seed = 99;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const std::vector<ImuSample> short_window = stillSamples(rng, 50, 100.0, kTableOrientation, Vector3d::Zero());
  const cal::GyroBiasResult result = cal::estimateGyroBias(short_window);
  CHECK(result.status == cal::StillnessStatus::kTooShort);
  CHECK(result.duration_s == doctest::Approx(0.49));
  CHECK(cal::estimateGyroBias(std::span<const ImuSample>{}).status == cal::StillnessStatus::kTooShort);

  cal::StillnessParams params;
  params.min_duration_s = 0.4;
  CHECK(cal::estimateGyroBias(short_window, params).status == cal::StillnessStatus::kOk);
  params.max_gyro_std_rad_s = -1.0;
  CHECK(cal::estimateGyroBias(short_window, params).status == cal::StillnessStatus::kInvalidParams);
}

// ---------------------------------------------------------------------------------------
// Magnetometer

struct PlantedMag {
  Vector3d hard_iron_ut = Vector3d(12.0, -25.0, 40.0);
  Matrix3d soft_iron = Matrix3d::Identity();  // raw = S · field + h
  double field_ut = kFieldEnuUt.norm();
};

// A symmetric, non-diagonal soft iron: principal gains 1.15, 0.90, 1.02 about rotated axes.
Matrix3d rotatedSoftIron() {
  const Matrix3d r = armtracker::so3::exp(Vector3d(0.4, -0.7, 0.3)).toRotationMatrix();
  return r * Vector3d(1.15, 0.90, 1.02).asDiagonal() * r.transpose();
}

std::vector<Vector3d> magReadings(std::mt19937& rng, const PlantedMag& planted, const std::vector<Vector3d>& directions) {
  std::vector<Vector3d> readings;
  for (const Vector3d& direction : directions) {
    readings.push_back(planted.soft_iron * (planted.field_ut * direction) + planted.hard_iron_ut +
                       gaussian3(rng, kMagNoiseUt));
  }
  return readings;
}

std::vector<Vector3d> randomDirections(std::mt19937& rng, int count, double min_z = -1.0) {
  std::vector<Vector3d> directions;
  while (static_cast<int>(directions.size()) < count) {
    const Vector3d direction = randomUnit(rng);
    if (direction.z() >= min_z) directions.push_back(direction);
  }
  return directions;
}

TEST_CASE("Calibration: ellipsoid fit recovers hard iron and a rotated non-diagonal soft iron") {
  const std::uint32_t seed = 31337;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  PlantedMag planted;
  planted.soft_iron = rotatedSoftIron();
  const std::vector<Vector3d> directions = randomDirections(rng, 600);
  const std::vector<Vector3d> readings = magReadings(rng, planted, directions);

  const cal::MagCalibrationResult result = cal::calibrateMagnetometer(readings);
  REQUIRE(result.status == cal::MagCalibrationStatus::kOk);
  const cal::MagCalibration& calibration = result.calibration;
  // 0.3 µT noise over 600 readings leaves a centre error of ≲ 0.05 µT (seen across seeds);
  // 0.15 µT is 3× that.
  CHECK((calibration.hard_iron_ut - planted.hard_iron_ut).norm() < 0.15);
  // W is the symmetric inverse of S up to scale: W S = (r / F) I with r / F = det(S)^(1/3).
  const double det_cbrt = std::cbrt(planted.soft_iron.determinant());
  const Matrix3d should_be_identity = calibration.soft_iron_correction * planted.soft_iron / det_cbrt;
  // Relative noise 0.3/48 ≈ 0.6 % per reading; over 600 readings the entries err by ≲ 1.6e-3
  // (seen across seeds); 3e-3 bounds that with margin.
  CHECK((should_be_identity - Matrix3d::Identity()).cwiseAbs().maxCoeff() < 3e-3);
  CHECK((calibration.soft_iron_correction - calibration.soft_iron_correction.transpose()).norm() < 1e-12);
  CHECK(calibration.soft_iron_correction.determinant() == doctest::Approx(1.0).epsilon(1e-9));
  // |W (raw − h)| = F det(S)^(1/3); 0.1 µT is ~0.2 % of 48 µT.
  CHECK(calibration.field_norm_ut == doctest::Approx(planted.field_ut * det_cbrt).epsilon(0.002));
  // The fit leaves the radial part of the noise: 0.3 µT per axis is 0.3 µT radially.
  CHECK(result.rms_residual_ut == doctest::Approx(kMagNoiseUt).epsilon(0.15));
  CHECK(result.coverage_fraction > 0.95);
  CHECK(result.axis_ratio == doctest::Approx(1.15 / 0.90).epsilon(0.01));
  CHECK(result.used_samples == 600);

  // A calibrated noise-free reading points where the field points (W S ∝ I) with the norm.
  for (const Vector3d& direction : {Vector3d(1, 0, 0), Vector3d(0.3, -0.8, 0.52).normalized()}) {
    const Vector3d raw_ut = planted.soft_iron * (planted.field_ut * direction) + planted.hard_iron_ut;
    const Vector3d calibrated_ut = cal::applyMagCalibration(calibration, raw_ut);
    // Direction: 3e-3 matrix error is at most ~0.3°; norm as above.
    CHECK(std::acos(std::min(1.0, calibrated_ut.normalized().dot(direction))) < 0.3 * kRadPerDeg);
    CHECK(calibrated_ut.norm() == doctest::Approx(calibration.field_norm_ut).epsilon(0.005));
  }
}

TEST_CASE("Calibration: magnetometer coverage is low when only one hemisphere is sampled") {
  const std::uint32_t seed = 5150;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  PlantedMag planted;
  planted.soft_iron = rotatedSoftIron();
  // The sensor's z never points below 3° under the horizon of the field: one hemisphere.
  const std::vector<Vector3d> readings = magReadings(rng, planted, randomDirections(rng, 600, 0.05));
  const cal::MagCalibrationResult result = cal::calibrateMagnetometer(readings);
  CHECK(result.status == cal::MagCalibrationStatus::kPoorCoverage);
  // 24 of 48 sectors, plus at most a few at the boundary from calibration error.
  CHECK(result.coverage_fraction < 0.55);
  CHECK(result.coverage_fraction >= 0.5);

  // The sector grid itself: exact counts.
  CHECK(cal::sphereCoverageFraction(std::span<const Vector3d>{}) == 0.0);
  const std::vector<Vector3d> one = {Vector3d(0.0, 0.0, 5.0), Vector3d(0.0, 0.0, 2.0), Vector3d::Zero()};
  CHECK(cal::sphereCoverageFraction(one) == doctest::Approx(1.0 / 48.0));
  const std::vector<Vector3d> full = randomDirections(rng, 5000);
  CHECK(cal::sphereCoverageFraction(full) == 1.0);
  const std::vector<Vector3d> upper = randomDirections(rng, 5000, 0.0);
  CHECK(cal::sphereCoverageFraction(upper) == doctest::Approx(0.5));
}

TEST_CASE("Calibration: magnetometer failure statuses") {
  const std::uint32_t seed = 8086;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  PlantedMag planted;

  SUBCASE("too few samples, NaN readings counted") {
    std::vector<Vector3d> readings = magReadings(rng, planted, randomDirections(rng, 25));
    for (int i = 0; i < 6; ++i) readings[static_cast<std::size_t>(3 * i)].y() = kNan;
    const cal::MagCalibrationResult result = cal::calibrateMagnetometer(readings);
    CHECK(result.status == cal::MagCalibrationStatus::kTooFewSamples);
    CHECK(result.used_samples == 19);
    CHECK(result.rejected_samples == 6);
    readings.resize(20);  // 20 readings, 6 of them NaN
    readings.push_back(Vector3d(5000.0, 0.0, 0.0));  // saturated
    CHECK(cal::calibrateMagnetometer(readings).rejected_samples == 7);
  }
  SUBCASE("readings in a plane (the arm turned about one axis only)") {
    std::vector<Vector3d> readings;
    for (int i = 0; i < 60; ++i) {
      const double angle_rad = 2.0 * kPi * i / 60.0;
      readings.push_back(planted.hard_iron_ut + planted.field_ut * Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0));
    }
    CHECK(cal::calibrateMagnetometer(readings).status == cal::MagCalibrationStatus::kNotEllipsoid);
  }
  SUBCASE("an ellipsoid more elongated than soft iron makes") {
    planted.soft_iron = Vector3d(4.0, 1.0, 1.0).asDiagonal();
    const cal::MagCalibrationResult result = cal::calibrateMagnetometer(magReadings(rng, planted, randomDirections(rng, 400)));
    CHECK(result.status == cal::MagCalibrationStatus::kNotEllipsoid);
    CHECK(result.axis_ratio == doctest::Approx(4.0).epsilon(0.02));
    cal::MagCalibrationParams params;
    params.max_axis_ratio = 5.0;
    CHECK(cal::calibrateMagnetometer(magReadings(rng, planted, randomDirections(rng, 400)), params).status ==
          cal::MagCalibrationStatus::kOk);
  }
  SUBCASE("the field changed halfway (a steel tool came close)") {
    std::vector<Vector3d> readings = magReadings(rng, planted, randomDirections(rng, 300));
    planted.hard_iron_ut += Vector3d(15.0, 0.0, 0.0);
    const std::vector<Vector3d> second_half = magReadings(rng, planted, randomDirections(rng, 300));
    readings.insert(readings.end(), second_half.begin(), second_half.end());
    const cal::MagCalibrationResult result = cal::calibrateMagnetometer(readings);
    CHECK(result.status == cal::MagCalibrationStatus::kPoorFit);
    CHECK(result.rms_residual_ut > 0.05 * result.calibration.field_norm_ut);
  }
  SUBCASE("invalid params") {
    cal::MagCalibrationParams params;
    params.min_samples = 9;
    CHECK(cal::calibrateMagnetometer(magReadings(rng, planted, randomDirections(rng, 50)), params).status ==
          cal::MagCalibrationStatus::kInvalidParams);
  }
}

// ---------------------------------------------------------------------------------------
// Accelerometer

struct PlantedAccel {
  Vector3d bias_mps2 = Vector3d(0.25, -0.4, 0.6);      // ≈ the MPU-6000's ±50–80 mg zero-g spread
  Matrix3d scale = Vector3d(1.03, 0.97, 1.015).asDiagonal();  // ±3 % sensitivity tolerance
};

// Pose means (1 s at 100 Hz: 0.03 m/s² per sample → 0.003 m/s² per mean) for the given
// true directions of "up" in the sensor frame: raw = S⁻¹ (g up) + b.
std::vector<Vector3d> poseMeans(std::mt19937& rng, const PlantedAccel& planted, const std::vector<Vector3d>& ups) {
  std::vector<Vector3d> means;
  const Matrix3d scale_inverse = planted.scale.inverse();
  for (const Vector3d& up : ups) {
    means.push_back(scale_inverse * (kStandardGravityMps2 * up) + planted.bias_mps2 + gaussian3(rng, 0.003));
  }
  return means;
}

// The six faces, each tilted by up to ~3° (a table that is not level, a case not square).
std::vector<Vector3d> sixFaces(std::mt19937& rng) {
  std::vector<Vector3d> ups;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Vector3d up = Vector3d::Zero();
      up[axis] = sign;
      ups.push_back((up + gaussian3(rng, 0.03)).normalized());
    }
  }
  return ups;
}

TEST_CASE("Calibration: accelerometer bias and scale recovered from six faces") {
  const std::uint32_t seed = 1234;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const PlantedAccel planted;
  const std::vector<Vector3d> poses = poseMeans(rng, planted, sixFaces(rng));

  const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poses);
  REQUIRE(result.status == cal::AccelCalibrationStatus::kOk);
  // Opposite faces average the bias: each pose mean's 0.003 m/s² noise maps ~1:1; 0.01 is 3σ+.
  CHECK((result.calibration.bias_sensor_mps2 - planted.bias_mps2).cwiseAbs().maxCoeff() < 0.01);
  // Scale error ≈ mean noise / g ≈ 3e-4; 1e-3 is 3σ+.
  CHECK((result.calibration.scale_misalignment - planted.scale).cwiseAbs().maxCoeff() < 1e-3);
  // Six poses, six unknowns: the fit is exact, so the residual is at rounding level.
  CHECK(result.rms_residual_mps2 < 1e-9);
  CHECK(result.reciprocal_condition > 0.5);
  CHECK(result.used_poses == 6);
  // Gauss–Newton from a start within a few percent converges in a handful of steps (4 seen
  // across seeds); many more means a wrong Jacobian that LM's damping merely survives.
  CHECK(result.iterations <= 10);

  // A new pose, calibrated, reads g within the noise-limited accuracy above.
  const Vector3d up = Vector3d(0.5, -0.6, 0.62).normalized();
  const Vector3d raw_mps2 = planted.scale.inverse() * (kStandardGravityMps2 * up) + planted.bias_mps2;
  CHECK(cal::applyAccelCalibration(result.calibration, raw_mps2).norm() == doctest::Approx(kStandardGravityMps2).epsilon(2e-3));
}

TEST_CASE("Calibration: accelerometer misalignment recovered from well-spread poses") {
  const std::uint32_t seed = 2718;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  PlantedAccel planted;
  planted.scale(0, 1) = 0.012;  // ~0.7° non-orthogonality, within the ±2 % cross-axis spec
  planted.scale(0, 2) = -0.008;
  planted.scale(1, 2) = 0.015;
  std::vector<Vector3d> ups;
  for (int i = 0; i < 24; ++i) ups.push_back(randomUnit(rng));
  const std::vector<Vector3d> poses = poseMeans(rng, planted, ups);

  cal::AccelCalibrationParams params;
  params.model = cal::AccelModel::kBiasScaleMisalignment;
  const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poses, params);
  REQUIRE(result.status == cal::AccelCalibrationStatus::kOk);
  // 24 random poses determine 9 unknowns less evenly than six faces determine 6 (reciprocal
  // condition ~0.2 against ~0.85): 1.5–2× the six-face bounds.
  CHECK((result.calibration.bias_sensor_mps2 - planted.bias_mps2).cwiseAbs().maxCoeff() < 0.015);
  CHECK((result.calibration.scale_misalignment - planted.scale).cwiseAbs().maxCoeff() < 2e-3);
  CHECK(result.iterations <= 20);  // 5–16 seen across seeds; see the six-face test
  CHECK(result.calibration.scale_misalignment(1, 0) == 0.0);  // upper triangular by construction
  // What is left is the pose means' noise (0.003 m/s² per axis).
  CHECK(result.rms_residual_mps2 < 0.01);

  // The scale-only model cannot absorb the misalignment: its residual is several times larger.
  const cal::AccelCalibrationResult scale_only = cal::calibrateAccelerometer(poses);
  REQUIRE(scale_only.status == cal::AccelCalibrationStatus::kOk);
  CHECK(scale_only.rms_residual_mps2 > 3.0 * result.rms_residual_mps2);
}

TEST_CASE("Calibration: accelerometer degenerate and failing pose sets") {
  const std::uint32_t seed = 4711;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const PlantedAccel planted;

  SUBCASE("too few poses for the model, NaN poses rejected") {
    std::vector<Vector3d> poses = poseMeans(rng, planted, sixFaces(rng));
    poses[2].x() = kNan;
    const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poses);
    CHECK(result.status == cal::AccelCalibrationStatus::kTooFewPoses);
    CHECK(result.used_poses == 5);
    CHECK(result.rejected_poses == 1);
    std::vector<Vector3d> ups;
    for (int i = 0; i < 8; ++i) ups.push_back(randomUnit(rng));
    cal::AccelCalibrationParams params;
    params.model = cal::AccelModel::kBiasScaleMisalignment;
    CHECK(cal::calibrateAccelerometer(poseMeans(rng, planted, ups), params).status ==
          cal::AccelCalibrationStatus::kTooFewPoses);
  }
  SUBCASE("all poses in one plane (turned about the sensor's x only)") {
    std::vector<Vector3d> ups;
    for (int i = 0; i < 12; ++i) {
      const double angle_rad = 2.0 * kPi * i / 12.0;
      ups.emplace_back(0.0, std::cos(angle_rad), std::sin(angle_rad));
    }
    const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poseMeans(rng, planted, ups));
    CHECK(result.status == cal::AccelCalibrationStatus::kDegeneratePoses);
    CHECK(result.reciprocal_condition < 0.01);
  }
  SUBCASE("only three faces (no axis ever points down)") {
    const std::vector<Vector3d> ups = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                                       Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
    CHECK(cal::calibrateAccelerometer(poseMeans(rng, planted, ups)).status ==
          cal::AccelCalibrationStatus::kDegeneratePoses);
  }
  SUBCASE("one pose taken while moving") {
    std::vector<Vector3d> ups = sixFaces(rng);
    for (int i = 0; i < 6; ++i) ups.push_back(randomUnit(rng));
    std::vector<Vector3d> poses = poseMeans(rng, planted, ups);
    poses[8] *= 1.2;  // ~2 m/s² of extra specific force in that window
    const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poses);
    CHECK(result.status == cal::AccelCalibrationStatus::kPoorFit);
    CHECK(result.max_abs_residual_mps2 > result.rms_residual_mps2);
  }
  SUBCASE("iteration limit") {
    cal::AccelCalibrationParams params;
    params.max_iterations = 1;
    const cal::AccelCalibrationResult result = cal::calibrateAccelerometer(poseMeans(rng, planted, sixFaces(rng)), params);
    CHECK(result.status == cal::AccelCalibrationStatus::kNotConverged);
    CHECK(result.iterations == 1);
  }
  SUBCASE("invalid params") {
    cal::AccelCalibrationParams params;
    params.gravity_mps2 = 0.0;
    CHECK(cal::calibrateAccelerometer(poseMeans(rng, planted, sixFaces(rng)), params).status ==
          cal::AccelCalibrationStatus::kInvalidParams);
  }
}

// ---------------------------------------------------------------------------------------
// Potentiometer

TEST_CASE("Calibration: potentiometer two-point map and its inverse round trip") {
  // Counts that fall as the elbow flexes (the pot mounted the other way round).
  const cal::PotentiometerResult falling = cal::calibratePotentiometer(1510.0, 830.0);
  REQUIRE(falling.status == cal::PotentiometerStatus::kOk);
  CHECK(falling.calibration.offset_counts == 1510.0);
  CHECK(falling.calibration.rad_per_count == doctest::Approx(-0.5 * kPi / 680.0).epsilon(1e-12));
  CHECK(cal::elbowAngle_rad(falling.calibration, 1510.0) == doctest::Approx(0.0));
  CHECK(cal::elbowAngle_rad(falling.calibration, 830.0) == doctest::Approx(0.5 * kPi).epsilon(1e-12));
  CHECK(cal::elbowAngle_rad(falling.calibration, 1170.0) == doctest::Approx(0.25 * kPi).epsilon(1e-12));
  for (double counts = 0.0; counts <= 2047.0; counts += 7.0) {
    CHECK(cal::potentiometerCounts(falling.calibration, cal::elbowAngle_rad(falling.calibration, counts)) ==
          doctest::Approx(counts).epsilon(1e-12));
  }

  cal::PotentiometerParams params;
  params.flexed_angle_deg = 120.0;
  const cal::PotentiometerResult rising = cal::calibratePotentiometer(300.0, 1100.0, params);
  REQUIRE(rising.status == cal::PotentiometerStatus::kOk);
  CHECK(cal::elbowAngle_rad(rising.calibration, 1100.0) == doctest::Approx(120.0 * kRadPerDeg).epsilon(1e-12));
  CHECK(cal::potentiometerCounts(rising.calibration, 60.0 * kRadPerDeg) == doctest::Approx(700.0).epsilon(1e-12));
}

TEST_CASE("Calibration: potentiometer rejects a too-small span and out-of-range counts") {
  CHECK(cal::calibratePotentiometer(1000.0, 1040.0).status == cal::PotentiometerStatus::kSpanTooSmall);
  CHECK(cal::calibratePotentiometer(1040.0, 1000.0).status == cal::PotentiometerStatus::kSpanTooSmall);
  CHECK(cal::calibratePotentiometer(1000.0, 1050.0).status == cal::PotentiometerStatus::kOk);  // at the limit
  CHECK(cal::calibratePotentiometer(-1.0, 900.0).status == cal::PotentiometerStatus::kCountsOutOfRange);
  CHECK(cal::calibratePotentiometer(100.0, 2048.0).status == cal::PotentiometerStatus::kCountsOutOfRange);
  CHECK(cal::calibratePotentiometer(kNan, 900.0).status == cal::PotentiometerStatus::kCountsOutOfRange);
  CHECK(cal::calibratePotentiometer(100.0, 2047.0).status == cal::PotentiometerStatus::kOk);
  cal::PotentiometerParams params;
  params.max_counts = 4095.0;  // a converter read differentially or at 12 bits unsigned
  CHECK(cal::calibratePotentiometer(100.0, 3000.0, params).status == cal::PotentiometerStatus::kOk);
  params.flexed_angle_deg = 0.0;
  CHECK(cal::calibratePotentiometer(100.0, 3000.0, params).status == cal::PotentiometerStatus::kInvalidParams);
  CHECK(cal::calibratePotentiometer(100.0, 3000.0, params).calibration.rad_per_count == 0.0);
}

// ---------------------------------------------------------------------------------------
// T-pose

// The upper arm sideways in a T-pose: some orientation of the sensor in ENU.
const Quaterniond kTPoseOrientation = armtracker::so3::exp(Vector3d(0.3, -1.2, 0.5));

std::vector<double> elbowReadings(std::mt19937& rng, int count, double angle_rad, double noise_rad) {
  std::normal_distribution<double> normal(0.0, noise_rad);
  std::vector<double> readings;
  for (int i = 0; i < count; ++i) readings.push_back(angle_rad + normal(rng));
  return readings;
}

TEST_CASE("Calibration: T-pose reference from a still window") {
  const std::uint32_t seed = 1776;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const std::vector<ImuSample> samples = stillSamples(rng, 200, 100.0, kTPoseOrientation, Vector3d::Zero());
  // The elbow is not quite straight (paper §IV: θ0 ≠ 0): 8°, 0.3° reading noise.
  const std::vector<double> angles_rad = elbowReadings(rng, 200, 8.0 * kRadPerDeg, 0.3 * kRadPerDeg);

  const cal::TPoseResult result = cal::estimateTPoseReference(samples, angles_rad);
  REQUIRE(result.status == cal::TPoseStatus::kOk);
  const cal::TPoseReference& reference = result.reference;
  const Quaterniond q_sensor_from_enu = kTPoseOrientation.conjugate();
  // Means of 200 samples: 0.03/√200 = 0.002 m/s² and 0.3/√200 = 0.02 µT; bounds are ~10σ.
  CHECK((reference.accel_g_mps2 - q_sensor_from_enu * kGravityUpEnuMps2).norm() < 0.02);
  CHECK((reference.mag_g_ut - q_sensor_from_enu * kFieldEnuUt).norm() < 0.2);
  // 0.3°/√200 = 0.02°; 0.1° is 5σ.
  CHECK(std::abs(reference.elbow_angle0_rad - 8.0 * kRadPerDeg) < 0.1 * kRadPerDeg);
  CHECK(armtracker::test::angleDeg(reference.q_g_from_sensor0, Quaterniond::Identity()) == 0.0);
  REQUIRE(reference.q_enu_from_sensor.has_value());
  // The means' direction errors are ~0.01–0.03°; 0.2° bounds their combined effect.
  CHECK(armtracker::test::angleDeg(*reference.q_enu_from_sensor, kTPoseOrientation) < 0.2);
  CHECK(result.used_elbow_samples == 200);
}

TEST_CASE("Calibration: a T-pose window is still with the upper arm within 20 degrees of horizontal") {
  const std::uint32_t seed = 4242;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  // The arm sideways, facing anywhere (a turn about up), then tilted about the sensor's y:
  // +down_deg turns x (the right upper arm) below horizontal.
  const Quaterniond facing(Eigen::AngleAxisd(0.7, Vector3d::UnitZ()));
  const auto armDown = [&](double down_deg) {
    return facing * Quaterniond(Eigen::AngleAxisd(down_deg * kRadPerDeg, Vector3d::UnitY()));
  };
  const Vector3d right_arm = Vector3d::UnitX(), left_arm = -Vector3d::UnitX();
  // 2.5 s at 100 Hz, the tracker's window. Mean of 250 accelerometer samples at 0.03 m/s²:
  // the direction is good to ~0.01°, so 0.3° bounds the elevation.
  const auto level = cal::checkTPoseWindow(stillSamples(rng, 250, 100.0, armDown(0.0), Vector3d::Zero()), right_arm);
  CHECK(level.status == cal::TPoseWindowStatus::kOk);
  CHECK(std::abs(level.upper_arm_elevation_rad) < 0.3 * kRadPerDeg);
  CHECK(cal::tposeWindowReason(level.status, level.upper_arm_elevation_rad).empty());
  // A T-pose held 15° low is still one (the strap's tilt and a tired arm).
  const auto low15 = cal::checkTPoseWindow(stillSamples(rng, 250, 100.0, armDown(15.0), Vector3d::Zero()), right_arm);
  CHECK(low15.status == cal::TPoseWindowStatus::kOk);
  CHECK(std::abs(low15.upper_arm_elevation_rad * kDegPerRad + 15.0) < 0.3);
  // 40° low is not, and the reason says by how much.
  const std::vector<ImuSample> low40 = stillSamples(rng, 250, 100.0, armDown(40.0), Vector3d::Zero());
  const auto right40 = cal::checkTPoseWindow(low40, right_arm);
  CHECK(right40.status == cal::TPoseWindowStatus::kNotHorizontal);
  CHECK(std::abs(right40.upper_arm_elevation_rad * kDegPerRad + 40.0) < 0.3);
  CHECK(cal::tposeWindowReason(right40.status, right40.upper_arm_elevation_rad) ==
        "Raise the arm to the side, horizontal (now 40° below).");
  // On a left arm the bone runs along −x: the same sensor tilt is the arm 40° above.
  const auto left40 = cal::checkTPoseWindow(low40, left_arm);
  CHECK(left40.status == cal::TPoseWindowStatus::kNotHorizontal);
  CHECK(cal::tposeWindowReason(left40.status, left40.upper_arm_elevation_rad) ==
        "Lower the arm to the side, horizontal (now 40° above).");
  // Hanging, held still: the case a G from the first seconds silently got wrong.
  const auto hanging = cal::checkTPoseWindow(stillSamples(rng, 250, 100.0, armDown(90.0), Vector3d::Zero()), right_arm);
  CHECK(hanging.status == cal::TPoseWindowStatus::kNotHorizontal);
  CHECK(std::abs(hanging.upper_arm_elevation_rad * kDegPerRad + 90.0) < 1.0);
  // Moving: the arm sinking at 10 °/s about the sensor's y from level (25° in the window).
  std::vector<ImuSample> moving = stillSamples(rng, 250, 100.0, armDown(0.0), Vector3d::Zero());
  for (ImuSample& sample : moving) {
    const Quaterniond q = armDown(10.0 * sample.t_s);
    sample.gyro_sensor_rad_s.y() += 10.0 * kRadPerDeg;
    sample.accel_sensor_mps2 = q.conjugate() * kGravityUpEnuMps2 + gaussian3(rng, kAccelNoiseMps2);
    sample.mag_sensor_ut = q.conjugate() * kFieldEnuUt;
  }
  const auto swing = cal::checkTPoseWindow(moving, right_arm);
  CHECK(swing.status == cal::TPoseWindowStatus::kMoving);
  CHECK(cal::tposeWindowReason(swing.status, swing.upper_arm_elevation_rad) ==
        "Hold the arm still in the T-pose: it is moving.");
  // Half a second is too short for the stillness test (tposeStillnessParams: 1 s).
  CHECK(cal::checkTPoseWindow(stillSamples(rng, 50, 100.0, armDown(0.0), Vector3d::Zero()), right_arm).status ==
        cal::TPoseWindowStatus::kTooShort);
  cal::TPoseWindowParams bad;
  bad.max_arm_tilt_rad = 0.0;
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("max_arm_tilt_rad"), std::invalid_argument);
}

TEST_CASE("Calibration: T-pose failure statuses") {
  const std::uint32_t seed = 1968;
  INFO("seed = " << seed);
  std::mt19937 rng(seed);
  const std::vector<ImuSample> still = stillSamples(rng, 200, 100.0, kTPoseOrientation, Vector3d::Zero());
  const std::vector<double> angles_rad = elbowReadings(rng, 200, 8.0 * kRadPerDeg, 0.3 * kRadPerDeg);

  SUBCASE("the arm drifts down") {
    // 10 °/s about the sensor's z for 2 s: gravity turns by 20° in the sensor frame.
    std::vector<ImuSample> moving = still;
    for (ImuSample& sample : moving) {
      const Quaterniond q_enu_from_sensor =
          kTPoseOrientation * Quaterniond(Eigen::AngleAxisd(10.0 * kRadPerDeg * sample.t_s, Vector3d::UnitZ()));
      sample.gyro_sensor_rad_s.z() += 10.0 * kRadPerDeg;
      sample.accel_sensor_mps2 = q_enu_from_sensor.conjugate() * kGravityUpEnuMps2 + gaussian3(rng, kAccelNoiseMps2);
    }
    const cal::TPoseResult result = cal::estimateTPoseReference(moving, angles_rad);
    CHECK(result.status == cal::TPoseStatus::kMotionDetected);
    CHECK(result.stillness.motion.sensor == cal::MotionSensor::kAccel);
  }
  SUBCASE("the elbow bends") {
    std::vector<double> bending_rad;
    for (int i = 0; i < 200; ++i) bending_rad.push_back((8.0 + 0.1 * i) * kRadPerDeg);  // 8° → 28°
    const cal::TPoseResult result = cal::estimateTPoseReference(still, bending_rad);
    CHECK(result.status == cal::TPoseStatus::kElbowMoving);
    CHECK(result.elbow_angle_std_rad > 5.0 * kRadPerDeg);
  }
  SUBCASE("no elbow readings") {
    CHECK(cal::estimateTPoseReference(still, std::span<const double>{}).status == cal::TPoseStatus::kNoElbowAngle);
    const std::vector<double> nan_rad(50, kNan);
    const cal::TPoseResult result = cal::estimateTPoseReference(still, nan_rad);
    CHECK(result.status == cal::TPoseStatus::kNoElbowAngle);
    CHECK(result.rejected_elbow_samples == 50);
  }
  SUBCASE("no magnetometer") {
    std::vector<ImuSample> no_mag = still;
    for (ImuSample& sample : no_mag) sample.mag_sensor_ut = Vector3d::Constant(kNan);
    const cal::TPoseResult result = cal::estimateTPoseReference(no_mag, angles_rad);
    CHECK(result.status == cal::TPoseStatus::kNoMagnetometer);
    CHECK(!result.reference.q_enu_from_sensor.has_value());
  }
  SUBCASE("too short, and invalid params") {
    const std::span<const ImuSample> half_second(still.data(), 50);
    CHECK(cal::estimateTPoseReference(half_second, angles_rad).status == cal::TPoseStatus::kTooShort);
    cal::TPoseParams params;
    params.max_elbow_angle_std_rad = 0.0;
    CHECK(cal::estimateTPoseReference(still, angles_rad, params).status == cal::TPoseStatus::kInvalidParams);
    params = {};
    params.stillness.min_duration_s = -1.0;
    CHECK(cal::estimateTPoseReference(still, angles_rad, params).status == cal::TPoseStatus::kInvalidParams);
  }
}

}  // namespace
