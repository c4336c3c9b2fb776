// Initialisation from accelerometer + magnetometer, the BROAD error metrics, and Madgwick's
// gradient: small pieces whose formulas the filters and the benchmark rest on.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/eval/orientation_metrics.hpp"
#include "armtracker/filter/initialization.hpp"
#include "armtracker/filter/madgwick.hpp"
#include "armtracker/math/so3.hpp"
#include "support/test_support.hpp"

using namespace armtracker;
using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST_CASE("init: accelerometer + magnetometer give the ENU orientation they were made from") {
  std::mt19937 rng(51);
  std::normal_distribution<double> n(0.0, 1.0);
  const Vector3d field_enu(0.0, 20.0, -40.0);
  for (int i = 0; i < 100; ++i) {
    const Quaterniond q_enu_from_sensor = so3::exp(Vector3d(n(rng), n(rng), n(rng)));
    const Vector3d accel = q_enu_from_sensor.conjugate() * Vector3d(0, 0, 9.81);
    const Vector3d mag = q_enu_from_sensor.conjugate() * field_enu;
    const auto q = orientationFromAccMag(accel, mag);
    REQUIRE(q.has_value());
    CHECK(test::angleDeg(*q, q_enu_from_sensor) < 1e-9);
    const Vector3d reference = referenceFieldEnu(*q, mag);
    CHECK((reference - field_enu).norm() < 1e-9);
  }
  // A field along gravity has no heading: refused, not guessed.
  CHECK_FALSE(orientationFromAccMag(Vector3d(0, 0, 9.81), Vector3d(0, 0, -40)).has_value());
  CHECK_FALSE(orientationFromAccMag(Vector3d::Zero(), Vector3d(0, 20, -40)).has_value());
}

TEST_CASE("metrics: pure heading and pure tilt errors split as BROAD defines them") {
  const Quaterniond truth = so3::exp(Vector3d(0.2, -0.4, 1.1));
  // The error e = q_est ⊗ q_ref⁻¹ is in the earth frame: 10° about up is pure heading.
  const auto heading = eval::errorAnglesDeg(so3::exp(Vector3d(0, 0, 10.0 * kRadPerDeg)) * truth, truth);
  CHECK(heading.total == doctest::Approx(10.0).epsilon(1e-9));
  CHECK(heading.heading == doctest::Approx(10.0).epsilon(1e-9));
  CHECK(heading.inclination == doctest::Approx(0.0).epsilon(1e-6));
  const auto tilt = eval::errorAnglesDeg(so3::exp(Vector3d(5.0 * kRadPerDeg, 0, 0)) * truth, truth);
  CHECK(tilt.total == doctest::Approx(5.0).epsilon(1e-9));
  CHECK(tilt.heading == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(tilt.inclination == doctest::Approx(5.0).epsilon(1e-9));
}

TEST_CASE("metrics: the RMSE counts movement samples with a known reference, and shows a NaN estimate") {
  const Quaterniond truth = so3::exp(Vector3d(0.2, -0.4, 1.1));
  const Quaterniond off_by_3 = so3::exp(Vector3d(0, 0, 3.0 * kRadPerDeg)) * truth;
  const Quaterniond off_by_4 = so3::exp(Vector3d(0, 0, 4.0 * kRadPerDeg)) * truth;
  const double nan = std::nan("");
  const Quaterniond unknown(nan, nan, nan, nan);
  const std::vector<Quaterniond> estimate{off_by_3, off_by_4, off_by_3, off_by_4};
  const std::vector<Quaterniond> reference{truth, truth, unknown, truth};
  const std::vector<unsigned char> movement{1, 1, 1, 0};
  const auto rmse = eval::orientationRmse(estimate, reference, movement);
  CHECK(rmse.samples == 2);  // the third has no reference, the fourth is not in motion
  CHECK(rmse.rmse_deg.total == doctest::Approx(std::sqrt((9.0 + 16.0) / 2.0)).epsilon(1e-9));
  const std::vector<Quaterniond> broken{off_by_3, unknown, off_by_3, off_by_4};
  CHECK(std::isnan(eval::orientationRmse(broken, reference, movement).rmse_deg.total));
}

TEST_CASE("madgwick: the closed-form objective gradient equals the numerical gradient of |f|^2 / 2") {
  std::mt19937 rng(52);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Quaterniond q = so3::exp(Vector3d(n(rng), n(rng), n(rng)));
    const Vector3d world_dirs[2] = {Vector3d::UnitZ(), Vector3d(0.0, 0.5, -0.8660254)};
    const Vector3d sensor_dirs[2] = {Vector3d(n(rng), n(rng), n(rng)).normalized(),
                                     Vector3d(n(rng), n(rng), n(rng)).normalized()};
    // f(q) = R(q)ᵀ d − s with R(q)ᵀ d computed as q* d q for any (non-unit) 4-vector q.
    const auto objective = [&](const Eigen::Vector4d& c) {
      const Quaterniond p(c(0), c(1), c(2), c(3));
      double half_sq = 0.0;
      for (int i = 0; i < 2; ++i) {
        const Quaterniond d(0.0, world_dirs[i].x(), world_dirs[i].y(), world_dirs[i].z());
        const Vector3d v = (p.conjugate() * d * p).vec();
        half_sq += 0.5 * (v - sensor_dirs[i]).squaredNorm();
      }
      return half_sq;
    };
    const Eigen::Vector4d c(q.w(), q.x(), q.y(), q.z());
    Eigen::Vector4d numeric;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d step = Eigen::Vector4d::Zero();
      step(k) = 1e-6;
      numeric(k) = (objective(c + step) - objective(c - step)) / 2e-6;
    }
    const Eigen::Vector4d analytic = MadgwickFilter::objectiveGradient(q, world_dirs, sensor_dirs, 2);
    // Central differences: error O(h²) ≈ 1e-12, plus rounding ≈ 1e-10.
    CHECK((analytic - numeric).norm() < 1e-7);
  }
}
