// Simulator: motion library (arm_motion.hpp), the cued person (person.hpp) and sensor model
// (sensor_model.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/calibration/magnetometer.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/person.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/io/sensor_params_io.hpp"

namespace {

using armtracker::ArmGeometry;
using armtracker::kDegPerRad;
using armtracker::kRadPerDeg;
using armtracker::kStandardGravityMps2;
using armtracker::so3::angleBetween;
using Eigen::Quaterniond;
using Eigen::Vector3d;
namespace sim = armtracker::sim;

// Rotations built from a few trig calls and products: a few ulps of π.
constexpr double kRotationTolRad = 1e-12;

sim::MotionSpec spec(sim::Motion motion, sim::Speed speed, double duration_s, unsigned seed) {
  sim::MotionSpec s;
  s.motion = motion;
  s.speed = speed;
  s.duration_s = duration_s;
  s.seed = seed;
  return s;
}

ArmGeometry geometry() {
  ArmGeometry g;
  g.upper_arm_length_m = 0.31;
  g.forearm_length_m = 0.27;
  return g;
}

double minimumJerk(double s) { return 10.0 * std::pow(s, 3) - 15.0 * std::pow(s, 4) + 6.0 * std::pow(s, 5); }

}  // namespace

TEST_CASE("sim: motion and speed names round-trip, unknown names list the valid ones") {
  for (const sim::Motion motion : sim::kAllMotions) CHECK(sim::parseMotion(sim::motionName(motion)) == motion);
  for (const sim::Speed speed : sim::kAllSpeeds) CHECK(sim::parseSpeed(sim::speedName(speed)) == speed);
  CHECK(sim::parseMotion("hand_to_mouth") == sim::Motion::kHandToMouth);
  CHECK(sim::parseSpeed("rapid") == sim::Speed::kRapid);
  try {
    sim::parseMotion("wave");
    FAIL("no exception");
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    CHECK(what.find("'wave'") != std::string::npos);
    CHECK(what.find("picking_up_object") != std::string::npos);
    CHECK(what.find("hand_to_mouth") != std::string::npos);
  }
  try {
    sim::parseSpeed("fast");
    FAIL("no exception");
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    CHECK(what.find("'fast'") != std::string::npos);
    CHECK(what.find("slow, medium, rapid") != std::string::npos);
  }
  CHECK(sim::segmentDuration_s(sim::Speed::kSlow) > sim::segmentDuration_s(sim::Speed::kMedium));
  CHECK(sim::segmentDuration_s(sim::Speed::kMedium) > sim::segmentDuration_s(sim::Speed::kRapid));
}

TEST_CASE("sim: shoulder angles: T-pose is identity, flexion and abduction point the arm as documented") {
  CHECK(angleBetween(sim::shoulderRotation({0.0, 90.0 * kRadPerDeg, 0.0, 0.0}), Quaterniond::Identity()) <
        kRotationTolRad);
  // Hanging arm: humerus down, hinge lateral.
  const Quaterniond hanging = sim::shoulderRotation({0.0, 0.0, 0.0, 0.0});
  CHECK((hanging * Vector3d::UnitX() - Vector3d(0, 0, -1)).norm() < 1e-12);
  CHECK((hanging * Vector3d::UnitZ() - Vector3d(1, 0, 0)).norm() < 1e-12);
  // Any plane at zero elevation is the same rotation: no singularity at the hanging arm.
  CHECK(angleBetween(sim::shoulderRotation({1.3, 0.0, 0.2, 0.0}), sim::shoulderRotation({-2.0, 0.0, 0.2, 0.0})) <
        kRotationTolRad);
  // Humerus direction (sin β cos φ, sin β sin φ, −cos β).
  for (const double plane_deg : {-90.0, 0.0, 35.0, 90.0, 150.0}) {
    for (const double elevation_deg : {10.0, 60.0, 120.0, 170.0}) {
      const double phi = plane_deg * kRadPerDeg;
      const double beta = elevation_deg * kRadPerDeg;
      const Vector3d expected(std::sin(beta) * std::cos(phi), std::sin(beta) * std::sin(phi), -std::cos(beta));
      const Quaterniond q = sim::shoulderRotation({phi, beta, 0.4, 0.0});
      CHECK((q * Vector3d::UnitX() - expected).norm() < 1e-12);
    }
  }
}

TEST_CASE("sim: every motion starts still in T-pose with the elbow at theta0") {
  for (const sim::Motion motion : sim::kAllMotions) {
    sim::MotionSpec s = spec(motion, sim::Speed::kRapid, 10.0, 3);
    s.tpose_s = 2.5;
    s.tpose_elbow_deg = 7.0;
    const sim::ArmTrajectory trajectory(s);
    for (double t = 0.0; t <= s.tpose_s; t += 0.05) {
      CAPTURE(t);
      CHECK(angleBetween(trajectory.q_G_from_upperarm(t), Quaterniond::Identity()) < kRotationTolRad);
      CHECK(trajectory.elbow_rad(t) == doctest::Approx(7.0 * kRadPerDeg).epsilon(1e-14));
      // Central difference of a constant: rounding of the quaternion only.
      if (t < s.tpose_s - 1e-3) CHECK(trajectory.angularVelocity_upperarm_rad_s(t).norm() < 1e-9);
    }
    // ... and then moves.
    CHECK(angleBetween(trajectory.q_G_from_upperarm(s.tpose_s + 0.5), Quaterniond::Identity()) +
              std::abs(trajectory.elbow_rad(s.tpose_s + 0.5) - 7.0 * kRadPerDeg) >
          0.05);
  }
}

TEST_CASE("sim: via-poses are hit at rest and segments follow the minimum-jerk profile") {
  const sim::ArmTrajectory trajectory(spec(sim::Motion::kPickingUpObject, sim::Speed::kMedium, 20.0, 11));
  const std::vector<sim::ViaPose>& vias = trajectory.viaPoses();
  REQUIRE(vias.size() > 6);
  for (std::size_t i = 0; i < vias.size(); ++i) {
    CAPTURE(i);
    const sim::ViaPose& via = vias[i];
    CHECK(angleBetween(trajectory.q_G_from_upperarm(via.t_s), sim::shoulderRotation(via.pose)) < kRotationTolRad);
    CHECK(std::abs(trajectory.elbow_rad(via.t_s) - via.pose.elbow_rad) < 1e-12);
    // Velocity ∝ s² near a via-pose: over ±1e-4 s of a ≥0.5 s segment it stays below 1e-4 rad/s.
    CHECK(trajectory.angularVelocity_upperarm_rad_s(via.t_s).norm() < 1e-4);
    if (i + 1 < vias.size()) {
      const double t0 = via.t_s;
      const double t1 = vias[i + 1].t_s;
      const double a = via.pose.elbow_rad;
      const double b = vias[i + 1].pose.elbow_rad;
      for (const double s : {0.1, 0.3, 0.5, 0.8}) {
        CHECK(std::abs(trajectory.elbow_rad(t0 + s * (t1 - t0)) - (a + (b - a) * minimumJerk(s))) < 1e-12);
      }
    }
  }
  CHECK(trajectory.endTime_s() >= 20.0);
}

TEST_CASE("sim: joint limits hold for every motion and speed, rates stay human") {
  for (const sim::Motion motion : sim::kAllMotions) {
    for (const sim::Speed speed : sim::kAllSpeeds) {
      for (const unsigned seed : {0U, 1U, 2U}) {
        CAPTURE(sim::motionName(motion));
        CAPTURE(sim::speedName(speed));
        CAPTURE(seed);
        const sim::ArmTrajectory trajectory(spec(motion, speed, 25.0, seed));
        for (const sim::ViaPose& via : trajectory.viaPoses()) {
          CHECK(via.pose.elevation_rad >= 0.0);
          CHECK(via.pose.elevation_rad <= sim::kElevationMaxRad);
          CHECK(std::abs(via.pose.axial_rad) <= sim::kAxialMaxRad);
        }
        double max_rate_rad_s = 0.0;
        bool elbow_ok = true;
        for (double t = 0.0; t <= 26.0; t += 0.01) {
          const double elbow = trajectory.elbow_rad(t);
          elbow_ok = elbow_ok && elbow >= sim::kElbowMinRad && elbow <= sim::kElbowMaxRad;
          max_rate_rad_s = std::max(max_rate_rad_s, trajectory.angularVelocity_upperarm_rad_s(t).norm());
        }
        CHECK(elbow_ok);
        // Fast human arm motions peak near 10 rad/s; well inside the UM7's 34 rad/s.
        CHECK(max_rate_rad_s < 15.0);
        CHECK(max_rate_rad_s > 0.2);
      }
    }
  }
}

TEST_CASE("sim: motions reach their named poses") {
  const auto maxOver = [](const sim::ArmTrajectory& trajectory, auto&& value) {
    double best = -1e9;
    for (double t = 0.0; t < 25.0; t += 0.01) best = std::max(best, value(trajectory.q_G_from_upperarm(t)));
    return best;
  };
  // Humerus elevation from the hanging arm, deg.
  const auto elevation_deg = [](const Quaterniond& q) { return std::acos(-(q * Vector3d::UnitX()).z()) * kDegPerRad; };
  const sim::ArmTrajectory flexion(spec(sim::Motion::kHyperflexionExtension, sim::Speed::kMedium, 25.0, 4));
  CHECK(maxOver(flexion, elevation_deg) > 145.0);
  // Extension: the humerus points behind the body (−y) while below the shoulder.
  CHECK(maxOver(flexion, [](const Quaterniond& q) { return -(q * Vector3d::UnitX()).y(); }) > 0.5);
  const sim::ArmTrajectory abduction(spec(sim::Motion::kHyperabductionAdduction, sim::Speed::kMedium, 25.0, 4));
  CHECK(maxOver(abduction, elevation_deg) > 145.0);
  // Adduction across the chest: the humerus points medially (−x).
  CHECK(maxOver(abduction, [](const Quaterniond& q) { return -(q * Vector3d::UnitX()).x(); }) > 0.4);
  const sim::ArmTrajectory elbow(spec(sim::Motion::kFullElbowFlexion, sim::Speed::kMedium, 25.0, 4));
  double max_elbow_deg = 0.0;
  for (double t = 0.0; t < 25.0; t += 0.01) max_elbow_deg = std::max(max_elbow_deg, elbow.elbow_rad(t) * kDegPerRad);
  CHECK(max_elbow_deg > 125.0);
}

TEST_CASE("sim: truth positions follow eqs. (5)-(8) with constant segment lengths") {
  const ArmGeometry g = geometry();
  const sim::ArmTrajectory trajectory(spec(sim::Motion::kGivingDirections, sim::Speed::kRapid, 12.0, 5));
  const std::vector<sim::SimSample> samples = sim::simulate(trajectory, sim::SensorModelParams{}, g, 12.0, 5);
  REQUIRE(samples.size() == 1201);
  for (const sim::SimSample& sample : samples) {
    const Quaterniond& q_u = sample.truth.q_G_from_upperarm;
    const double theta = sample.truth.elbow_rad;
    // eq. (5), (8), (7), (6), written out independently of armPose.
    const Vector3d elbow = q_u * Vector3d(g.upper_arm_length_m, 0, 0);
    const Vector3d z_imu = q_u * Vector3d::UnitZ();
    const Quaterniond q_f = Quaterniond(Eigen::AngleAxisd(theta, z_imu)) * q_u;
    const Vector3d wrist = elbow + q_f * Vector3d(g.forearm_length_m, 0, 0);
    // Sub-metre positions from a few products: 1e-12 m is many ulps.
    CHECK((sample.truth.elbow_G_m - elbow).norm() < 1e-12);
    CHECK((sample.truth.wrist_G_m - wrist).norm() < 1e-12);
    CHECK(std::abs(sample.truth.elbow_G_m.norm() - g.upper_arm_length_m) < 1e-12);
    CHECK(std::abs((sample.truth.wrist_G_m - sample.truth.elbow_G_m).norm() - g.forearm_length_m) < 1e-12);
    CHECK(sample.truth.q_G_from_upperarm.isApprox(trajectory.q_G_from_upperarm(sample.t_s), 1e-15));
    CHECK(sample.imu.t_s == sample.t_s);
  }
}

TEST_CASE("sim: accelerometer at rest reads g, pointing up, also through a mounting error") {
  for (const double mounting_deg : {0.0, 5.0}) {
    CAPTURE(mounting_deg);
    sim::SensorModelParams params = sim::SensorModelParams::ideal();
    params.mounting_error_deg = mounting_deg;
    const sim::ArmTrajectory trajectory(spec(sim::Motion::kReachUp, sim::Speed::kMedium, 5.0, 1));
    const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry(), 2.9, 9);
    for (const sim::SimSample& sample : samples) {
      // A still pose: the difference quotient is exactly 0; only the rotation's rounding.
      CHECK(std::abs(sample.imu.accel_sensor_mps2.norm() - kStandardGravityMps2) < 1e-9);
      const Vector3d up_imu = sample.truth.q_G_from_imu.conjugate() * Vector3d(0, 0, kStandardGravityMps2);
      CHECK((sample.imu.accel_sensor_mps2 - up_imu).norm() < 1e-9);
      CHECK(sample.imu.gyro_sensor_rad_s.norm() < 1e-9);
    }
    CHECK(angleBetween(samples.front().truth.q_G_from_imu, Quaterniond::Identity()) * kDegPerRad ==
          doctest::Approx(mounting_deg).epsilon(1e-9));
  }
}

TEST_CASE("sim: a constant rate integrates to the closed form") {
  const Vector3d rate_G_rad_s(0.3, -0.5, 1.0);
  const sim::ArmTrajectory trajectory = sim::ArmTrajectory::uniformRotation(rate_G_rad_s, 0.2);
  const std::vector<sim::SimSample> samples =
      sim::simulate(trajectory, sim::SensorModelParams::ideal(), geometry(), 10.0, 2);
  Quaterniond q = samples.front().truth.q_G_from_imu;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    q = (q * armtracker::so3::exp(samples[k - 1].imu.gyro_sensor_rad_s * 0.01)).normalized();
  }
  // The central-difference rate is exact for exp(ω t) up to rounding; 1000 steps of rounding.
  CHECK(angleBetween(q, armtracker::so3::exp(rate_G_rad_s * 10.0)) < 1e-9);
}

TEST_CASE("sim: noise-free gyro integrates to the truth over every motion") {
  sim::SensorModelParams params = sim::SensorModelParams::ideal();
  params.mounting_error_deg = 2.0;  // the gyro is in the IMU frame, the truth in the bone frame
  for (const sim::Motion motion : sim::kAllMotions) {
    CAPTURE(sim::motionName(motion));
    const sim::ArmTrajectory trajectory(spec(motion, sim::Speed::kMedium, 13.0, 6));
    const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry(), 13.0, 6);
    const Quaterniond q_upperarm_from_imu =
        samples.front().truth.q_G_from_upperarm.conjugate() * samples.front().truth.q_G_from_imu;
    Quaterniond q_G_from_imu = samples.front().truth.q_G_from_imu;
    double max_error_deg = 0.0;
    for (std::size_t k = 1; k < samples.size(); ++k) {
      // The reading is the mean rate over the interval that ends at it (its delta angle over
      // dt), so one strapdown step with it is exact up to rounding.
      q_G_from_imu = (q_G_from_imu * armtracker::so3::exp(samples[k].imu.gyro_sensor_rad_s * 0.01)).normalized();
      const Quaterniond q_G_from_upperarm = q_G_from_imu * q_upperarm_from_imu.conjugate();
      max_error_deg =
          std::max(max_error_deg, angleBetween(q_G_from_upperarm, samples[k].truth.q_G_from_upperarm) * kDegPerRad);
    }
    // The issue asks for 0.1° over 10 s; this is exact but for rounding (measured 2.4e-6°
    // after 1300 steps), so the bound is 1000× tighter than the issue's.
    CHECK(max_error_deg < 1e-4);
  }
}

TEST_CASE("sim: uniform rotation about the shoulder shows the centripetal term toward the shoulder") {
  const ArmGeometry g = geometry();
  sim::SensorModelParams params = sim::SensorModelParams::ideal();
  params.imu_lever_fraction = 0.6;
  const double lever_m = 0.6 * g.upper_arm_length_m;
  // On the bone axis, then on the skin: the case normal z_IMU (= the bone's z, no mounting
  // error in ideal()) carries the radial offset.
  for (const double radial_m : {0.0, 0.045}) {
    params.imu_radial_offset_m = radial_m;
    const Vector3d lever_sensor_m(lever_m, 0.0, radial_m);
    for (const Vector3d& rate_G_rad_s : {Vector3d(0, 0, 1.0), Vector3d(0, 0, -3.0), Vector3d(0, 2.0, 0)}) {
      CAPTURE(radial_m);
      CAPTURE(rate_G_rad_s.transpose());
      const sim::ArmTrajectory trajectory = sim::ArmTrajectory::uniformRotation(rate_G_rad_s, 0.0);
      const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, g, 3.0, 3);
      for (const sim::SimSample& sample : samples) {
        const Vector3d gravity_part = sample.truth.q_G_from_imu.conjugate() * Vector3d(0, 0, kStandardGravityMps2);
        const Vector3d motion_part = sample.imu.accel_sensor_mps2 - gravity_part;
        // ω × (ω × r): −|ω|² times r's part across ω, toward the axis through the shoulder
        // (the rotation keeps its own axis, so ω is the same in G and in the sensor frame).
        // Difference quotient with h = 1e-3 s: truncation h²/12·|ω|⁴·|r| ≤ 2e-6 m/s².
        const Vector3d expected = rate_G_rad_s.cross(rate_G_rad_s.cross(lever_sensor_m));
        CHECK((motion_part - expected).norm() < 1e-5);
        CHECK((sample.imu.gyro_sensor_rad_s - rate_G_rad_s).norm() < 1e-8);
      }
    }
  }
}

TEST_CASE("sim: magnetometer reads the documented field, disturbances add to it") {
  sim::SensorModelParams params = sim::SensorModelParams::ideal();
  params.mag_disturbances.push_back({1.0, 0.5, Vector3d(20.0, 0.0, 0.0)});
  const sim::ArmTrajectory trajectory(spec(sim::Motion::kReachForward, sim::Speed::kMedium, 5.0, 1));
  const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry(), 2.0, 1);
  const double psi = params.mag_north_heading_deg * kRadPerDeg;
  const double dip = params.mag_dip_deg * kRadPerDeg;
  const Vector3d field = 48.0 * Vector3d(-std::sin(psi) * std::cos(dip), std::cos(psi) * std::cos(dip), -std::sin(dip));
  for (const sim::SimSample& sample : samples) {
    const bool disturbed = sample.t_s >= 1.0 && sample.t_s < 1.5;
    const Vector3d expected = field + (disturbed ? Vector3d(20.0, 0.0, 0.0) : Vector3d::Zero());
    CHECK((sample.imu.mag_sensor_ut - expected).norm() < 1e-9);
  }
  // Heading convention shared with the filters' initialisation.
  CHECK(armtracker::so3::headingAboutUp(field) == doctest::Approx(psi).epsilon(1e-12));
}

TEST_CASE("sim: potentiometer counts stay in range and invert to the angle") {
  const sim::ArmTrajectory trajectory(spec(sim::Motion::kFullElbowFlexion, sim::Speed::kRapid, 20.0, 8));
  SUBCASE("ideal: the linear inverse recovers the angle within half a count") {
    const sim::SensorModelParams params = sim::SensorModelParams::ideal();
    const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry(), 20.0, 8);
    for (const sim::SimSample& sample : samples) {
      CHECK(sample.pot_raw >= 0);
      CHECK(sample.pot_raw <= 2047);
      const double angle = (sample.pot_raw - params.pot_offset_counts) / params.pot_gain_counts_per_rad;
      CHECK(std::abs(angle - sample.truth.elbow_rad) <= 0.5 / params.pot_gain_counts_per_rad + 1e-12);
    }
  }
  SUBCASE("defaults and an over-range gain: clipped to the ADC's 0-2047") {
    for (const double gain : {391.0, -391.0, 1500.0, -1500.0}) {
      sim::SensorModelParams params;
      params.pot_gain_counts_per_rad = gain;
      params.pot_offset_counts = gain > 0 ? 300.0 : 1900.0;
      const std::vector<sim::SimSample> samples = sim::simulate(trajectory, params, geometry(), 20.0, 8);
      int lo = 1 << 20;
      int hi = -1;
      for (const sim::SimSample& sample : samples) {
        lo = std::min(lo, sample.pot_raw);
        hi = std::max(hi, sample.pot_raw);
      }
      CHECK(lo >= 0);
      CHECK(hi <= 2047);
      if (gain == 1500.0) CHECK(hi == 2047);
      if (gain == -1500.0) CHECK(lo == 0);
    }
  }
  SUBCASE("tilted shaft reads atan2(sin θ cos δ, cos θ); nonlinearity peaks at its amplitude") {
    sim::SensorModelParams params = sim::SensorModelParams::ideal();
    params.pot_axis_tilt_deg = 10.0;
    const double delta = 10.0 * kRadPerDeg;
    for (double theta = 0.0; theta <= sim::kElbowMaxRad; theta += 0.05) {
      const double expected = params.pot_offset_counts +
                              params.pot_gain_counts_per_rad * std::atan2(std::sin(theta) * std::cos(delta), std::cos(theta));
      CHECK(std::abs(sim::potentiometerCountsNoiseFree(params, theta) - expected) < 1e-9);
    }
    params = sim::SensorModelParams::ideal();
    params.pot_nonlinearity_counts = 8.0;
    double peak = 0.0;
    for (double theta = 0.0; theta <= sim::kElbowMaxRad; theta += 1e-4) {
      const double linear = params.pot_offset_counts + params.pot_gain_counts_per_rad * theta;
      peak = std::max(peak, std::abs(sim::potentiometerCountsNoiseFree(params, theta) - linear));
    }
    CHECK(peak == doctest::Approx(8.0).epsilon(1e-4));
    CHECK(sim::potentiometerCountsNoiseFree(params, 0.0) == doctest::Approx(params.pot_offset_counts));
  }
}

TEST_CASE("sim: same seed gives identical output, another seed differs") {
  const sim::ArmTrajectory a(spec(sim::Motion::kHandToMouth, sim::Speed::kMedium, 8.0, 21));
  const sim::ArmTrajectory b(spec(sim::Motion::kHandToMouth, sim::Speed::kMedium, 8.0, 21));
  const sim::ArmTrajectory c(spec(sim::Motion::kHandToMouth, sim::Speed::kMedium, 8.0, 22));
  REQUIRE(a.viaPoses().size() == b.viaPoses().size());
  for (std::size_t i = 0; i < a.viaPoses().size(); ++i) {
    CHECK(a.viaPoses()[i].t_s == b.viaPoses()[i].t_s);
    CHECK(a.viaPoses()[i].pose.elbow_rad == b.viaPoses()[i].pose.elbow_rad);
  }
  CHECK(std::abs(a.viaPoses()[2].t_s - c.viaPoses()[2].t_s) > 1e-6);

  const sim::SensorModelParams params;
  const std::vector<sim::SimSample> s1 = sim::simulate(a, params, geometry(), 8.0, 5);
  const std::vector<sim::SimSample> s2 = sim::simulate(b, params, geometry(), 8.0, 5);
  const std::vector<sim::SimSample> s3 = sim::simulate(a, params, geometry(), 8.0, 6);
  REQUIRE(s1.size() == s2.size());
  REQUIRE(s1.size() == s3.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < s1.size(); ++k) {
    CHECK(s1[k].imu.gyro_sensor_rad_s == s2[k].imu.gyro_sensor_rad_s);
    CHECK(s1[k].imu.accel_sensor_mps2 == s2[k].imu.accel_sensor_mps2);
    CHECK(s1[k].imu.mag_sensor_ut == s2[k].imu.mag_sensor_ut);
    CHECK(s1[k].pot_raw == s2[k].pot_raw);
    if (s1[k].imu.gyro_sensor_rad_s != s3[k].imu.gyro_sensor_rad_s) ++differing;
  }
  CHECK(differing > s1.size() / 2);
  // The truth does not depend on the sensor seed.
  CHECK(s1.back().truth.q_G_from_upperarm.isApprox(s3.back().truth.q_G_from_upperarm, 0.0));
}

TEST_CASE("sim: bad params and specs are rejected with the field named") {
  sim::SensorModelParams params;
  params.rate_hz = 0.0;
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("rate_hz"), std::invalid_argument);
  params = {};
  params.pot_gain_counts_per_rad = 0.0;
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("pot_gain_counts_per_rad"), std::invalid_argument);
  sim::MotionSpec s = spec(sim::Motion::kReachUp, sim::Speed::kSlow, -1.0, 0);
  CHECK_THROWS_WITH_AS(sim::ArmTrajectory{s}, doctest::Contains("duration_s"), std::invalid_argument);
  s.duration_s = 10.0;
  s.tpose_elbow_deg = 170.0;
  CHECK_THROWS_WITH_AS(sim::ArmTrajectory{s}, doctest::Contains("tpose_elbow_deg"), std::invalid_argument);
}

TEST_CASE("sim: sensor parameters from a file, and its mistakes named by line") {
  sim::SensorModelParams params;
  armtracker::io::parseSensorParams("# UM7 with a worse gyro\ngyro_scale_error = 0.01\ngyro_quantise = 0\n"
                         "mag_disturbance = 10 5 30 0 -20\nmag_disturbance = 20 1 0 5 0\n",
                         "s.txt", params);
  CHECK(params.gyro_scale_error == 0.01);
  CHECK_FALSE(params.gyro_quantise);
  REQUIRE(params.mag_disturbances.size() == 2);
  CHECK(params.mag_disturbances[0].field_G_ut == Vector3d(30, 0, -20));
  sim::SensorModelParams untouched;
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("\nwarp_drive = 9\n", "s.txt", untouched), doctest::Contains("s.txt:2: unknown sensor parameter 'warp_drive'"));
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("gyro_quantise = yes\n", "s.txt", untouched), doctest::Contains("expected 0 or 1"));
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("mag_disturbance = 1 2 3\n", "s.txt", untouched), doctest::Contains("expected 'start_s duration_s|stays x y z [ramp_s]'"));
  CHECK_THROWS_WITH(armtracker::io::parseSensorParams("rate_hz = -5\n", "s.txt", untouched), doctest::Contains("rate_hz"));
  CHECK(untouched.mag_disturbances.empty());
}

TEST_CASE("sim: a trajectory through explicit via-poses equals the spec's, poseAt and rest times invert it") {
  const sim::MotionSpec s = spec(sim::Motion::kGivingDirections, sim::Speed::kMedium, 12.0, 4);
  const sim::ArmTrajectory from_spec(s);
  const sim::ArmTrajectory from_via(from_spec.viaPoses());
  for (double t = -0.5; t < 13.0; t += 0.037) {
    // Same via-poses, same arithmetic: equal to rounding, which angleBetween resolves only to
    // ~3e-8 rad (2·acos of 1 − 1 ulp).
    CHECK(angleBetween(from_spec.q_G_from_upperarm(t), from_via.q_G_from_upperarm(t)) < 1e-7);
    // poseAt gives back the joint coordinates: the rotation and elbow they make are the same.
    const sim::JointPose pose = from_via.poseAt(t);
    CHECK(angleBetween(sim::shoulderRotation(pose), from_via.q_G_from_upperarm(t)) < 1e-7);  // atan2/hypot round trip, as above
    CHECK(pose.elbow_rad == doctest::Approx(from_via.elbow_rad(t)).epsilon(1e-12));
    // The next rest time is at or after t, and the arm is still there (every via-pose is at rest).
    const double rest_s = from_via.nextRestTime_s(t);
    CHECK(rest_s >= t);
    CHECK(from_via.angularVelocity_upperarm_rad_s(rest_s).norm() < 1e-3);  // central difference across a via-pose: O(h)
  }
  // Inside the T-pose hold the arm is at rest now; mid-move, at the end of that move.
  CHECK(from_via.nextRestTime_s(1.0) == 1.0);
  const double mid_move_s = 0.5 * (from_via.viaPoses()[1].t_s + from_via.viaPoses()[2].t_s);
  CHECK(from_via.nextRestTime_s(mid_move_s) == from_via.viaPoses()[2].t_s);

  std::vector<sim::ViaPose> bad = from_spec.viaPoses();
  bad[3].pose.elevation_rad = 4.0;
  CHECK_THROWS_WITH_AS(sim::ArmTrajectory{bad}, doctest::Contains("via_poses[3].pose.elevation_rad = 4"), std::invalid_argument);
  bad = from_spec.viaPoses();
  bad[2].t_s = bad[1].t_s - 1.0;
  CHECK_THROWS_WITH_AS(sim::ArmTrajectory{bad}, doctest::Contains("via_poses[2].t_s"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(sim::ArmTrajectory{std::vector<sim::ViaPose>{}}, doctest::Contains("no via-poses"), std::invalid_argument);
}

TEST_CASE("sim: a cue's via-poses start where the arm is and end in the cue's pose") {
  const sim::PersonParams params;
  const sim::JointPose from{0.3, 1.2, -0.4, 0.7};
  for (const sim::PersonCue cue : {sim::PersonCue::kHoldStill, sim::PersonCue::kElbowExtended, sim::PersonCue::kElbowFlexed,
                                   sim::PersonCue::kTurnEveryWay, sim::PersonCue::kTPose, sim::PersonCue::kFreeMotion}) {
    INFO(sim::personCueName(cue));
    const std::vector<sim::ViaPose> via = sim::cueViaPoses(cue, from, 7.0, params);
    REQUIRE_FALSE(via.empty());
    CHECK(via.front().t_s == 7.0);
    CHECK(angleBetween(sim::shoulderRotation(via.front().pose), sim::shoulderRotation(from)) == 0.0);
    const sim::JointPose& last = via.back().pose;
    switch (cue) {
      case sim::PersonCue::kHoldStill: CHECK(via.size() == 1); break;
      case sim::PersonCue::kElbowExtended: CHECK(last.elbow_rad == 0.0); break;
      case sim::PersonCue::kElbowFlexed: CHECK(last.elbow_rad * kDegPerRad == doctest::Approx(90.0)); break;
      case sim::PersonCue::kTPose:
      case sim::PersonCue::kFreeMotion:
        CHECK(angleBetween(sim::shoulderRotation(last), Quaterniond::Identity()) < 1e-7);  // angleBetween's resolution
        CHECK(last.elbow_rad * kDegPerRad == doctest::Approx(5.0));
        break;
      case sim::PersonCue::kTurnEveryWay:
        // Every turn of every run through the sequence is slow: its mean rate (distance over
        // duration) at most turn_rate_rad_s, a pause after it.
        CHECK(via.size() == 2 + 2 * (10 * static_cast<std::size_t>(params.turn_cycles) - 1));
        for (std::size_t i = 3; i < via.size(); i += 2) {
          CHECK(sim::poseDistance_rad(via[i - 1].pose, via[i].pose) / (via[i].t_s - via[i - 1].t_s) <=
                params.turn_rate_rad_s * (1.0 + 1e-12));  // rounding of the division
          CHECK(via[i - 1].t_s - via[i - 2].t_s == doctest::Approx(params.turn_hold_s));
        }
        break;
    }
    // A trajectory through them is valid (within the joint limits, times in order).
    CHECK_NOTHROW(sim::ArmTrajectory{via});
  }
  sim::PersonParams bad;
  bad.reaction_s = -1.0;
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("PersonParams.reaction_s = -1"), std::invalid_argument);
}

TEST_CASE("sim: turning every way sweeps the field seen by the IMU over most of the sphere, slowly") {
  const sim::PersonParams params;
  const sim::JointPose tpose{0.0, 90.0 * kRadPerDeg, 0.0, 5.0 * kRadPerDeg};
  const std::vector<sim::ViaPose> via = sim::cueViaPoses(sim::PersonCue::kTurnEveryWay, tpose, 0.0, params);
  const sim::ArmTrajectory trajectory(via);
  // One run through the sequence: from the first turn's pose (via[1]) to its return there.
  const double cycle_start_s = via[1].t_s;
  const double cycle_end_s = via[1 + 2 * 10].t_s;
  std::vector<Vector3d> field_sensor_ut;
  double peak_rate_rad_s = 0.0;
  for (const sim::SimSample& s : sim::simulate(trajectory, sim::SensorModelParams::ideal(), geometry(), cycle_end_s, 3)) {
    peak_rate_rad_s = std::max(peak_rate_rad_s, s.imu.gyro_sensor_rad_s.norm());
    if (s.t_s >= cycle_start_s) field_sensor_ut.push_back(s.imu.mag_sensor_ut);
  }
  const double coverage = armtracker::calibration::sphereCoverageFraction(field_sensor_ut);
  MESSAGE("one run of the turns: " << cycle_end_s - cycle_start_s << " s, field coverage " << 100.0 * coverage
                                   << " %, peak rate " << peak_rate_rad_s * kDegPerRad << " deg/s");
  // The wizard asks for 60 % (MagCalibrationParams::min_coverage_fraction): one run gives a
  // margin well over it, within the wizard's 60 s.
  CHECK(coverage > 0.75);
  CHECK(cycle_end_s - cycle_start_s < 45.0);
  CHECK(peak_rate_rad_s * kDegPerRad < 200.0);  // slow turns: minimum-jerk peaks of ~100 deg/s per coordinate
}
