// The robust filter's magnetometer model (robust_ukf_mag.cpp): the sphere fit that learns the
// hard iron, the learned noise of the turning test, the turning and return tests on a field
// that turns at constant strength, and the suites that measure them (sim/bench_suites.hpp).
// Seeds are fixed; the bounds are the measured values (docs/filters-and-results.md) with
// headroom, and what the previous filter did is far outside them.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "armtracker/eval/disturbed_trial.hpp"
#include "armtracker/eval/heading_deflection.hpp"
#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/filter/sphere_fit.hpp"
#include "armtracker/sim/bench_suites.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"

using namespace armtracker;

namespace {

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// The readings of a sensor turned to random directions in a field of strength radius_ut, with
// hard iron centre_ut and white noise.
RecursiveSphereFit fitOf(const Eigen::Vector3d& centre_ut, double radius_ut, double noise_ut, double strength_swing,
                         unsigned seed, int readings) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_ut);
  RecursiveSphereFit fit;
  for (int i = 0; i < readings; ++i) {
    // strength_swing: the field's strength changes from place to place by ± this fraction.
    const double strength = radius_ut * (1.0 + strength_swing * std::sin(0.01 * i));
    const Eigen::Vector3d z = centre_ut + strength * randomUnit(rng) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    fit.add(z, noise_ut, 1.0);
  }
  return fit;
}

struct SuiteMeans {
  double elbow_cm = 0.0;
  double wrist_cm = 0.0;
};

SuiteMeans suiteMeans(sim::BenchSuite suite) {
  const ArmTrackingParams params;
  SuiteMeans m;
  const auto trials = sim::benchSuite(suite, 2);
  for (const auto& trial : trials) {
    const ArmRecording recording = sim::toRecording(sim::simulateTrial(trial, params.geometry));
    const ArmErrors e = armErrors(trackRecording(recording, params), recording);
    m.elbow_cm += 100.0 * e.elbow_rmse_m / static_cast<double>(trials.size());
    m.wrist_cm += 100.0 * e.wrist_rmse_m / static_cast<double>(trials.size());
  }
  return m;
}

}  // namespace

TEST_CASE("sphere fit: the centre of readings on a sphere is found to a tenth of their noise, and its residual is 1") {
  const Eigen::Vector3d centre(2.0, -1.0, 3.0);
  const auto fit = fitOf(centre, 48.0, 0.2, 0.0, 7, 2000).solve({3.0, 48.0, 0.2}, 1.0);
  REQUIRE(fit);
  CHECK((fit->centre - centre).norm() < 0.05);
  CHECK(fit->radius == doctest::Approx(48.0).epsilon(0.001));
  CHECK(fit->residual_per_reading == doctest::Approx(1.0).epsilon(0.15));
  CHECK(fit->centre_covariance.diagonal().maxCoeff() < 0.01);
}

TEST_CASE("sphere fit: a field whose strength varies from place to place shows in the residual") {
  // ±5 % of 48 µT is 2.4 µT, twelve times the noise: no sphere explains it.
  const auto fit = fitOf(Eigen::Vector3d::Zero(), 48.0, 0.2, 0.05, 7, 2000).solve({3.0, 48.0, 0.2}, 1.0);
  REQUIRE(fit);
  CHECK(fit->residual_per_reading > 20.0);
}

TEST_CASE("sphere fit: with no turn the prior holds the centre, and correlated readings widen its covariance") {
  RecursiveSphereFit fit;
  for (int i = 0; i < 500; ++i) fit.add(Eigen::Vector3d(0.0, 24.0, -41.6), 0.2, 1.0);  // one direction only
  const auto alone = fit.solve({1.5, 48.0, 0.2}, 1.0);
  const auto correlated = fit.solve({1.5, 48.0, 0.2}, 10.0);
  REQUIRE(alone);
  REQUIRE(correlated);
  // Across the direction the readings say nothing: the prior's 1.5 µT remains.
  CHECK(alone->centre_covariance(0, 0) == doctest::Approx(1.5 * 1.5).epsilon(0.01));
  CHECK(correlated->centre_covariance(1, 1) == doctest::Approx(10.0 * alone->centre_covariance(1, 1)).epsilon(1e-9));
}

TEST_CASE("robust filter: the hard iron is learned from the motion, and the turning test's noise from the readings") {
  // A sensor instance with 3 µT of hard iron and no soft iron: h is then exactly the reading
  // minus the true field in the sensor frame.
  for (const double noise_ut : {0.2, 0.5}) {  // the UM7's HMC5883L, and a noisier part
    sim::SensorModelParams sensors;
    sensors.mag_hard_iron_ut = 3.0;
    sensors.mag_soft_iron = 0.0;
    sensors.mag_noise_ut = noise_ut;
    sensors.mag_quantise = false;
    sim::MotionSpec motion;
    motion.motion = sim::Motion::kHyperabductionAdduction;
    motion.speed = sim::Speed::kMedium;
    motion.duration_s = 60.0;
    motion.seed = 4;
    const ArmGeometry geometry;
    const auto samples = sim::simulate(sim::ArmTrajectory(motion), sensors, geometry, motion.duration_s, motion.seed);
    sim::SensorModelParams noiseless = sensors;
    noiseless.mag_noise_ut = 0.0;
    const auto exact = sim::simulate(sim::ArmTrajectory(motion), noiseless, geometry, motion.duration_s, motion.seed);
    const Eigen::Vector3d field_G = sim::earthField_G_ut(sensors);
    const Eigen::Vector3d true_hard_iron =
        exact.front().imu.mag_sensor_ut - exact.front().truth.q_G_from_imu.conjugate() * field_G;
    RobustUkf filter;
    for (const auto& s : samples) filter.update(s.imu);
    const double error_ut = (filter.state().mag_hard_iron_ut - true_hard_iron).norm();
    const double learned_noise_ut = std::sqrt(filter.state().mag_noise_var_ut2);
    std::printf("mag noise %.1f uT: hard iron %.2f uT, learned %.2f uT off; turning test's noise %.3f uT\n", noise_ut,
                true_hard_iron.norm(), error_ut, learned_noise_ut);
    CHECK(true_hard_iron.norm() == doctest::Approx(3.0).epsilon(1e-6));
    CHECK(error_ut < 0.5);
    // The test's noise is the field's departure from its quarter-second mean: the reading noise,
    // a little more (the mean has its own), never the 0.7 µT it started from.
    CHECK(learned_noise_ut == doctest::Approx(noise_ut).epsilon(0.3));
  }
}

TEST_CASE("robust filter: a field turned at constant strength is distrusted within 0.5 s, and used again soon after it goes") {
  // The disturbed suite's slow shoulder abduction: 8 µT across the field (a 18° turn of the
  // horizontal field, 3 % on the norm, which the strength test cannot see), ramped over 1 s.
  const auto trials = sim::benchSuite(sim::BenchSuite::kDisturbed, 1);
  const sim::BenchTrial& trial = trials[1];
  const sim::MagDisturbance& d = trial.sensors.mag_disturbances.front();
  REQUIRE(d.duration_s == 10.0);
  const auto samples = sim::simulateTrial(trial, ArmGeometry{});
  RobustUkf filter;
  double first_turning_s = -1.0;
  double last_distrusted_s = -1.0;
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> estimate, truth;
  for (const auto& s : samples) {
    filter.update(s.imu);
    if (!filter.initialized()) continue;
    const MagTrust trust = filter.diagnostics().mag_trust;
    if (trust == MagTrust::kTurning && first_turning_s < 0.0 && s.t_s >= d.start_s) first_turning_s = s.t_s;
    if (magDistrusted(trust)) last_distrusted_s = s.t_s;
    t_s.push_back(s.t_s);
    estimate.push_back(filter.orientation());
    truth.push_back(s.truth.q_G_from_imu);
  }
  // The filter works in ENU and the truth in G: their fixed offset is the baseline's.
  const auto deflection = eval::headingDeflection(t_s, estimate, truth, d.start_s, d.start_s + d.duration_s);
  std::printf("turning field: distrusted %.2f s after the onset, last distrusted %.2f s after the end; peak %.2f deg, "
              "left after 5 s %.2f deg\n",
              first_turning_s - d.start_s, last_distrusted_s - (d.start_s + d.duration_s), deflection.peak_deg,
              deflection.left_5s_deg.value_or(-1.0));
  CHECK(first_turning_s > d.start_s);
  CHECK(first_turning_s - d.start_s < 0.5);
  CHECK(last_distrusted_s - (d.start_s + d.duration_s) < 2.0);
  CHECK(deflection.peak_deg < 1.5);  // was 9° before the turning test
  REQUIRE(deflection.left_5s_deg);
  CHECK(*deflection.left_5s_deg < 1.0);
}

TEST_CASE("disturbed trial: the twin is the same run until the onset, and a trial without a disturbance is refused") {
  const ArmTrackingParams params;
  const sim::BenchTrial trial = sim::benchSuite(sim::BenchSuite::kDisturbed, 1).at(1);
  const eval::DisturbedTrialResult result = eval::evaluateDisturbedTrial(trial, params);
  // Same seed, same noise: before the field comes the two runs agree, so the deflection's
  // baseline is nil and all of it is the disturbance's. (Not to rounding: the lever-arm
  // alignment fits the whole recording, disturbance included, and turns G by a hair.)
  CHECK(std::abs(result.deflection.baseline_deg) < 1e-3);
  CHECK(result.deflection.peak_deg > 0.05);
  sim::BenchTrial undisturbed = trial;
  undisturbed.sensors.mag_disturbances.clear();
  CHECK_THROWS_AS(eval::evaluateDisturbedTrial(undisturbed, params), std::invalid_argument);
}

TEST_CASE("suites: turned fields deflect the heading little, and an uncalibrated 3 uT hard iron costs at most a millimetre") {
  const ArmTrackingParams params;
  double peak_sum = 0.0;
  double worst_left_5s = 0.0;
  const auto trials = sim::benchSuite(sim::BenchSuite::kDisturbed, 1);
  for (const auto& trial : trials) {
    // Against the undisturbed twin (eval/disturbed_trial.hpp): what the disturbance alone did.
    const eval::HeadingDeflection deflection = eval::evaluateDisturbedTrial(trial, params).deflection;
    peak_sum += deflection.peak_deg;
    if (deflection.left_5s_deg) worst_left_5s = std::max(worst_left_5s, *deflection.left_5s_deg);
  }
  const double mean_peak = peak_sum / static_cast<double>(trials.size());
  const SuiteMeans clean = suiteMeans(sim::BenchSuite::kClean);
  const SuiteMeans hard_iron = suiteMeans(sim::BenchSuite::kHardIron);
  std::printf("disturbed suite: mean peak %.2f deg, worst left after 5 s %.2f deg; clean %.2f / %.2f cm, "
              "hard iron %.2f / %.2f cm (elbow / wrist)\n",
              mean_peak, worst_left_5s, clean.elbow_cm, clean.wrist_cm, hard_iron.elbow_cm, hard_iron.wrist_cm);
  CHECK(mean_peak < 1.0);      // measured 0.48; the filter without the turning test: ~6
  CHECK(worst_left_5s < 1.5);  // the bound on every trial; measured 0.84
  CHECK(clean.elbow_cm < 0.62);
  CHECK(clean.wrist_cm < 1.08);
  CHECK(hard_iron.elbow_cm < clean.elbow_cm + 0.1);
  CHECK(hard_iron.wrist_cm < clean.wrist_cm + 0.15);
}
