// SO(3) helpers: the exponential chart, its inverse, and the conventions of conventions.hpp.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"
#include "support/test_support.hpp"

using namespace armtracker;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
Vector3d randomRotvec(std::mt19937& rng, double max_angle_rad) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, max_angle_rad);
  return Vector3d(n(rng), n(rng), n(rng)).normalized() * u(rng);
}
}  // namespace

TEST_CASE("so3: exp agrees with the axis-angle rotation, on both sides of the series switch") {
  std::mt19937 rng(7);
  for (double max_angle : {1e-8, 1e-3, 0.2, 0.3, 3.0}) {
    for (int i = 0; i < 200; ++i) {
      const Vector3d v = randomRotvec(rng, max_angle);
      const Quaterniond reference(Eigen::AngleAxisd(v.norm(), v.norm() > 0 ? v.normalized() : Vector3d::UnitX()));
      const Quaterniond q = so3::exp(v);
      CHECK(std::abs(q.norm() - 1.0) < 1e-14);  // unit to rounding
      // Component-wise here on purpose: exp has a defined sign (w ≥ 0 for |v| ≤ π).
      CHECK((q.coeffs() - reference.coeffs()).norm() < 1e-14);
    }
  }
}

TEST_CASE("so3: log inverts exp for identity, near-identity and random rotations") {
  std::mt19937 rng(8);
  CHECK(so3::log(Quaterniond::Identity()).norm() == 0.0);
  for (double max_angle : {1e-8, 1e-4, 0.25, 1.0, 3.1}) {
    for (int i = 0; i < 200; ++i) {
      const Vector3d v = randomRotvec(rng, max_angle);
      CHECK((so3::log(so3::exp(v)) - v).norm() < 1e-12 * std::max(1.0, v.norm()));
      // q and -q are one rotation: log is sign-invariant.
      const Quaterniond q = so3::exp(v);
      CHECK((so3::log(Quaterniond(-q.w(), -q.x(), -q.y(), -q.z())) - v).norm() < 1e-12);
    }
  }
}

TEST_CASE("so3: localCoordinates(x, retract(x, d)) = d (the retraction round trip)") {
  std::mt19937 rng(9);
  for (double max_angle : {1e-8, 0.01, 0.5, 2.5}) {
    for (int i = 0; i < 200; ++i) {
      const Quaterniond x = so3::exp(randomRotvec(rng, 3.1));
      const Vector3d d = randomRotvec(rng, max_angle);
      CHECK((so3::localCoordinatesLeft(x, so3::retractLeft(x, d)) - d).norm() < 1e-11);
    }
  }
}

TEST_CASE("so3: Hamilton product, active rotation and target_from_source composition") {
  // +90° about z takes x onto y (active rotation, right-handed).
  const Quaterniond q_b_from_a = so3::exp(Vector3d(0, 0, kPi / 2));
  CHECK((q_b_from_a * Vector3d::UnitX() - Vector3d::UnitY()).norm() < 1e-15);
  // Chains compose right to left: q_c_from_a = q_c_from_b * q_b_from_a.
  const Quaterniond q_c_from_b = so3::exp(Vector3d(kPi / 2, 0, 0));
  const Quaterniond q_c_from_a = q_c_from_b * q_b_from_a;
  CHECK((q_c_from_a * Vector3d::UnitX() - q_c_from_b * Vector3d::UnitY()).norm() < 1e-15);
  CHECK((q_c_from_a * Vector3d::UnitX() - Vector3d::UnitZ()).norm() < 1e-15);
}

TEST_CASE("so3: angleBetween is the geodesic angle and ignores the quaternion sign") {
  const Quaterniond a = so3::exp(Vector3d(0.1, -0.2, 0.3));
  const Quaterniond b = so3::exp(Vector3d(0.1, -0.2, 0.3) + Vector3d(0, 0.05, 0));
  const double expected = so3::log(b * a.conjugate()).norm();
  CHECK(so3::angleBetween(a, b) == doctest::Approx(expected).epsilon(1e-6));
  CHECK(so3::angleBetween(a, Quaterniond(-b.w(), -b.x(), -b.y(), -b.z())) == doctest::Approx(expected).epsilon(1e-6));
}

TEST_CASE("so3: heading about up and angle wrapping") {
  CHECK(so3::headingAboutUp(Vector3d(0, 1, -2)) == doctest::Approx(0.0));
  // A field pointing north-west (x < 0) is north turned by +45° about +z.
  CHECK(so3::headingAboutUp(Vector3d(-1, 1, -3)) == doctest::Approx(kPi / 4));
  CHECK(so3::headingAboutUp(so3::exp(Vector3d(0, 0, 0.7)) * Vector3d(0, 1, -2)) == doctest::Approx(0.7));
  CHECK(so3::wrapAngle(3 * kPi / 2) == doctest::Approx(-kPi / 2));
  CHECK(so3::wrapAngle(-kPi) == doctest::Approx(kPi));
  CHECK(so3::wrapAngle(0.3) == doctest::Approx(0.3));
}
