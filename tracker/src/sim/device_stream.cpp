#include "armtracker/sim/device_stream.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace armtracker::sim {

using device::RawScalingParams;
using device::VirtualDevice;
using device::VirtualUm7;
using device::WireProtocol;

void StreamParams::validate() const {
  motion.validate();
  sensors.validate();
  geometry.validate();
  scaling.validate();
  if (!std::isfinite(seconds) || seconds <= 0.0 || seconds > 1e5) {
    throw std::invalid_argument("StreamParams.seconds = " + std::to_string(seconds) + ", expected (0, 1e5] s");
  }
  if (!std::isfinite(speed) || speed <= 0.0 || speed > 1000.0) {
    throw std::invalid_argument("StreamParams.speed = " + std::to_string(speed) + ", expected (0, 1000]");
  }
  if (!std::isfinite(unplug_every_s) || unplug_every_s < 0.0 || !std::isfinite(unplug_for_s) || unplug_for_s < 0.0) {
    throw std::invalid_argument("StreamParams.unplug_every_s / unplug_for_s must be finite and >= 0 s");
  }
  if (protocol == WireProtocol::kUm7) um7.validate();
}

atl_sample_t linkSampleFromSim(const SimSample& sample, std::uint16_t sequence, std::uint32_t stamp_us,
                               const RawScalingParams& scaling) {
  atl_sample_t s{};
  s.sequence = sequence;
  s.tracker_time_us = stamp_us;
  device::imuToRaw(sample.imu, scaling, s);
  s.pot_adc_lsb = static_cast<std::uint16_t>(std::clamp(sample.pot_raw, 0, 2047));
  s.flags = ATL_FLAG_GYRO_FRESH | ATL_FLAG_ACCEL_FRESH | ATL_FLAG_MAG_FRESH | ATL_FLAG_POT_VALID;
  s.dropped_frames = 0;
  return s;
}

namespace {

// The virtual UM7 between two samples: answers what the host sends until `until`.
void answerHost(VirtualDevice& device, VirtualUm7& um7, std::chrono::steady_clock::time_point until,
                const std::atomic<bool>& stop) {
  std::array<std::uint8_t, 512> buffer{};
  std::vector<std::vector<std::uint8_t>> replies;
  do {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    const std::size_t n = device.receive(buffer, std::max(left, std::chrono::milliseconds(0)));
    if (n == 0) continue;
    // Replies go out at the rate the UM7 had when it received the request: a write that
    // changes the baud is confirmed at the old one.
    const bool garbled = device.hostBaud() != um7.baud();
    if (garbled) continue;  // the UM7's UART reads noise: no packet, no reply
    replies.clear();
    um7.receive(std::span(buffer.data(), n), replies);
    for (std::vector<std::uint8_t>& r : replies) device.sendUm7(std::move(r));
  } while (!stop.load() && std::chrono::steady_clock::now() < until);
}

}  // namespace

std::uint64_t streamSimulation(VirtualDevice& device, const StreamParams& params, const std::atomic<bool>& stop) {
  params.validate();
  MotionSpec spec = params.motion;
  spec.duration_s = params.seconds;
  const std::vector<SimSample> samples =
      simulate(ArmTrajectory(spec), params.sensors, params.geometry, params.seconds, spec.seed);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto wall = [&](double t_s) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s / params.speed));
  };
  double next_unplug_s = params.unplug_every_s > 0.0 ? params.unplug_every_s : std::numeric_limits<double>::infinity();
  double replug_at_s = std::numeric_limits<double>::infinity();
  const bool as_um7 = params.protocol == WireProtocol::kUm7;
  std::optional<VirtualUm7> um7;
  if (as_um7) um7.emplace(params.um7, params.scaling);
  std::vector<std::vector<std::uint8_t>> packets;
  double previous_t_s = samples.empty() ? 0.0 : samples.front().t_s - 0.01;
  std::uint64_t generated = 0;
  for (const SimSample& s : samples) {
    if (stop.load()) break;
    if (um7) {
      answerHost(device, *um7, wall(s.t_s), stop);
    } else {
      std::this_thread::sleep_until(wall(s.t_s));
    }
    if (s.t_s >= next_unplug_s) {
      device.unplug();
      replug_at_s = s.t_s + params.unplug_for_s;
      next_unplug_s += params.unplug_every_s + params.unplug_for_s;
    }
    if (s.t_s >= replug_at_s) {
      device.replug();
      if (um7) um7->powerCycle();  // powered through the adapter: off while unplugged
      replug_at_s = std::numeric_limits<double>::infinity();
    }
    const auto stamp_us = static_cast<std::uint32_t>(params.first_stamp_us + static_cast<std::uint64_t>(std::llround(s.t_s * 1e6)));
    // Samples while unplugged are generated but not sent: the tracker runs on, and the
    // sequence numbers show the gap to the PC once it reconnects.
    if (device.plugged()) {
      if (um7) {
        packets.clear();
        um7->sample(s.imu, static_cast<double>(params.first_stamp_us) * 1e-6 + s.t_s, s.t_s - previous_t_s, packets);
        const bool garbled = device.hostBaud() != um7->baud();
        for (std::vector<std::uint8_t>& p : packets) device.sendUm7(std::move(p), garbled);
      } else {
        device.sendFrame(linkSampleFromSim(s, static_cast<std::uint16_t>(generated), stamp_us, params.scaling));
      }
    }
    previous_t_s = s.t_s;
    ++generated;
  }
  return generated;
}

}  // namespace armtracker::sim
