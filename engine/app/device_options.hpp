#pragma once
// The options of a live device that `track --device`, `view --device` and `virtual-device`
// share: the wire protocol and, for a UM7 connected directly, its broadcast form, rate and
// baud (device/um7_configurator.hpp on the host, device/virtual_um7.hpp on the virtual one).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/pipeline/device_source.hpp"

namespace armtracker::cli {

struct DeviceArgs {
  std::optional<std::string> protocol;  // link (default) or um7
  std::optional<std::string> um7_broadcast;
  std::optional<double> um7_rate_hz;
  std::optional<double> um7_baud;

  // The first of them the command line gave ("--protocol"), none when it gave none.
  std::optional<std::string> firstGiven() const;
};

// --protocol, --um7-broadcast, --um7-rate, --um7-baud; `group` heads them in the help.
void addDeviceOptions(CLI::App& command, DeviceArgs& args, const std::string& group);

// The device source for `path` with the options above (UsageError naming a bad value).
pipeline::DeviceSourceParams deviceSource(const DeviceArgs& args, const std::string& path);

// virtual-device: the protocol and the virtual UM7's power-up configuration (the options above,
// `single_registers` from its --um7-single-registers).
void virtualDevice(const DeviceArgs& args, bool single_registers, sim::StreamParams& stream);

}  // namespace armtracker::cli
