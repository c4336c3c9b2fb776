// The generic unscented filter: exact on linear maps, intrinsic means on SO(3), and the
// attitude-marginal transform equal to the full one where it applies.
#include <doctest/doctest.h>

#include <random>

#include "armtracker/sensors/imu_sample.hpp"

#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/filter/unscented.hpp"
#include "armtracker/math/so3.hpp"

using namespace armtracker;
using ukf::Mat;
using ukf::Vec;

namespace {

// R⁴ as a (flat) manifold, to check the transform itself.
struct EuclideanModel {
  using State = Vec<4>;
  static constexpr int kDim = 4;
  static State retract(const State& x, const Vec<4>& d) { return x + d; }
  static Vec<4> localCoordinates(const State& x, const State& y) { return y - x; }
  static State normalize(const State& x) { return x; }
};

Mat<4, 4> randomSpd(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Mat<4, 4> a;
  for (int i = 0; i < 16; ++i) a(i) = n(rng);
  return a * a.transpose() + 0.1 * Mat<4, 4>::Identity();
}

}  // namespace

TEST_CASE("unscented: predict reproduces the mean and covariance of a linear map exactly") {
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const double alpha : {1e-3, 0.5, 1.0}) {
    const auto w = ukf::SigmaWeights<4>::make({alpha, 2.0, 0.0});
    Mat<4, 4> A;
    for (int i = 0; i < 16; ++i) A(i) = n(rng);
    const Vec<4> c(1.0, -2.0, 0.5, 3.0);
    Vec<4> x(n(rng), n(rng), n(rng), n(rng));
    Mat<4, 4> P = randomSpd(rng);
    const Mat<4, 4> Q = 0.01 * Mat<4, 4>::Identity();
    const Vec<4> expected_mean = A * x + c;
    const Mat<4, 4> expected_cov = A * P * A.transpose() + Q;
    REQUIRE(ukf::predict<EuclideanModel>(x, P, w, [&](const Vec<4>& s) -> Vec<4> { return A * s + c; }, Q));
    // Rounding only: weights of order 1/α² cancel, so allow 1e-9 relative at α = 1e-3.
    CHECK((x - expected_mean).norm() < 1e-8 * (1.0 + expected_mean.norm()));
    CHECK((P - expected_cov).norm() < 1e-8 * expected_cov.norm());
  }
}

TEST_CASE("unscented: innovate reproduces z-mean, S and Pxz of a linear measurement exactly") {
  std::mt19937 rng(22);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto w = ukf::SigmaWeights<4>::make({1e-3, 2.0, 0.0});
  Mat<2, 4> H;
  for (int i = 0; i < 8; ++i) H(i) = n(rng);
  const Vec<4> x(0.3, -0.1, 2.0, 1.0);
  const Mat<4, 4> P = randomSpd(rng);
  const Mat<2, 2> R = Mat<2, 2>::Identity() * 0.2;
  const Vec<2> z(1.0, 2.0);
  const auto innovation = ukf::innovate<EuclideanModel, 2>(x, P, w, [&](const Vec<4>& s) -> Vec<2> { return H * s; }, z, R);
  REQUIRE(innovation.valid);
  CHECK((innovation.residual - (z - H * x)).norm() < 1e-8);
  CHECK((innovation.covariance - (H * P * H.transpose() + R)).norm() < 1e-8);
  CHECK((innovation.cross - P * H.transpose()).norm() < 1e-8);
  // And the correction is then the Kalman filter's.
  Vec<4> x_ukf = x;
  Mat<4, 4> P_ukf = P;
  ukf::applyCorrection<EuclideanModel, 2>(x_ukf, P_ukf, innovation);
  const Mat<4, 2> K = P * H.transpose() * (H * P * H.transpose() + R).inverse();
  CHECK((x_ukf - (x + K * (z - H * x))).norm() < 1e-8);
  CHECK((P_ukf - (P - K * H * P)).norm() < 1e-8);
}

TEST_CASE("unscented: the marginal transform equals the full one for a measurement of the first coordinates") {
  std::mt19937 rng(23);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto params = ukf::UnscentedParams{0.5, 2.0, 0.0};
  Mat<2, 2> H2;
  for (int i = 0; i < 4; ++i) H2(i) = n(rng);
  const auto h = [&](const Vec<4>& s) -> Vec<2> { return H2 * s.head<2>(); };
  const Vec<4> x(0.3, -0.1, 2.0, 1.0);
  const Mat<4, 4> P = randomSpd(rng);
  const Mat<2, 2> R = Mat<2, 2>::Identity() * 0.2;
  const Vec<2> z(1.0, 2.0);
  const auto full = ukf::innovate<EuclideanModel, 2>(x, P, ukf::SigmaWeights<4>::make(params), h, z, R);
  const auto marginal = ukf::innovateMarginal<EuclideanModel, 2, 2>(x, P, ukf::SigmaWeights<2>::make(params), h, z, R);
  REQUIRE(full.valid);
  REQUIRE(marginal.valid);
  CHECK((full.residual - marginal.residual).norm() < 1e-10);
  CHECK((full.covariance - marginal.covariance).norm() < 1e-10);
  CHECK((full.cross - marginal.cross).norm() < 1e-10);
}

TEST_CASE("unscented: the intrinsic mean of symmetric rotations is their centre, not a renormalised average") {
  // Sigma points of a wide attitude spread around q_center: the mean must be q_center.
  std::mt19937 rng(24);
  const Eigen::Quaterniond q_center = so3::exp(Eigen::Vector3d(0.4, -1.0, 2.0));
  const auto w = ukf::SigmaWeights<6>::make({1.0, 2.0, 0.0});
  std::array<RobustUkfModel::State, 13> points;
  points[0] = {q_center, Eigen::Vector3d::Zero()};
  for (int i = 0; i < 6; ++i) {
    Vec<6> d = Vec<6>::Zero();
    d(i) = 0.8;  // rad: far from linear
    points[1 + i] = RobustUkfModel::retract(points[0], d);
    points[7 + i] = RobustUkfModel::retract(points[0], -d);
  }
  std::array<Vec<6>, 13> deviations;
  // Start the iteration away from the answer, so it has to converge.
  const RobustUkfModel::State guess{so3::exp(Eigen::Vector3d(0.3, 0.2, -0.1)) * q_center, Eigen::Vector3d::Zero()};
  const auto mean = ukf::manifoldMean<RobustUkfModel>(points, w, guess, deviations);
  CHECK(so3::angleBetween(mean.q_world_from_sensor, q_center) < 1e-6);
  // The deviations are the tangent offsets we planted (±0.8 on each axis).
  CHECK(deviations[1](0) == doctest::Approx(0.8).epsilon(1e-5));
  CHECK(deviations[7](0) == doctest::Approx(-0.8).epsilon(1e-5));
}

TEST_CASE("unscented: a covariance that is not positive definite is reported, not used") {
  Vec<4> x = Vec<4>::Zero();
  Mat<4, 4> P = Mat<4, 4>::Identity();
  P(3, 3) = -1.0;
  const Mat<4, 4> before = P;
  const auto w = ukf::SigmaWeights<4>::make({});
  CHECK_FALSE(ukf::predict<EuclideanModel>(x, P, w, [](const Vec<4>& s) { return s; }, Mat<4, 4>::Zero()));
  CHECK(P == before);
  const auto innovation = ukf::innovate<EuclideanModel, 1>(
      x, P, w, [](const Vec<4>& s) -> Vec<1> { return s.head<1>(); }, Vec<1>::Zero(), Mat<1, 1>::Identity());
  CHECK_FALSE(innovation.valid);
}

TEST_CASE("unscented: the robust filter's bias-marginal predict equals the full 13-point transform") {
  // A state with real cross-covariance between attitude and bias: 20 s of tumbling.
  RobustUkfParams params;
  params.gyro_rate_noise_gain = 0.0;  // Q is then the plain diagonal below
  params.unscented.alpha = 0.5;       // a wide spread, so second-order effects show
  RobustUkf filter(params);
  std::mt19937 rng(25);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.01 * i;
    const Eigen::Vector3d rate(std::sin(t), 0.7 * std::cos(0.5 * t), 1.2 * std::sin(0.3 * t));
    q = (q * so3::exp(rate * 0.01)).normalized();
    ImuSample s;
    s.t_s = t;
    s.gyro_sensor_rad_s = rate + Eigen::Vector3d(0.01, 0.0, -0.01) + 0.003 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.accel_sensor_mps2 = q.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    s.mag_sensor_ut = q.conjugate() * Eigen::Vector3d(0, 20, -40);
    filter.update(s);
  }
  auto state = filter.state();
  state.covariance.bottomRightCorner<3, 3>() *= 1e4;  // a bias uncertainty of ~0.05 rad/s
  state.covariance.topRightCorner<3, 3>() *= 1e2;
  state.covariance.bottomLeftCorner<3, 3>() *= 1e2;
  REQUIRE(Eigen::LLT<Mat<6, 6>>(state.covariance).info() == Eigen::Success);
  filter.setState(state);

  const Eigen::Vector3d gyro(2.0, -1.0, 3.0);
  const double dt = 0.01;
  auto x_full = state.x;
  Mat<6, 6> P_full = state.covariance;
  Mat<6, 6> Q = Mat<6, 6>::Zero();
  Q.diagonal().head<3>().setConstant(params.gyro_noise_rad_per_sqrt_s * params.gyro_noise_rad_per_sqrt_s * dt);
  Q.diagonal().tail<3>().setConstant(params.bias_walk_rad_s_per_sqrt_s * params.bias_walk_rad_s_per_sqrt_s * dt);
  const auto process = [&](const RobustUkfModel::State& s) {
    return RobustUkfModel::State{s.q_world_from_sensor * so3::exp((gyro - s.gyro_bias_sensor_rad_s) * dt),
                                 s.gyro_bias_sensor_rad_s};
  };
  REQUIRE(ukf::predict<RobustUkfModel>(x_full, P_full, ukf::SigmaWeights<6>::make(params.unscented), process, Q));
  filter.predict(gyro, dt);
  // Equal up to the second-order BCH term δθ × g / 2 that the marginal form neglects. With
  // this (inflated) bias uncertainty g ~ 5e-4 rad and δθ ~ 1e-2 rad, so the means may differ
  // by ~1e-6 rad (measured 4e-7) — far below one step's process noise, 1.5e-4 rad.
  CHECK(so3::angleBetween(filter.state().x.q_world_from_sensor, x_full.q_world_from_sensor) < 2e-6);
  CHECK((filter.state().covariance - P_full).norm() < 1e-4 * P_full.norm());
}
