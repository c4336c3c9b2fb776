#pragma once
// A virtual tracker: a pseudo-terminal that speaks the tracker link (or, as a UM7 on a
// USB-serial adapter would, the UM7's own protocol, answering the host's reads, writes and
// commands: virtual_um7.hpp), so the app's whole live path (serial port, decoder, pipeline)
// runs unchanged without hardware.
//
// The pty's slave is published at a stable symlink (like /dev/serial/by-id does for the real
// dongle): unplug() closes the master, which the app sees as a hangup (EIO / POLLHUP), and
// removes the link; replug() makes a new pty and points the same link at it, so an app that
// reopens the path reconnects. Faults (byte corruption, frame loss, disconnects) are drawn
// from a seeded generator, so a run is repeatable.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <random>
#include <span>
#include <vector>

#include "armtracker/device/raw_scaling.hpp"
#include "armtracker/device/um7_protocol.hpp"
#include "armtracker/device/virtual_um7.hpp"
#include "armtracker_link.h"

namespace armtracker::device {

struct LinkFaults {
  // Probability that a byte is corrupted (XOR with a random non-zero value). [0, 1].
  double byte_corruption_rate = 0.0;
  // Probability that a whole frame is not sent (a lost radio packet). [0, 1].
  double frame_loss_rate = 0.0;
  unsigned seed = 1;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Applies LinkFaults to frames; usable without a pty (the corruption test).
class FaultInjector {
 public:
  explicit FaultInjector(LinkFaults faults);
  bool dropFrame();
  // Corrupts bytes in place; returns how many were changed.
  std::size_t corrupt(std::span<std::uint8_t> bytes);

 private:
  LinkFaults faults_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::uniform_int_distribution<int> nonzero_byte_{1, 255};
};

struct VirtualDeviceStats {
  std::uint64_t frames_sent = 0;     // written to the pty
  std::uint64_t frames_lost = 0;     // dropped by the frame-loss fault
  std::uint64_t frames_unsent = 0;   // unplugged, or the pty's buffer was full (nobody reading)
  std::uint64_t bytes_corrupted = 0;
  std::uint64_t unplugs = 0;
};

class VirtualDevice {
 public:
  // Creates the pty and the symlink. An empty link_path makes a private directory
  // /tmp/armtracker-vdev-XXXXXX with the link "tty" in it (removed again by the destructor).
  // Throws DeviceError (serial_port.hpp) naming the call that failed.
  explicit VirtualDevice(std::filesystem::path link_path = {}, LinkFaults faults = {});
  ~VirtualDevice();
  VirtualDevice(const VirtualDevice&) = delete;
  VirtualDevice& operator=(const VirtualDevice&) = delete;

  const std::filesystem::path& linkPath() const { return link_path_; }
  std::filesystem::path slavePath() const { return slave_path_; }
  bool plugged() const { return master_fd_ >= 0; }
  void unplug();
  void replug();
  // Encodes one frame, applies the faults and writes it (never blocks). False if it was not
  // written (lost by the fault, unplugged, or the buffer was full).
  bool sendFrame(const atl_sample_t& sample);
  // The same for an encoded UM7 packet (a UM7 connected directly; WireProtocol::kUm7).
  // `garbled`: the host's port runs at another baud, so what arrives is noise.
  bool sendUm7(std::vector<std::uint8_t> bytes, bool garbled = false);
  // Writes bytes as they are (tests: garbage, truncated frames). False if not all written.
  bool sendBytes(std::span<const std::uint8_t> bytes);
  // Bytes the host wrote, waiting at most `timeout` for the first; 0 if none (or unplugged).
  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
  // The baud the host set on its end of the pty (termios), 0 before it set a known rate.
  unsigned hostBaud() const;
  const VirtualDeviceStats& stats() const { return stats_; }

 private:
  void openPty();
  bool sendWithFaults(std::span<std::uint8_t> bytes);
  std::filesystem::path link_path_;
  std::filesystem::path own_dir_;  // the temporary directory this object made, if any
  std::filesystem::path slave_path_;
  int master_fd_ = -1;
  // The device's own handle on the slave: the host's termios (its baud) are read through it,
  // and while it is open the master never reports a hangup between two host connections.
  int slave_fd_ = -1;
  FaultInjector faults_;
  VirtualDeviceStats stats_{};
};

// What goes over the wire: the tracker link (the arm's Wixel: IMU + potentiometer), or the
// UM7's own packets (a UM7 on a USB-serial adapter: all-raw batches, no potentiometer).
enum class WireProtocol { kTrackerLink, kUm7 };

}  // namespace armtracker::device
