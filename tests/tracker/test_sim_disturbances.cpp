// Simulator cases for the heading's magnetic weakness: ramped and staying disturbances and the
// heading-turning one (sensor_model.hpp), trunk sway (arm_motion.hpp), the params file's
// syntax for them (sensor_params_io.hpp), the heading-deflection metric
// (eval/heading_deflection.hpp) and the bench suites (sim/bench_suites.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/eval/heading_deflection.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/bench_suites.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/io/sensor_params_io.hpp"

namespace {

using armtracker::kDegPerRad;
using armtracker::kPi;
using armtracker::kRadPerDeg;
using armtracker::kStandardGravityMps2;
using armtracker::so3::angleBetween;
using Eigen::Quaterniond;
using Eigen::Vector3d;
namespace sim = armtracker::sim;
namespace eval = armtracker::eval;

Quaterniond rotZ(double angle_rad) { return Quaterniond(Eigen::AngleAxisd(angle_rad, Vector3d::UnitZ())); }
Quaterniond rotX(double angle_rad) { return Quaterniond(Eigen::AngleAxisd(angle_rad, Vector3d::UnitX())); }

// A trajectory that holds the T-pose for its whole length (no via-pose after it).
sim::ArmTrajectory stillTPose(double duration_s) {
  sim::MotionSpec spec;
  spec.duration_s = duration_s;
  spec.tpose_s = duration_s;
  return sim::ArmTrajectory(spec);
}

}  // namespace

TEST_CASE("sim disturbance: a ramp rises and falls without a step, whole in between, and one that stays never falls") {
  sim::SensorModelParams params = sim::SensorModelParams::ideal();
  const Vector3d added_G_ut(0.0, 12.0, -4.0);
  sim::MagDisturbance ramped{1.0, 3.0, added_G_ut, 0.8};
  sim::MagDisturbance staying{1.0, sim::MagDisturbance::kStays, added_G_ut, 0.8};
  // The raised cosine's exact values: half at mid-ramp, zero outside, whole between the ramps.
  CHECK(ramped.weight(0.999) == 0.0);
  CHECK(ramped.weight(1.4) == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(ramped.weight(2.5) == 1.0);
  CHECK(ramped.weight(3.6) == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(ramped.weight(4.0) == 0.0);
  CHECK(staying.weight(3.6) == 1.0);
  CHECK(staying.weight(1e6) == 1.0);
  CHECK(staying.end_s() == sim::MagDisturbance::kStays);

  params.mag_disturbances = {ramped};
  // The arm holds the T-pose: with ideal sensors and no mounting error the IMU frame is G.
  const std::vector<sim::SimSample> samples = sim::simulate(stillTPose(6.0), params, {}, 6.0, 4);
  const Vector3d field_G_ut = sim::earthField_G_ut(params);
  // Largest change between samples: the raised cosine's slope π/(2·ramp) times |added| times dt.
  const double max_step_ut = kPi / (2.0 * 0.8) * added_G_ut.norm() * 0.01;
  double largest_step_ut = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t_s = samples[k].t_s;
    CAPTURE(t_s);
    // Rounding of the field's rotation into the sensor frame only.
    CHECK((samples[k].imu.mag_sensor_ut - (field_G_ut + ramped.weight(t_s) * added_G_ut)).norm() < 1e-9);
    if (t_s > 2.0 && t_s < 3.0) CHECK((samples[k].imu.mag_sensor_ut - (field_G_ut + added_G_ut)).norm() < 1e-9);
    if (k > 0) largest_step_ut = std::max(largest_step_ut, (samples[k].imu.mag_sensor_ut - samples[k - 1].imu.mag_sensor_ut).norm());
  }
  CHECK(largest_step_ut <= max_step_ut * (1.0 + 1e-9));
  // A step of the whole field would be |added| = 12.6 µT; the ramp spreads it over 80 samples.
  CHECK(largest_step_ut < 0.03 * added_G_ut.norm());
}

TEST_CASE("sim disturbance: ramps longer than half the duration, and bad fields, are refused with the field named") {
  CHECK_THROWS_WITH_AS(sim::MagDisturbance({1.0, 2.0, Vector3d::Zero(), 1.5}).validate("d"),
                       "d.ramp_s = 1.5 s, expected a finite value in [0, 1] s", std::invalid_argument);
  CHECK_THROWS_WITH_AS(sim::MagDisturbance({1.0, -2.0, Vector3d::Zero(), 0.0}).validate("d"),
                       doctest::Contains("d.duration_s = -2 s"), std::invalid_argument);
  CHECK_NOTHROW(sim::MagDisturbance({1.0, sim::MagDisturbance::kStays, Vector3d::Zero(), 30.0}).validate("d"));
  sim::SensorModelParams params;
  params.mag_disturbances.push_back({1.0, 2.0, Vector3d::Zero(), -0.1});
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("SensorModelParams.mag_disturbances[0].ramp_s = -0.1 s"),
                       std::invalid_argument);
}

TEST_CASE("sim disturbance: the heading-turning field keeps the norm within 5 percent and turns the horizontal field by atan(m/h)") {
  const sim::SensorModelParams params;  // 48 µT at 60° dip: a 24 µT horizontal part
  const Vector3d earth_G_ut = sim::earthField_G_ut(params);
  const Vector3d horizontal_G_ut(earth_G_ut.x(), earth_G_ut.y(), 0.0);
  for (const double magnitude_ut : {5.0, -15.0, 15.0, 40.0}) {
    CAPTURE(magnitude_ut);
    const sim::MagDisturbance d = sim::headingTurningDisturbance(earth_G_ut, magnitude_ut, 2.0, 4.0, 1.0);
    CHECK(d.start_s == 2.0);
    CHECK(d.duration_s == 4.0);
    CHECK(d.ramp_s == 1.0);
    CHECK(d.field_G_ut.norm() == doctest::Approx(std::abs(magnitude_ut)).epsilon(1e-12));
    CHECK(std::abs(d.field_G_ut.z()) < 1e-12);           // horizontal
    CHECK(std::abs(d.field_G_ut.dot(earth_G_ut)) < 1e-9);  // across the earth's field
    const Vector3d disturbed_G_ut = earth_G_ut + d.field_G_ut;
    const double norm_ratio = disturbed_G_ut.norm() / earth_G_ut.norm();
    CHECK(norm_ratio == doctest::Approx(std::hypot(1.0, magnitude_ut / earth_G_ut.norm())).epsilon(1e-12));
    if (std::abs(magnitude_ut) <= 15.0) CHECK(norm_ratio < 1.05);
    // The heading turns about +z by atan(m / |h|), counter-clockwise for m > 0.
    const double turn_rad = armtracker::so3::wrapAngle(armtracker::so3::headingAboutUp(disturbed_G_ut) -
                                                       armtracker::so3::headingAboutUp(earth_G_ut));
    CHECK(turn_rad == doctest::Approx(std::atan(magnitude_ut / horizontal_G_ut.norm())).epsilon(1e-12));
  }
}

TEST_CASE("sim sway: the trunk turns by the amplitude set, about a pivot below the shoulder, and the arm turns with it") {
  sim::ArmTrajectory swaying = stillTPose(20.0);
  const sim::ArmTrajectory still = stillTPose(20.0);
  sim::TrunkSway sway;
  sway.amplitude_rad = {3.0 * kRadPerDeg, 0.0, 0.0};
  sway.frequency_hz = 0.4;
  sway.start_s = 2.0;
  sway.ramp_s = 2.0;
  swaying.setTrunkSway(sway);
  double largest_tilt_rad = 0.0, largest_shift_m = 0.0;
  for (double t_s = 0.0; t_s <= 20.0; t_s += 0.01) {
    CAPTURE(t_s);
    const double tilt_rad = angleBetween(swaying.q_G_from_upperarm(t_s), still.q_G_from_upperarm(t_s));
    if (t_s <= 2.0) CHECK(tilt_rad == 0.0);  // still before the start: the T-pose is untouched
    // The shoulder moves on a circle of radius 0.5 m about the pivot: chord 2·r·sin(tilt/2);
    // angleBetween resolves ~1e-8 rad near 0, so 1e-8 m.
    CHECK(std::abs(swaying.shoulder_G_m(t_s).norm() - 2.0 * 0.5 * std::sin(0.5 * tilt_rad)) < 1e-8);
    largest_tilt_rad = std::max(largest_tilt_rad, tilt_rad);
    largest_shift_m = std::max(largest_shift_m, swaying.shoulder_G_m(t_s).norm());
  }
  // Sampled at 10 ms, 0.4 Hz: the peak is missed by at most A·(1 − cos(π·0.4·0.01)) ≈ 8e-5 A.
  CHECK(largest_tilt_rad == doctest::Approx(3.0 * kRadPerDeg).epsilon(1e-4));
  CHECK(largest_shift_m == doctest::Approx(0.5 * 3.0 * kRadPerDeg).epsilon(2e-4));  // 2r·sin(A/2) ≈ r·A
  sway.amplitude_rad = {0.3, 0.0, 0.0};
  CHECK_THROWS_WITH_AS(swaying.setTrunkSway(sway), doctest::Contains("TrunkSway.amplitude_rad = 0.3 rad"),
                       std::invalid_argument);
}

TEST_CASE("sim sway: the gyro integrates to the truth, the accelerometer feels the shoulder's acceleration") {
  SUBCASE("gyro over a motion with a swaying trunk, seed 6") {
    sim::SensorModelParams params = sim::SensorModelParams::ideal();
    params.mounting_error_deg = 2.0;
    sim::MotionSpec spec;
    spec.motion = sim::Motion::kHandToMouth;
    spec.duration_s = 13.0;
    spec.seed = 6;
    sim::ArmTrajectory trajectory(spec);
    sim::TrunkSway sway;
    sway.amplitude_rad = {0.06, 0.04, 0.03};
    sway.phase_rad = {0.0, 1.0, 2.0};
    sway.frequency_hz = 0.5;
    sway.start_s = 3.0;
    trajectory.setTrunkSway(sway);
    const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, {}, 13.0, 6);
    const Quaterniond q_upperarm_from_imu =
        samples.front().truth.q_G_from_upperarm.conjugate() * samples.front().truth.q_G_from_imu;
    Quaterniond q_G_from_imu = samples.front().truth.q_G_from_imu;
    double max_error_deg = 0.0;
    for (std::size_t k = 1; k < samples.size(); ++k) {
      q_G_from_imu = (q_G_from_imu * armtracker::so3::exp(samples[k].imu.gyro_sensor_rad_s * 0.01)).normalized();
      max_error_deg = std::max(max_error_deg, angleBetween(q_G_from_imu * q_upperarm_from_imu.conjugate(),
                                                           samples[k].truth.q_G_from_upperarm) * kDegPerRad);
    }
    // Exact but for rounding, as without sway (test_sim.cpp); a gyro that missed the sway
    // would be off by the sway's 3.4°.
    CHECK(max_error_deg < 1e-4);
  }
  SUBCASE("accelerometer in a still T-pose on a trunk swaying about x: the closed form") {
    const armtracker::ArmGeometry geometry;
    sim::SensorModelParams params = sim::SensorModelParams::ideal();
    sim::ArmTrajectory trajectory = stillTPose(10.0);
    sim::TrunkSway sway;
    const double amplitude_rad = 0.07, omega_rad_s = 2.0 * kPi * 0.4, pivot_m = 0.5;
    sway.amplitude_rad = {amplitude_rad, 0.0, 0.0};
    sway.frequency_hz = 0.4;
    sway.pivot_below_shoulder_m = pivot_m;
    sway.start_s = -100.0;  // long under way at t = 0
    sway.ramp_s = 0.0;
    trajectory.setTrunkSway(sway);
    const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry, 10.0, 3);
    // The IMU point turns about the x axis through the pivot: u from the pivot, angle α(t).
    const Vector3d lever_m(params.imu_lever_fraction * geometry.upper_arm_length_m, 0.0, params.imu_radial_offset_m);
    const Vector3d u_m = lever_m + Vector3d(0.0, 0.0, pivot_m);
    double largest_motion_part_mps2 = 0.0;
    for (const sim::SimSample& sample : samples) {
      const double phase = omega_rad_s * (sample.t_s + 100.0);
      const double rate = amplitude_rad * omega_rad_s * std::cos(phase);
      const double accel = -amplitude_rad * omega_rad_s * omega_rad_s * std::sin(phase);
      const Vector3d r_m = rotX(amplitude_rad * std::sin(phase)) * u_m;
      const Vector3d x = Vector3d::UnitX();
      const Vector3d accel_G_mps2 = accel * x.cross(r_m) + rate * rate * x.cross(x.cross(r_m));
      const Vector3d expected_sensor_mps2 =
          sample.truth.q_G_from_imu.conjugate() * (accel_G_mps2 + Vector3d(0.0, 0.0, kStandardGravityMps2));
      // Central difference with h = 1e-3 s: h²/12·A·ω⁴·|u| ≈ 3e-9 m/s².
      CHECK((sample.imu.accel_sensor_mps2 - expected_sensor_mps2).norm() < 1e-5);
      largest_motion_part_mps2 = std::max(largest_motion_part_mps2, accel_G_mps2.norm());
    }
    // The shoulder's acceleration is no rounding matter: A·ω²·|u| ≈ 0.25 m/s².
    CHECK(largest_motion_part_mps2 > 0.2);
  }
}

TEST_CASE("sim params file: a ramp as a 6th number, 'stays' as the duration, and their mistakes named by line and field") {
  sim::SensorModelParams params;
  armtracker::io::parseSensorParams("mag_disturbance = 8 5 9 9 5\nmag_disturbance = 10 5 30 0 -20 1.5\n"
                         "mag_disturbance = 12 stays 0 20 0 2\n",
                         "s.txt", params);
  REQUIRE(params.mag_disturbances.size() == 3);
  CHECK(params.mag_disturbances[0].ramp_s == 0.0);
  CHECK(params.mag_disturbances[0].duration_s == 5.0);
  CHECK(params.mag_disturbances[1].ramp_s == 1.5);
  CHECK(params.mag_disturbances[1].field_G_ut == Vector3d(30, 0, -20));
  CHECK(params.mag_disturbances[2].stays());
  CHECK(params.mag_disturbances[2].start_s == 12.0);
  CHECK(params.mag_disturbances[2].ramp_s == 2.0);
  sim::SensorModelParams untouched;
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("\nmag_disturbance = 10 4 1 2 3 2.5\n", "s.txt", untouched),
                    "s.txt:2: mag_disturbance.ramp_s = 2.5 s, expected a finite value in [0, 2] s");
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("mag_disturbance = 10 forever 1 2 3\n", "s.txt", untouched),
                    doctest::Contains("s.txt:1: mag_disturbance: '10 forever 1 2 3', expected 'start_s duration_s|stays x y z [ramp_s]'"));
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("mag_disturbance = 10 4 1 2 3 1 7\n", "s.txt", untouched),
                    doctest::Contains("s.txt:1: mag_disturbance: '10 4 1 2 3 1 7'"));
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("mag_disturbance = 10 stays 1 2 3 -1\n", "s.txt", untouched),
                    doctest::Contains("s.txt:1: mag_disturbance.ramp_s = -1 s"));
  CHECK(untouched.mag_disturbances.empty());
}

TEST_CASE("heading deflection: a known pulse near the wrap at 180 deg, under a tilt error the metric ignores") {
  // 100 Hz for 30 s. The estimate's error in G is Rz(h) ⊗ Rx(tilt): heading h = baseline +
  // deflection, baseline 179° (so the deflection crosses ±180°), a tilt error of a few degrees.
  const double baseline_rad = 179.0 * kRadPerDeg, peak_rad = 8.0 * kRadPerDeg;
  const double onset_s = 10.0, end_s = 15.0, tau_s = 2.0;
  std::vector<double> t_s;
  std::vector<Quaterniond> q_est, q_true;
  for (int k = 0; k <= 3000; ++k) {
    const double t = 0.01 * k;
    double deflection_rad = 0.0;
    if (t >= onset_s && t <= end_s) deflection_rad = peak_rad * std::sin(0.5 * kPi * std::min(1.0, (t - onset_s) / 2.0));
    if (t > end_s) deflection_rad = peak_rad * std::exp(-(t - end_s) / tau_s);
    const Quaterniond truth = armtracker::so3::exp(Vector3d(0.8 * std::sin(0.3 * t), 0.5, 0.4 * t));
    const Quaterniond error = rotZ(baseline_rad + deflection_rad) * rotX(3.0 * kRadPerDeg * std::sin(1.1 * t));
    t_s.push_back(t);
    q_true.push_back(truth);
    q_est.push_back(k % 2 == 0 ? Quaterniond(error * truth) : Quaterniond(-(error * truth).coeffs()));  // q and −q alike
  }
  const eval::HeadingDeflection d = eval::headingDeflection(t_s, q_est, q_true, onset_s, end_s);
  // Closed forms; the samples fall on the times asked for, so only rounding separates them.
  CHECK(d.baseline_deg == doctest::Approx(179.0).epsilon(1e-9));
  CHECK(d.peak_deg == doctest::Approx(8.0).epsilon(1e-9));
  REQUIRE(d.left_1s_deg);
  REQUIRE(d.left_2s_deg);
  REQUIRE(d.left_5s_deg);
  // lower_bound may land one sample late (t = 16.00 computed as 15.99999…): 1 % of 2 s.
  CHECK(*d.left_1s_deg == doctest::Approx(8.0 * std::exp(-0.5)).epsilon(1e-2));
  CHECK(*d.left_2s_deg == doctest::Approx(8.0 * std::exp(-1.0)).epsilon(1e-2));
  CHECK(*d.left_5s_deg == doctest::Approx(8.0 * std::exp(-2.5)).epsilon(1e-2));
  CHECK(d.final_deg == doctest::Approx(8.0 * std::exp(-7.5)).epsilon(1e-6));

  SUBCASE("a disturbance that stays: the peak up to the end, no residual times, the final value") {
    const eval::HeadingDeflection stays =
        eval::headingDeflection(t_s, q_est, q_true, onset_s, sim::MagDisturbance::kStays);
    CHECK(stays.peak_deg == doctest::Approx(8.0).epsilon(1e-9));
    CHECK_FALSE(stays.left_1s_deg);
    CHECK_FALSE(stays.left_5s_deg);
    CHECK(stays.final_deg == doctest::Approx(d.final_deg).epsilon(1e-9));
  }
  SUBCASE("too close to the series' ends, or sizes that differ: refused") {
    CHECK_THROWS_WITH_AS(eval::headingDeflection(t_s, q_est, q_true, 0.0, 5.0),
                         doctest::Contains("no sample in the second before onset_s"), std::invalid_argument);
    CHECK_THROWS_WITH_AS(eval::headingDeflection(t_s, q_est, q_true, 30.5, 35.0),
                         doctest::Contains("no sample at or after onset_s"), std::invalid_argument);
    CHECK_THROWS_WITH_AS(eval::headingDeflection(std::span(t_s).first(10), q_est, q_true, 0.05, 0.06),
                         doctest::Contains("10 times, 3001 estimates"), std::invalid_argument);
  }
}

TEST_CASE("bench suites: the disturbed suite spans the documented ranges and leaves 5 s after every disturbance") {
  const std::vector<sim::BenchTrial> trials = sim::benchSuite(sim::BenchSuite::kDisturbed, 1);
  REQUIRE(trials.size() == 16);
  int staying = 0, swaying = 0, strong_iron = 0;
  std::vector<sim::Motion> motions;
  for (const sim::BenchTrial& trial : trials) {
    CAPTURE(trial.motion.seed);
    REQUIRE(trial.sensors.mag_disturbances.size() == 1);
    const sim::MagDisturbance& d = trial.sensors.mag_disturbances.front();
    CHECK(d.field_G_ut.norm() >= 5.0 - 1e-9);
    CHECK(d.field_G_ut.norm() <= 40.0 + 1e-9);
    CHECK(d.ramp_s >= 0.2);
    CHECK(d.ramp_s <= 2.0);
    CHECK(d.start_s >= trial.motion.tpose_s + 1.0);  // a baseline second of tracking before it
    if (d.stays()) {
      ++staying;
    } else {
      CHECK(d.duration_s >= 1.0);
      CHECK(d.duration_s <= 20.0);
      CHECK(d.end_s() + 5.0 <= trial.motion.duration_s);
    }
    CHECK(trial.sensors.mag_hard_iron_ut <= 5.0);
    if (trial.sensors.mag_hard_iron_ut > 1.0) ++strong_iron;
    const double sway_rad = *std::max_element(trial.trunk_sway.amplitude_rad.begin(), trial.trunk_sway.amplitude_rad.end());
    if (sway_rad > 0.0) {
      ++swaying;
      CHECK(trial.trunk_sway.start_s >= trial.motion.tpose_s);  // the T-pose stays still
    }
    motions.push_back(trial.motion.motion);
  }
  CHECK(staying >= 2);
  CHECK(swaying >= 4);
  CHECK(strong_iron >= 4);
  for (const sim::Motion motion : sim::kAllMotions) CHECK(std::count(motions.begin(), motions.end(), motion) >= 1);
  // Fixed: the same list every time, the same samples for a trial.
  const std::vector<sim::BenchTrial> again = sim::benchSuite(sim::BenchSuite::kDisturbed, 7);
  CHECK(again[5].sensors.mag_disturbances.front().field_G_ut == trials[5].sensors.mag_disturbances.front().field_G_ut);
  const std::vector<sim::SimSample> a = sim::simulateTrial(trials[5], {});
  const std::vector<sim::SimSample> b = sim::simulateTrial(again[5], {});
  REQUIRE(a.size() == b.size());
  CHECK(a.back().imu.mag_sensor_ut == b.back().imu.mag_sensor_ut);
  CHECK(a.back().truth.q_G_from_upperarm.coeffs() == b.back().truth.q_G_from_upperarm.coeffs());
}

TEST_CASE("bench suites: hard-iron is the clean suite with 3 uT of hard iron, and the names round-trip") {
  const std::vector<sim::BenchTrial> clean = sim::benchSuite(sim::BenchSuite::kClean, 2);
  const std::vector<sim::BenchTrial> iron = sim::benchSuite(sim::BenchSuite::kHardIron, 2);
  REQUIRE(clean.size() == sim::kAllMotions.size() * sim::kAllSpeeds.size() * 2);
  REQUIRE(iron.size() == clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) {
    CHECK(clean[i].sensors.mag_hard_iron_ut == sim::SensorModelParams{}.mag_hard_iron_ut);
    CHECK(iron[i].sensors.mag_hard_iron_ut == 3.0);
    CHECK(iron[i].motion.seed == clean[i].motion.seed);
    CHECK(iron[i].motion.motion == clean[i].motion.motion);
    CHECK(clean[i].sensors.mag_disturbances.empty());
  }
  for (const sim::BenchSuite suite : {sim::BenchSuite::kClean, sim::BenchSuite::kDisturbed, sim::BenchSuite::kHardIron}) {
    CHECK(sim::parseBenchSuite(sim::benchSuiteName(suite)) == suite);
  }
  CHECK_THROWS_WITH_AS(sim::parseBenchSuite("noisy"), "suite 'noisy' is unknown, expected one of: clean, disturbed, hard-iron",
                       std::invalid_argument);
}
