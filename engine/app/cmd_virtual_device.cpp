// armtracker virtual-device: a pseudo-terminal that streams the simulator's motion as real
// tracker-link frames in real time (or as a UM7 that answers its host), with optional faults,
// so `armtracker view --device` and `armtracker track --device` run their whole live path
// without hardware.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "device_options.hpp"

namespace armtracker::cli {

namespace {

std::atomic<bool> g_stop{false};

void requestStop(int) { g_stop.store(true); }

unsigned wholeNumber(const std::optional<double>& value, const char* option, double fallback, double max) {
  const double v = value.value_or(fallback);
  if (!(v >= 0.0 && v <= max) || v != static_cast<double>(static_cast<unsigned long long>(v))) {
    throw UsageError(std::string(option) + ": expected a whole number in [0, " + std::to_string(static_cast<unsigned long long>(max)) + "]");
  }
  return static_cast<unsigned>(v);
}

struct VirtualDeviceArgs {
  std::optional<std::string> motion;
  std::optional<std::string> speed;
  std::optional<double> seconds;
  std::optional<double> seed;
  std::optional<std::string> link;
  std::optional<double> pace;
  std::optional<double> corrupt;
  std::optional<double> loss;
  std::optional<double> unplug_every_s;
  std::optional<double> unplug_for_s;
  std::optional<double> fault_seed;
  std::optional<double> first_stamp_us;
  bool um7_single_registers = false;
  DeviceArgs device_options;
};

int runVirtualDevice(const VirtualDeviceArgs& args) {
  sim::StreamParams stream;
  device::LinkFaults faults;
  try {
    stream.motion.motion = sim::parseMotion(args.motion.value_or("reach_forward"));
    stream.motion.speed = sim::parseSpeed(args.speed.value_or("medium"));
    stream.motion.seed = wholeNumber(args.seed, "--seed", 1.0, 4294967295.0);
    stream.seconds = args.seconds.value_or(60.0);
    stream.speed = args.pace.value_or(1.0);
    stream.unplug_every_s = args.unplug_every_s.value_or(0.0);
    stream.unplug_for_s = args.unplug_for_s.value_or(1.0);
    stream.first_stamp_us = wholeNumber(args.first_stamp_us, "--first-stamp-us", 0.0, 4294967295.0);
    faults.byte_corruption_rate = args.corrupt.value_or(0.0);
    faults.frame_loss_rate = args.loss.value_or(0.0);
    faults.seed = wholeNumber(args.fault_seed, "--fault-seed", 1.0, 4294967295.0);
    virtualDevice(args.device_options, args.um7_single_registers, stream);
    faults.validate();
    stream.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  device::VirtualDevice device(args.link.value_or(""), faults);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  // The path on stdout, alone on its line and flushed, so scripts can read it.
  std::printf("%s\n", device.linkPath().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "virtual device: %s -> %s, %s %s, %.1f s at %.2fx real time\n", device.linkPath().c_str(),
               device.slavePath().c_str(), std::string(sim::motionName(stream.motion.motion)).c_str(),
               std::string(sim::speedName(stream.motion.speed)).c_str(), stream.seconds, stream.speed);
  if (stream.protocol == device::WireProtocol::kUm7) {
    std::fprintf(stderr, "virtual device: a UM7 (firmware %s) at %u baud, broadcasting %s at %u Hz%s until a host sets it up\n",
                 stream.um7.firmware.c_str(), stream.um7.baud, device::um7::broadcastName(stream.um7.broadcast),
                 static_cast<unsigned>(stream.um7.rate_hz), stream.um7.single_registers ? " as single registers" : "");
  }
  const std::uint64_t generated = sim::streamSimulation(device, stream, g_stop);
  const device::VirtualDeviceStats& st = device.stats();
  std::fprintf(stderr,
               "virtual device: %llu frames generated, %llu sent, %llu lost (fault), %llu unsent (unplugged or no "
               "reader), %llu bytes corrupted, %llu unplugs\n",
               static_cast<unsigned long long>(generated), static_cast<unsigned long long>(st.frames_sent),
               static_cast<unsigned long long>(st.frames_lost), static_cast<unsigned long long>(st.frames_unsent),
               static_cast<unsigned long long>(st.bytes_corrupted), static_cast<unsigned long long>(st.unplugs));
  return 0;
}

}  // namespace

void addVirtualDevice(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<VirtualDeviceArgs>();
  CLI::App* command = app.add_subcommand(
      "virtual-device", "a pseudo-terminal that streams simulated motion as tracker-link frames, or as a UM7 that answers");
  command->footer(
      "Creates a pseudo-terminal, prints the path of a stable symlink to it and streams the simulator's\n"
      "motion as real tracker-link frames (firmware/link) at 100 Hz. --protocol um7 is a UM7 on a\n"
      "USB-serial adapter instead (no potentiometer), as its datasheet describes it: it answers reads,\n"
      "writes (applying rates and baud) and commands (GET_FW_REVISION, FLASH_COMMIT, ...), refuses bad\n"
      "checksums, unknown addresses and batches past the register arrays with the datasheet's error\n"
      "replies, broadcasts what its rate registers say (power-up: the --um7-* options; health at 1 Hz),\n"
      "drops broadcasts its baud cannot carry (COMM_OVERFLOW in health) and sends noise to a host at\n"
      "another baud; an unplug is a power cycle. Connect with `armtracker track --device PATH` or\n"
      "`armtracker view --device PATH`. Ctrl-C stops it.\n"
      "motions: " + sim::motionNames());
  command->add_option("--motion", args->motion, "the simulator's motion (default reach_forward)")->type_name("NAME");
  command->add_option("--speed", args->speed, "its speed (default medium)")->type_name("slow|medium|rapid");
  addNumber(*command, "--seconds", args->seconds, "S", "how long to stream (default 60)");
  addNumber(*command, "--seed", args->seed, "N", "the motion's seed (default 1)");
  command->add_option("--link", args->link, "the symlink (default /tmp/armtracker-vdev-XXXXXX/tty)")->type_name("PATH");
  addNumber(*command, "--pace", args->pace, "X", "X times real time (default 1)");
  const std::string faults = "Faults";
  addNumber(*command, "--corrupt", args->corrupt, "P", "corrupt each byte with probability P")->group(faults);
  addNumber(*command, "--loss", args->loss, "P", "drop each frame with probability P")->group(faults);
  addNumber(*command, "--unplug-every", args->unplug_every_s, "S",
            "close the pty every S seconds, then replug it at the same path")
      ->group(faults);
  addNumber(*command, "--unplug-for", args->unplug_for_s, "S", "for this long (default 1)")->group(faults);
  addNumber(*command, "--fault-seed", args->fault_seed, "N", "the faults' seed (default 1)")->group(faults);
  addNumber(*command, "--first-stamp-us", args->first_stamp_us, "N",
            "the first tracker time stamp (near 4294967295 to exercise the wrap)")
      ->group(faults);
  const std::string um7 = "UM7 (with --protocol um7)";
  addDeviceOptions(*command, args->device_options, um7);
  command->add_flag("--um7-single-registers", args->um7_single_registers, "send every register in a packet of its own")
      ->group(um7);
  commands.push_back({command, [args] { return runVirtualDevice(*args); }});
}

}  // namespace armtracker::cli
