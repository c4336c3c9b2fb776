#include "armtracker/device/virtual_device.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "armtracker/device/serial_port.hpp"

namespace armtracker::device {

namespace fs = std::filesystem;

namespace {

void checkProbability(const char* field, double value) {
  if (std::isfinite(value) && value >= 0.0 && value <= 1.0) return;
  throw std::invalid_argument(std::string("LinkFaults.") + field + " = " + std::to_string(value) + ", expected [0, 1]");
}

std::string failure(const char* call, int error) { return std::string("virtual device: ") + call + " failed: " + std::strerror(error); }

}  // namespace

void LinkFaults::validate() const {
  checkProbability("byte_corruption_rate", byte_corruption_rate);
  checkProbability("frame_loss_rate", frame_loss_rate);
}

FaultInjector::FaultInjector(LinkFaults faults) : faults_(faults), rng_(faults.seed) { faults_.validate(); }

bool FaultInjector::dropFrame() { return faults_.frame_loss_rate > 0.0 && unit_(rng_) < faults_.frame_loss_rate; }

std::size_t FaultInjector::corrupt(std::span<std::uint8_t> bytes) {
  if (faults_.byte_corruption_rate <= 0.0) return 0;
  std::size_t changed = 0;
  for (std::uint8_t& b : bytes) {
    if (unit_(rng_) < faults_.byte_corruption_rate) {
      b = static_cast<std::uint8_t>(b ^ nonzero_byte_(rng_));
      ++changed;
    }
  }
  return changed;
}

VirtualDevice::VirtualDevice(fs::path link_path, LinkFaults faults)
    : link_path_(std::move(link_path)), faults_(faults) {
  if (link_path_.empty()) {
    std::string pattern = (fs::temp_directory_path() / "armtracker-vdev-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw DeviceError(failure("mkdtemp", errno));
    own_dir_ = pattern;
    link_path_ = own_dir_ / "tty";
  }
  openPty();
}

VirtualDevice::~VirtualDevice() {
  unplug();
  std::error_code ignored;
  if (!own_dir_.empty()) fs::remove_all(own_dir_, ignored);
}

void VirtualDevice::openPty() {
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_fd_ < 0) throw DeviceError(failure("posix_openpt", errno));
  char name[128];
  if (::grantpt(master_fd_) != 0 || ::unlockpt(master_fd_) != 0 || ::ptsname_r(master_fd_, name, sizeof name) != 0) {
    const int error = errno;
    ::close(master_fd_);
    master_fd_ = -1;
    throw DeviceError(failure("grantpt/unlockpt/ptsname_r", error));
  }
  slave_path_ = name;
  slave_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave_fd_ < 0) {
    const int error = errno;
    ::close(master_fd_);
    master_fd_ = -1;
    throw DeviceError(failure("open (pty slave)", error));
  }
  // Raw from the start: with the default line discipline the pty would echo, translate CR/LF
  // and buffer lines before the app gets to configure its side.
  termios tio{};
  if (::tcgetattr(master_fd_, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(master_fd_, TCSANOW, &tio);
  }
  std::error_code error;
  fs::remove(link_path_, error);
  fs::create_symlink(slave_path_, link_path_, error);
  if (error) {
    ::close(master_fd_);
    ::close(slave_fd_);
    master_fd_ = slave_fd_ = -1;
    throw DeviceError("virtual device: cannot link " + link_path_.string() + " -> " + slave_path_.string() + ": " +
                      error.message());
  }
}

void VirtualDevice::unplug() {
  if (master_fd_ < 0) return;
  std::error_code ignored;
  fs::remove(link_path_, ignored);
  ::close(master_fd_);
  ::close(slave_fd_);
  master_fd_ = slave_fd_ = -1;
  ++stats_.unplugs;
}

void VirtualDevice::replug() {
  if (master_fd_ < 0) openPty();
}

bool VirtualDevice::sendBytes(std::span<const std::uint8_t> bytes) {
  if (master_fd_ < 0) return false;
  const ssize_t n = ::write(master_fd_, bytes.data(), bytes.size());
  return n == static_cast<ssize_t>(bytes.size());
}

bool VirtualDevice::sendWithFaults(std::span<std::uint8_t> bytes) {
  if (faults_.dropFrame()) {
    ++stats_.frames_lost;
    return false;
  }
  stats_.bytes_corrupted += faults_.corrupt(bytes);
  if (!sendBytes(bytes)) {
    ++stats_.frames_unsent;
    return false;
  }
  ++stats_.frames_sent;
  return true;
}

bool VirtualDevice::sendFrame(const atl_sample_t& sample) {
  std::uint8_t frame[ATL_MAX_FRAME_SIZE];
  const std::size_t size = atl_encode(&sample, frame);
  return sendWithFaults(std::span(frame, size));
}

bool VirtualDevice::sendUm7(std::vector<std::uint8_t> bytes, bool garbled) {
  // A UART at the wrong rate samples other bits than were sent: noise, not silence.
  if (garbled) {
    for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(b ^ 0xA5u);
  }
  return sendWithFaults(bytes);
}

std::size_t VirtualDevice::receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  if (master_fd_ < 0) {
    std::this_thread::sleep_for(timeout);
    return 0;
  }
  pollfd pfd{master_fd_, POLLIN, 0};
  if (::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(0, timeout.count()))) <= 0 || (pfd.revents & POLLIN) == 0) {
    return 0;
  }
  const ssize_t n = ::read(master_fd_, buffer.data(), buffer.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

unsigned VirtualDevice::hostBaud() const { return terminalBaud(slave_fd_); }

}  // namespace armtracker::device
