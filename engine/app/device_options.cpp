#include "device_options.hpp"

#include <charconv>

#include "cli_errors.hpp"
#include "option_checks.hpp"

namespace armtracker::cli {

namespace {

// The value as the command line gave it, for the messages ("--um7-baud: 14400, expected ...").
std::string text(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc{} ? std::string(buffer, end) : "?";
}

device::WireProtocol protocol(const DeviceArgs& args) {
  const auto wire = args.protocol.value_or("link") == "um7" ? device::WireProtocol::kUm7 : device::WireProtocol::kTrackerLink;
  if (wire != device::WireProtocol::kUm7 && (args.um7_broadcast || args.um7_rate_hz || args.um7_baud)) {
    throw UsageError("--um7-broadcast, --um7-rate and --um7-baud go with --protocol um7");
  }
  return wire;
}

// nullopt for "keep" where `keep_allowed`.
std::optional<device::um7::Broadcast> broadcast(const DeviceArgs& args, bool keep_allowed) {
  const std::string name = args.um7_broadcast.value_or("all-raw");
  if (keep_allowed && name == "keep") return std::nullopt;
  if (const auto form = device::um7::parseBroadcast(name)) return form;
  throw UsageError("--um7-broadcast: '" + name + "', expected all-raw, raw, processed or all-processed" +
                   (keep_allowed ? " (or keep)" : ""));
}

std::uint8_t rate(const DeviceArgs& args, double min_hz) {
  const double hz = args.um7_rate_hz.value_or(100.0);
  if (!(hz >= min_hz && hz <= 255.0) || hz != static_cast<double>(static_cast<int>(hz))) {
    throw UsageError("--um7-rate: " + text(hz) + ", expected a whole number of Hz in [" +
                     std::to_string(static_cast<int>(min_hz)) + ", 255]");
  }
  return static_cast<std::uint8_t>(hz);
}

unsigned baud(const DeviceArgs& args) {
  const double baud = args.um7_baud.value_or(115200.0);
  if (!(baud >= 0.0 && baud <= 4294967295.0) || baud != static_cast<double>(static_cast<unsigned>(baud)) ||
      !device::isSupportedBaud(static_cast<unsigned>(baud)) || !device::um7::baudCode(static_cast<unsigned>(baud))) {
    throw UsageError("--um7-baud: " + text(baud) + ", expected 9600 19200 38400 57600 115200 230400 460800 or 921600");
  }
  return static_cast<unsigned>(baud);
}

}  // namespace

std::optional<std::string> DeviceArgs::firstGiven() const {
  if (protocol) return "--protocol";
  if (um7_broadcast) return "--um7-broadcast";
  if (um7_rate_hz) return "--um7-rate";
  if (um7_baud) return "--um7-baud";
  return std::nullopt;
}

void addDeviceOptions(CLI::App& command, DeviceArgs& args, const std::string& group) {
  command.add_option("--protocol", args.protocol, "the tracker link from the dongle (default), or a UM7 connected directly")
      ->type_name("link|um7")
      ->check(oneOf({"link", "um7"}))
      ->group(group);
  command
      .add_option("--um7-broadcast", args.um7_broadcast,
                  "UM7: set it to broadcast all-raw (default), raw, processed or all-processed; keep\n"
                  "(a host only) leaves its rates as they are (its firmware and baud are still read)")
      ->type_name("FORM")
      ->group(group);
  addNumber(command, "--um7-rate", args.um7_rate_hz, "HZ", "UM7: the broadcast rate, 1..255 (default 100)")->group(group);
  addNumber(command, "--um7-baud", args.um7_baud, "B",
            "UM7: switch it and the port to B (9600 19200 38400 57600 115200 230400 460800\n"
            "921600); default: stay at 115200")
      ->group(group);
}

pipeline::DeviceSourceParams deviceSource(const DeviceArgs& args, const std::string& path) {
  pipeline::DeviceSourceParams source;
  source.path = path;
  source.protocol = protocol(args);
  source.um7_setup.broadcast = broadcast(args, /*keep_allowed=*/true);
  source.um7_setup.rate_hz = rate(args, 1.0);
  if (args.um7_baud) source.um7_setup.baud = baud(args);
  return source;
}

void virtualDevice(const DeviceArgs& args, bool single_registers, sim::StreamParams& stream) {
  stream.protocol = protocol(args);
  if (stream.protocol != device::WireProtocol::kUm7 && single_registers) {
    throw UsageError("--um7-single-registers goes with --protocol um7");
  }
  stream.um7.broadcast = *broadcast(args, /*keep_allowed=*/false);
  stream.um7.rate_hz = rate(args, 0.0);
  stream.um7.baud = baud(args);
  stream.um7.single_registers = single_registers;
}

}  // namespace armtracker::cli
