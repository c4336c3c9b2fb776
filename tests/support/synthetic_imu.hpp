#pragma once
// Synthetic 9-axis streams with known truth for the filter tests: a sensor turning at a
// given rate (possibly zero), in ENU with a 50 µT field of 60° dip, with optional white
// noise and gyro bias. Seeds are fixed by the caller.
#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker::test {

struct SyntheticStream {
  std::vector<ImuSample> samples;
  std::vector<Eigen::Quaterniond> truth_q_world_from_sensor;
};

struct SyntheticParams {
  double rate_hz = 100.0;
  double duration_s = 10.0;
  Eigen::Quaterniond q0_world_from_sensor = Eigen::Quaterniond::Identity();
  // Body rate as a function of time, rad/s in the sensor frame.
  std::function<Eigen::Vector3d(double)> rate_sensor_rad_s = [](double) { return Eigen::Vector3d::Zero(); };
  // Linear acceleration of the sensor in the world frame, m/s².
  std::function<Eigen::Vector3d(double)> linear_accel_world_mps2 = [](double) { return Eigen::Vector3d::Zero(); };
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double gyro_noise_rad_s = 0.0;
  double accel_noise_mps2 = 0.0;
  double mag_noise_ut = 0.0;
  unsigned seed = 1;
};

inline const Eigen::Vector3d kFieldEnuUt(0.0, 25.0, -43.30127);  // 50 µT, 60° dip

inline SyntheticStream makeStream(const SyntheticParams& p) {
  std::mt19937 rng(p.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto noise3 = [&](double s) { return Eigen::Vector3d(s * n(rng), s * n(rng), s * n(rng)); };
  SyntheticStream out;
  const std::size_t count = static_cast<std::size_t>(p.duration_s * p.rate_hz);
  const double dt = 1.0 / p.rate_hz;
  Eigen::Quaterniond q = p.q0_world_from_sensor;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Eigen::Vector3d rate = p.rate_sensor_rad_s(t);
    if (i > 0) q = (q * so3::exp(rate * dt)).normalized();
    ImuSample s;
    s.t_s = t;
    s.gyro_sensor_rad_s = rate + p.gyro_bias_rad_s + noise3(p.gyro_noise_rad_s);
    const Eigen::Vector3d specific_force_world = Eigen::Vector3d(0, 0, kStandardGravityMps2) + p.linear_accel_world_mps2(t);
    s.accel_sensor_mps2 = q.conjugate() * specific_force_world + noise3(p.accel_noise_mps2);
    s.mag_sensor_ut = q.conjugate() * kFieldEnuUt + noise3(p.mag_noise_ut);
    out.samples.push_back(s);
    out.truth_q_world_from_sensor.push_back(q);
  }
  return out;
}

}  // namespace armtracker::test
