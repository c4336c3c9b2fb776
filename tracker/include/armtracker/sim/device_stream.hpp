#pragma once
// The simulator streamed through the virtual tracker (device/virtual_device.hpp): the
// simulated motion as tracker-link frames or UM7 packets, in real time, so the app's whole
// live path runs on it without hardware (`armtracker virtual-device`, the viewer's simulated
// device, the live tests). The device layer knows nothing of the simulator; this is where the
// two meet.
#include <atomic>
#include <cstdint>

#include "armtracker/device/raw_scaling.hpp"
#include "armtracker/device/virtual_device.hpp"
#include "armtracker/device/virtual_um7.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker_link.h"

namespace armtracker::sim {

// What the virtual tracker streams: the simulator's motion as link frames in real time.
struct StreamParams {
  device::WireProtocol protocol = device::WireProtocol::kTrackerLink;
  device::VirtualUm7Params um7{};  // kUm7: the virtual UM7's power-up configuration
  MotionSpec motion{};
  SensorModelParams sensors{};
  ArmGeometry geometry{};
  device::RawScalingParams scaling{};
  double seconds = 30.0;  // length of the simulated motion, s; (0, 1e5]
  double speed = 1.0;     // real-time factor; (0, 1000]
  // First tracker time stamp, µs: a value near 2^32 exercises the wrap. Default 0.
  std::uint32_t first_stamp_us = 0;
  // Every `unplug_every_s` of streaming (0 = never), unplug for `unplug_for_s`, then replug.
  double unplug_every_s = 0.0;
  double unplug_for_s = 1.0;
  void validate() const;
};

// The link sample for one simulated sample (sequence and stamp from the caller).
atl_sample_t linkSampleFromSim(const SimSample& sample, std::uint16_t sequence, std::uint32_t stamp_us,
                               const device::RawScalingParams& scaling);

// Streams until the motion ends or `stop` becomes true; returns the number of frames
// generated (sent or not). Throws std::invalid_argument for bad params. As a UM7 it answers
// the host between samples, and an unplug is a power cycle (the configuration comes back
// from the virtual UM7's flash).
std::uint64_t streamSimulation(device::VirtualDevice& device, const StreamParams& params, const std::atomic<bool>& stop);

}  // namespace armtracker::sim
