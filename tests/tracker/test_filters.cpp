// Orientation filters on synthetic streams with known truth: integration, convergence,
// accuracy at rest, robustness to the paper's weak points, bad samples, long-run health.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/io/filter_params_io.hpp"
#include "armtracker/io/text_file.hpp"
#include "support/synthetic_imu.hpp"
#include "support/test_support.hpp"

using namespace armtracker;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Realistic noise of a UM7-class IMU at 100 Hz (datasheet-order figures).
test::SyntheticParams noisyStatic(double duration_s, unsigned seed) {
  test::SyntheticParams p;
  p.duration_s = duration_s;
  p.q0_world_from_sensor = so3::exp(Vector3d(0.3, -0.2, 1.0));
  p.gyro_noise_rad_s = 0.003;
  p.accel_noise_mps2 = 0.03;
  p.mag_noise_ut = 0.3;
  p.seed = seed;
  return p;
}

double finalErrorDeg(OrientationFilter& filter, const test::SyntheticStream& stream) {
  for (const auto& s : stream.samples) filter.update(s);
  return test::angleDeg(filter.orientation(), stream.truth_q_world_from_sensor.back());
}

bool symmetricPositiveDefinite(const ukf::Mat<6, 6>& P) {
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * P.cwiseAbs().maxCoeff()) return false;
  return Eigen::LLT<ukf::Mat<6, 6>>(P).info() == Eigen::Success;
}

}  // namespace

TEST_CASE("filters: the robust filter's strapdown predict integrates a constant rate to the closed form") {
  // q(T) = q0 ⊗ exp(ω T) for a constant body rate ω about a tilted axis.
  RobustUkf filter;
  test::SyntheticParams p;
  p.duration_s = 0.02;
  filter.update(test::makeStream(p).samples[0]);  // initialise at identity-like attitude
  // A known bias: with its uncertainty the unscented mean would (rightly) differ from the
  // central path at second order; here the closed form is the exact answer.
  auto state = filter.state();
  state.covariance = ukf::Mat<6, 6>::Identity() * 1e-14;
  filter.setState(state);
  const Quaterniond q0 = filter.state().x.q_world_from_sensor;
  const Vector3d rate(0.3, -1.2, 2.0);
  for (int i = 0; i < 1000; ++i) filter.predict(rate, 0.01);
  const Quaterniond expected = q0 * so3::exp(rate * 10.0);
  // Rounding over 1000 products only.
  CHECK(so3::angleBetween(filter.state().x.q_world_from_sensor, expected) < 1e-9);
}

TEST_CASE("filters: a static sensor's error stays below 0.5 degrees with realistic noise and gyro bias") {
  for (const std::string name : {"robust", "madgwick"}) {
    auto p = noisyStatic(60.0, 31);
    p.gyro_bias_rad_s = Vector3d(0.5, -0.3, 0.4) * kRadPerDeg;  // turn-on bias the robust filter must learn
    auto filter = makeFilter(name, FilterConfig{});
    const double error_deg = finalErrorDeg(*filter, test::makeStream(p));
    INFO(name << ": " << error_deg << " deg");
    CHECK(error_deg < 0.5);
  }
  // The paper's filter has no bias state: check it without bias.
  auto filter = makeFilter("paper", FilterConfig{});
  const double error_deg = finalErrorDeg(*filter, test::makeStream(noisyStatic(60.0, 32)));
  INFO("paper: " << error_deg << " deg");
  CHECK(error_deg < 0.5);
}

TEST_CASE("filters: the robust filter learns a gyro bias at rest") {
  auto p = noisyStatic(30.0, 33);
  const Vector3d bias(0.01, -0.006, 0.008);  // rad/s, ~0.5 °/s
  p.gyro_bias_rad_s = bias;
  RobustUkf filter;
  for (const auto& s : test::makeStream(p).samples) filter.update(s);
  // Rest detection averages the gyro: 30 s of 0.003 rad/s noise leave ~1e-4 rad/s.
  CHECK((filter.state().x.gyro_bias_sensor_rad_s - bias).norm() < 5e-4);
}

TEST_CASE("filters: convergence from a 40 degree wrong initial orientation") {
  for (const std::string name : {"robust", "paper", "madgwick"}) {
    auto p = noisyStatic(30.0, 34);
    const auto stream = test::makeStream(p);
    auto filter = makeFilter(name, FilterConfig{});
    filter->update(stream.samples[0]);
    // Knock the estimate off by 40° about a tilted axis, keep everything else.
    const Quaterniond knock = so3::exp(Vector3d(0.4, 0.3, 0.5).normalized() * 40.0 * kRadPerDeg);
    if (auto* robust = dynamic_cast<RobustUkf*>(filter.get())) {
      auto state = robust->state();
      state.x.q_world_from_sensor = knock * state.x.q_world_from_sensor;
      state.covariance.topLeftCorner<3, 3>() *= 100.0;  // it knows it may be far off
      robust->setState(state);
    } else if (auto* paper = dynamic_cast<PaperUkf*>(filter.get())) {
      auto state = paper->state();
      state.x.q_world_from_sensor = knock * state.x.q_world_from_sensor;
      paper->setState(state);
    } else {
      continue;  // Madgwick has no state setter; its convergence is the gradient step's
    }
    REQUIRE(test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor[0]) > 35.0);
    for (std::size_t i = 1; i < stream.samples.size(); ++i) filter->update(stream.samples[i]);
    const double error_deg = test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor.back());
    INFO(name << ": " << error_deg << " deg after 30 s");
    CHECK(error_deg < 1.0);
  }
}

TEST_CASE("filters: tracking a tumbling sensor with noise") {
  test::SyntheticParams p = noisyStatic(60.0, 35);
  p.rate_sensor_rad_s = [](double t) {
    return Vector3d(1.5 * std::sin(0.9 * t), 1.0 * std::sin(1.3 * t + 1.0), 2.0 * std::sin(0.4 * t + 2.0));
  };
  p.gyro_bias_rad_s = Vector3d(0.2, -0.1, 0.3) * kRadPerDeg;
  const auto stream = test::makeStream(p);
  for (const std::string name : {"robust", "paper", "madgwick"}) {
    auto filter = makeFilter(name, FilterConfig{});
    double sum_sq = 0.0;
    for (std::size_t i = 0; i < stream.samples.size(); ++i) {
      filter->update(stream.samples[i]);
      const double e = test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor[i]);
      if (i > 1000) sum_sq += e * e;
    }
    const double rmse = std::sqrt(sum_sq / static_cast<double>(stream.samples.size() - 1001));
    INFO(name << ": RMSE " << rmse << " deg");
    CHECK(rmse < 2.0);  // pure rotation, calibrated sensors: every filter must do well
  }
}

TEST_CASE("filters: rapid linear accelerations barely tilt the robust filter (the paper's weak point)") {
  // Still for 5 s (the paper's initial T-pose), then shaken along world x without turning:
  // 0.5 Hz at 3 m/s² (a brisk reach, ±0.3 m), then 1 Hz at 6 m/s² (rapid, ±0.15 m).
  test::SyntheticParams p = noisyStatic(65.0, 36);
  p.linear_accel_world_mps2 = [](double t) -> Vector3d {
    if (t < 5.0) return Vector3d::Zero();
    if (t < 35.0) return Vector3d(3.0 * std::sin(2.0 * kPi * 0.5 * t), 0.0, 0.0);
    return Vector3d(6.0 * std::sin(2.0 * kPi * 1.0 * t), 0.0, 0.0);
  };
  const auto stream = test::makeStream(p);
  double robust_rms = 0.0, paper_rms = 0.0;
  for (const std::string name : {"robust", "paper"}) {
    auto filter = makeFilter(name, FilterConfig{});
    double sum_sq = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < stream.samples.size(); ++i) {
      filter->update(stream.samples[i]);
      if (stream.samples[i].t_s < 5.0) continue;
      const double e = test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor[i]);
      sum_sq += e * e;
      ++count;
    }
    (name == "robust" ? robust_rms : paper_rms) = std::sqrt(sum_sq / static_cast<double>(count));
  }
  INFO("RMS error while shaken: robust " << robust_rms << " deg, paper " << paper_rms << " deg");
  // Measured: 0.91° against 1.32°.
  CHECK(robust_rms < 1.2);
  CHECK(robust_rms < 0.8 * paper_rms);
}

TEST_CASE("filters: a magnetic disturbance is rejected and never tilts the robust filter") {
  test::SyntheticParams p = noisyStatic(40.0, 37);
  auto stream = test::makeStream(p);
  // From 10 s to 30 s a magnet adds a body-fixed 30 µT field (norm and dip change).
  for (auto& s : stream.samples) {
    if (s.t_s >= 10.0 && s.t_s < 30.0) s.mag_sensor_ut += Vector3d(20.0, -15.0, 16.0);
  }
  RobustUkf robust;
  PaperUkf paper;
  double robust_worst = 0.0, paper_worst = 0.0;
  for (std::size_t i = 0; i < stream.samples.size(); ++i) {
    robust.update(stream.samples[i]);
    paper.update(stream.samples[i]);
    if (i > 500) {
      robust_worst = std::max(robust_worst, test::angleDeg(robust.orientation(), stream.truth_q_world_from_sensor[i]));
      paper_worst = std::max(paper_worst, test::angleDeg(paper.orientation(), stream.truth_q_world_from_sensor[i]));
    }
  }
  INFO("worst error robust " << robust_worst << " deg, paper " << paper_worst << " deg");
  CHECK(robust.state().mag_disturbed > 1500);  // most of the 2000 disturbed samples
  CHECK(robust_worst < 0.5);
  CHECK(paper_worst > 5.0);  // the paper's filter follows the magnet
}

TEST_CASE("filters: the heading update turns the estimate about the vertical only") {
  RobustUkf filter;
  const auto stream = test::makeStream(noisyStatic(1.0, 38));
  filter.update(stream.samples[0]);
  auto state = filter.state();
  // A 5° tilt error and a 20° heading error, with correlated uncertainty.
  state.x.q_world_from_sensor = so3::exp(Vector3d(0.0, 5.0, 20.0) * kRadPerDeg) * state.x.q_world_from_sensor;
  state.covariance(0, 2) = state.covariance(2, 0) = 0.5 * state.covariance(0, 0);
  filter.setState(state);
  const Vector3d up_before = filter.state().x.q_world_from_sensor.conjugate() * Vector3d::UnitZ();
  filter.correctMag(stream.samples[1].mag_sensor_ut, Vector3d::Zero(), 0.01);
  const Vector3d up_after = filter.state().x.q_world_from_sensor.conjugate() * Vector3d::UnitZ();
  REQUIRE(filter.diagnostics().mag_used);
  // "Up" in the sensor frame is unchanged by a rotation about the world vertical.
  CHECK((up_after - up_before).norm() < 1e-12);
  CHECK(so3::angleBetween(filter.state().x.q_world_from_sensor, state.x.q_world_from_sensor) > 1e-4);
}

TEST_CASE("filters: NaN, inf and saturated readings are rejected, counted and never reach the state") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto stream = test::makeStream(noisyStatic(5.0, 39));
  for (std::size_t i = 100; i < 110; ++i) stream.samples[i].gyro_sensor_rad_s.x() = nan;
  for (std::size_t i = 200; i < 205; ++i) stream.samples[i].accel_sensor_mps2.y() = inf;
  for (std::size_t i = 300; i < 303; ++i) stream.samples[i].mag_sensor_ut.z() = 1e6;  // saturated
  for (std::size_t i = 400; i < 402; ++i) stream.samples[i].accel_sensor_mps2.x() = 500.0;  // beyond range
  for (const std::string name : {"robust", "paper", "madgwick"}) {
    auto filter = makeFilter(name, FilterConfig{});
    for (const auto& s : stream.samples) {
      filter->update(s);
      REQUIRE(filter->orientation().coeffs().allFinite());
    }
    const auto& r = filter->rejections();
    CHECK(r.bad_gyro == 10);
    CHECK(r.bad_accel == 7);
    CHECK(r.bad_mag == 3);
    CHECK(test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor.back()) < 1.0);
  }
}

TEST_CASE("filters: repeated, backwards and missing time stamps and gaps are handled") {
  auto stream = test::makeStream(noisyStatic(5.0, 40));
  stream.samples[50].t_s = stream.samples[49].t_s;                        // repeated
  stream.samples[80].t_s = stream.samples[79].t_s - 0.005;                // slightly backwards
  stream.samples[120].t_s = std::numeric_limits<double>::quiet_NaN();     // missing
  for (std::size_t i = 200; i < stream.samples.size(); ++i) stream.samples[i].t_s += 2.0;  // a 2 s dropout
  for (const std::string name : {"robust", "paper", "madgwick"}) {
    auto filter = makeFilter(name, FilterConfig{});
    for (const auto& s : stream.samples) filter->update(s);
    CHECK(filter->rejections().bad_time == 3);
    CHECK(filter->rejections().gaps == 1);
    CHECK(filter->orientation().coeffs().allFinite());
    CHECK(test::angleDeg(filter->orientation(), stream.truth_q_world_from_sensor.back()) < 1.0);
  }
}

TEST_CASE("filters: the sample clock keeps jitter, replaces bad stamps and caps gaps") {
  SampleClock clock({0.01, 0.1});
  CHECK(clock.advance(0.0).dt_s == 0.0);
  CHECK(clock.advance(0.011).dt_s == doctest::Approx(0.011));   // jitter kept
  CHECK(clock.periodEstimate_s() == doctest::Approx(0.011));    // first measured step
  const auto repeated = clock.advance(0.011);
  CHECK_FALSE(repeated.stamp_ok);
  CHECK(repeated.dt_s == doctest::Approx(0.011));
  CHECK(clock.advance(0.033).dt_s == doctest::Approx(0.011));   // the repeat was credited one period
  const auto gap = clock.advance(1.033);
  CHECK(gap.dt_s == doctest::Approx(0.1));
  CHECK(gap.gap_s == doctest::Approx(0.9));
  const auto reset = clock.advance(0.5);  // the sender's clock restarted
  CHECK_FALSE(reset.stamp_ok);
  CHECK(clock.advance(0.51).dt_s == doctest::Approx(0.01));
}

TEST_CASE("filters: one million noisy steps keep the state finite and the covariance symmetric positive definite") {
  // Motion, noise, bias, disturbances, bad samples and jittered stamps, mixed.
  std::mt19937 rng(41);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RobustUkf robust;
  PaperUkf paper;
  Quaterniond q = Quaterniond::Identity();
  double t = 0.0;
  std::size_t robust_bad = 0, paper_bad = 0;
  const std::size_t steps = 1000000;
  for (std::size_t i = 0; i < steps; ++i) {
    const double phase = static_cast<double>(i % 60000) / 6000.0;  // 10 phases of 60 s
    const bool resting = phase < 2.0;
    const double k = static_cast<double>(i);
    const Vector3d rate = resting ? Vector3d::Zero()
                                  : Vector3d(3.0 * std::sin(0.001 * k), 2.0 * std::cos(0.0013 * k), 4.0 * std::sin(0.0007 * k + 1));
    t += 0.01 * (1.0 + 0.1 * (u(rng) - 0.5));
    q = (q * so3::exp(rate * 0.01)).normalized();
    ImuSample s;
    s.t_s = t;
    s.gyro_sensor_rad_s = rate + Vector3d(0.01, -0.02, 0.005) + 0.01 * Vector3d(n(rng), n(rng), n(rng));
    const Vector3d shake = phase > 8.0 ? Vector3d(20.0 * n(rng), 20.0 * n(rng), 10.0 * n(rng)) : Vector3d::Zero();
    s.accel_sensor_mps2 = q.conjugate() * (Vector3d(0, 0, 9.81) + shake) + 0.05 * Vector3d(n(rng), n(rng), n(rng));
    s.mag_sensor_ut = q.conjugate() * test::kFieldEnuUt + 0.5 * Vector3d(n(rng), n(rng), n(rng));
    if (phase > 5.0 && phase < 6.0) s.mag_sensor_ut += Vector3d(40.0, 10.0, -30.0);  // magnet
    if (u(rng) < 1e-3) s.gyro_sensor_rad_s.y() = std::numeric_limits<double>::quiet_NaN();
    if (u(rng) < 1e-3) s.t_s = t - 0.02;
    robust.update(s);
    paper.update(s);
    if (!robust.orientation().coeffs().allFinite() || !symmetricPositiveDefinite(robust.state().covariance)) ++robust_bad;
    if (!paper.orientation().coeffs().allFinite() || !symmetricPositiveDefinite(paper.state().covariance)) ++paper_bad;
  }
  std::printf("1e6 steps: robust %llu covariance repairs, %llu mag rejections; paper %llu repairs\n",
              static_cast<unsigned long long>(robust.state().covariance_repairs),
              static_cast<unsigned long long>(robust.state().mag_disturbed),
              static_cast<unsigned long long>(paper.state().covariance_repairs));
  CHECK(robust_bad == 0);
  CHECK(paper_bad == 0);
  CHECK(robust.state().covariance_repairs == 0);
  CHECK(paper.state().covariance_repairs == 0);
}

TEST_CASE("filters: T-pose initialisation reports in the IMU frame at the start (paper Fig. 1)") {
  // Noise-free: G is defined by the first reading, so its noise would move G itself.
  test::SyntheticParams p;
  p.duration_s = 2.0;
  p.q0_world_from_sensor = so3::exp(Vector3d(0.3, -0.2, 1.0));
  const auto stream = test::makeStream(p);
  for (const std::string name : {"robust", "paper"}) {
    FilterConfig config;
    config.setInitMode(InitMode::kTPose);
    auto filter = makeFilter(name, config);
    for (const auto& s : stream.samples) filter->update(s);
    // Static: the sensor is still where it started, so q_G_from_sensor = identity.
    CHECK(test::angleDeg(filter->orientation(), Quaterniond::Identity()) < 0.01);
  }
}

TEST_CASE("filters: invalid params and unknown filter names are refused with the field named") {
  RobustUkfParams bad;
  bad.mag_heading_noise_rad = -1.0;
  CHECK_THROWS_WITH_AS(RobustUkf{bad}, doctest::Contains("mag_heading_noise_rad = -1"), std::invalid_argument);
  PaperUkfParams bad_paper;
  bad_paper.unscented.alpha = 0.0;
  CHECK_THROWS_WITH_AS(PaperUkf{bad_paper}, doctest::Contains("unscented.alpha"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(makeFilter("vqf", FilterConfig{}), doctest::Contains("robust, paper, madgwick"), std::invalid_argument);
}

TEST_CASE("filters: params files set fields by name and name the line of a mistake") {
  FilterConfig config;
  io::parseFilterParams("# tuning\nrobust.mag_heading_noise_rad = 0.25\n\npaper.unscented.alpha=0.5  # wider\n", "p.txt", config);
  CHECK(config.robust.mag_heading_noise_rad == 0.25);
  CHECK(config.paper.unscented.alpha == 0.5);
  FilterConfig untouched;
  CHECK_THROWS_WITH(io::parseFilterParams("robust.bogus = 1\n", "p.txt", untouched), doctest::Contains("p.txt:1: unknown parameter 'robust.bogus'"));
  CHECK_THROWS_WITH(io::parseFilterParams("\nrobust.mag_nis_gate = abc\n", "p.txt", untouched), doctest::Contains("p.txt:2:"));
  CHECK_THROWS_WITH(io::parseFilterParams("robust.mag_nis_gate\n", "p.txt", untouched), doctest::Contains("expected 'name = value'"));
  CHECK_THROWS_WITH(io::parseFilterParams("robust.accel_lowpass_s = -3\n", "p.txt", untouched), doctest::Contains("accel_lowpass_s"));
  CHECK(untouched.robust.mag_nis_gate == FilterConfig{}.robust.mag_nis_gate);  // nothing half-applied
}

TEST_CASE("filters: a params file written by formatFilterParams reads back bit for bit, and its write replaces the file whole") {
  // Every field moved off its default by a random factor (fixed seed 11), values with no short
  // decimal form among them: the writer's shortest round-trip text must give them back exactly.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> factor(1.01, 1.3);
  FilterConfig config;
  config.robust.mag_heading_noise_rad = 0.1 / 3.0;
  config.robust.accel_direction_noise *= factor(rng);
  config.robust.gyro_noise_rad_per_sqrt_s *= factor(rng);
  config.robust.mag_nis_gate *= factor(rng);
  config.paper.unscented.alpha *= factor(rng);
  config.paper.mag_noise_ut *= factor(rng);
  config.madgwick.beta_rad_s *= factor(rng);
  const std::string text = io::formatFilterParams(config, "two\ncomment lines");
  CHECK(text.rfind("# two\n# comment lines\n", 0) == 0);
  FilterConfig back;
  io::parseFilterParams(text, "written.txt", back);
  CHECK(io::formatFilterParams(back) == io::formatFilterParams(config));  // every field, not just these
  CHECK(back.robust.mag_heading_noise_rad == config.robust.mag_heading_noise_rad);
  CHECK(back.robust.accel_direction_noise == config.robust.accel_direction_noise);
  CHECK(back.paper.unscented.alpha == config.paper.unscented.alpha);
  CHECK(back.madgwick.beta_rad_s == config.madgwick.beta_rad_s);
  // Each key once: every line a field the reader knows (a wrong key would have thrown above).
  CHECK(text.find("robust.mag_heading_noise_rad = ") != std::string::npos);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("armtracker-params-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "p.txt";
  io::writeTextFile(file, "robust.mag_nis_gate = 5\n");
  io::writeFilterParams(file, config);
  FilterConfig loaded;
  io::loadFilterParams(file, loaded);
  CHECK(loaded.robust.accel_direction_noise == config.robust.accel_direction_noise);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}) == 1);  // no temporary left
  // A folder that does not exist: the error names the file, and nothing is left behind.
  CHECK_THROWS_WITH(io::writeFilterParams(dir / "missing" / "p.txt", config), doctest::Contains("missing/p.txt"));
  std::filesystem::remove_all(dir);
}
