// Network exposure of the app: a running `armtracker track --device` owns no socket at all
// that appears in /proc/net/{tcp,tcp6,udp,udp6} (so nothing is bound or listening). The
// pose streamer (stream/udp_sender.cpp) only creates a socket and sendto()s: it never reads
// or calls listen(), and binds only to 127.0.0.1, for a loopback destination (reachable from
// this machine alone; tests/stream/test_udp.cpp); the app has no listening port anywhere;
// malformed datagrams are the decoder's business, tested in tests/stream/test_datagram.cpp
// ("each malformed class gives its own error") and fuzzed by tests/fuzz/fuzz_datagram.cpp.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// Inodes of the sockets among a process's open files ("socket:[12345]").
std::set<std::string> socketInodes(pid_t pid) {
  std::set<std::string> inodes;
  std::error_code ec;
  for (const fs::directory_entry& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  return inodes;
}

// Lines of /proc/net/{tcp,tcp6,udp,udp6} whose inode (10th field) is in `inodes`.
std::string boundSockets(const std::set<std::string>& inodes) {
  std::string found;
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6", "/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string field, inode;
      for (int i = 0; i < 10 && fields >> field; ++i) inode = field;
      if (inodes.count(inode) != 0) found += std::string(table) + ": " + line + "\n";
    }
  }
  return found;
}

}  // namespace

TEST_CASE("network: a running `track --device` binds no TCP or UDP port") {
  armtracker::device::VirtualDevice device;
  armtracker::sim::StreamParams stream;
  stream.seconds = 6.0;
  std::atomic<bool> stop{false};
  std::thread streamer([&] { armtracker::sim::streamSimulation(device, stream, stop); });
  const fs::path out = fs::temp_directory_path() / ("armtracker-net-" + std::to_string(::getpid()) + ".csv");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const std::string link = device.linkPath().string(), out_path = out.string();
    ::execl(ARMTRACKER_EXE, ARMTRACKER_EXE, "track", "--device", link.c_str(), "--seconds", "3", "--out", out_path.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Sample its open files while it runs (the pipeline is up after a few hundred ms).
  std::set<std::string> inodes;
  std::string bound;
  int samples = 0;
  for (int i = 0; i < 20; ++i) {
    std::this_thread::sleep_for(100ms);
    if (::waitpid(child, nullptr, WNOHANG) != 0) break;
    const std::set<std::string> now = socketInodes(child);
    inodes.insert(now.begin(), now.end());
    bound += boundSockets(now);
    ++samples;
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  stop.store(true);
  streamer.join();
  fs::remove(out);
  MESSAGE("network: sampled the process " << samples << " times; sockets seen " << inodes.size()
                                          << "; bound in /proc/net: " << (bound.empty() ? "none" : bound));
  CHECK(samples >= 5);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(bound.empty());
}
