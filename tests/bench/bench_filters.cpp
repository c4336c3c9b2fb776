// Speed of the orientation filters: ns per update() on the same synthetic 100 Hz stream,
// with Madgwick as the baseline in the same process. A benchmark, not a test: it prints
// figures and never fails on them.
//
//   build/tests/bench_filters [updates per run, default 200000]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/math/so3.hpp"

namespace {

using namespace armtracker;

// A sensor tumbling smoothly (sums of sines, up to ~4 rad/s) with white noise on every axis,
// in a 50 µT field with 60° dip: every filter runs its full update on every sample.
std::vector<ImuSample> syntheticStream(std::size_t count) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<ImuSample> out(count);
  Eigen::Quaterniond q_world_from_sensor = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d gravity_world(0.0, 0.0, kStandardGravityMps2);
  const Eigen::Vector3d field_world(0.0, 25.0, -43.3);
  const double dt_s = 0.01;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) * dt_s;
    const Eigen::Vector3d rate(2.0 * std::sin(0.7 * t), 1.5 * std::sin(1.1 * t + 1.0), 3.0 * std::sin(0.3 * t + 2.0));
    q_world_from_sensor = (q_world_from_sensor * so3::exp(rate * dt_s)).normalized();
    ImuSample& s = out[i];
    s.t_s = t;
    s.gyro_sensor_rad_s = rate + 0.005 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    s.accel_sensor_mps2 = q_world_from_sensor.conjugate() * gravity_world + 0.05 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    s.mag_sensor_ut = q_world_from_sensor.conjugate() * field_world + 0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  return out;
}

// Median over repetitions of the ns per update of a whole pass over the stream.
double nsPerUpdate(const std::string& name, const std::vector<ImuSample>& stream, int repetitions) {
  std::vector<double> ns;
  double checksum = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    auto filter = makeFilter(name, FilterConfig{});
    const auto start = std::chrono::steady_clock::now();
    for (const ImuSample& s : stream) filter->update(s);
    const auto stop = std::chrono::steady_clock::now();
    checksum += filter->orientation().w();  // keeps the work observable
    ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / static_cast<double>(stream.size()));
  }
  std::sort(ns.begin(), ns.end());
  if (!std::isfinite(checksum)) std::printf("warning: %s produced a non-finite orientation\n", name.c_str());
  return ns[ns.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t updates = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 200000;
  const int repetitions = 5;
  const auto stream = syntheticStream(updates);
  std::printf("ns per update() on a synthetic 100 Hz 9-axis stream, %zu updates, median of %d runs\n", updates,
              repetitions);
  const double baseline = nsPerUpdate("madgwick", stream, repetitions);
  std::printf("%-10s %10s %12s\n", "filter", "ns/update", "x madgwick");
  for (const auto& name : filterNames()) {
    const double ns = name == "madgwick" ? baseline : nsPerUpdate(name, stream, repetitions);
    std::printf("%-10s %10.1f %12.2f\n", name.c_str(), ns, ns / baseline);
  }
  return 0;
}
