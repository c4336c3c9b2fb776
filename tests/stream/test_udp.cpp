// Real UDP on loopback: the sender, the destination parser, the streamer, and the VMC
// bundle as Debian's liblo `oscdump` (a real OSC receiver) prints it, in both bone forms.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "armtracker/assets/tracker_frame.hpp"
#include "armtracker/assets/vmc_rig.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/stream/pose_streamer.hpp"
#include "support/test_support.hpp"
#include "udp_test_support.hpp"
#include "vmc_fixture.hpp"

using namespace armtracker;
using namespace armtracker::stream;
using armtracker::assets::unityFromGltf;

TEST_CASE("destination: HOST:PORT, PORT, HOST, and errors that name the text") {
  const UdpDestination a = parseDestination("192.168.1.20:9000", 39545);
  CHECK(a.host == "192.168.1.20");
  CHECK(a.port == 9000);
  const UdpDestination b = parseDestination("40000", 39545);
  CHECK(b.host == "127.0.0.1");
  CHECK(b.port == 40000);
  const UdpDestination c = parseDestination("localhost", 39545);
  CHECK(c.port == 39545);
  CHECK(c.text() == "localhost:39545");
  for (const char* bad : {"127.0.0.1:", "127.0.0.1:0", "127.0.0.1:70000", "127.0.0.1:9x", ":9000", "example.invalid:9000",
                          "300.1.1.1:9000"}) {
    CAPTURE(bad);
    try {
      parseDestination(bad, 39545);
      FAIL("accepted");
    } catch (const DestinationError& e) {
      CHECK(std::string(e.what()).find('\'') != std::string::npos);
    }
  }
}

TEST_CASE("UDP: the pose datagram arrives intact on loopback, failures are counted, not thrown") {
  test::LoopbackReceiver receiver;
  UdpSender sender({"127.0.0.1", receiver.port()});
  PoseFrame f;
  f.t_s = 3.25;
  f.elbow_rad = 0.5;
  f.status = StreamStatus::kInitialising;
  const auto datagram = encodePoseDatagram(f, 42, 0x5e55104u);
  REQUIRE(sender.send(datagram));
  const auto got = receiver.receive(2000);
  const DecodedPose d = decodePoseDatagram(got);
  REQUIRE(d.error == DatagramError::kNone);
  CHECK(d.sequence == 42);
  CHECK(d.frame.t_s == 3.25);
  CHECK(d.frame.status == StreamStatus::kInitialising);
  // Over the UDP maximum: sendto fails with EMSGSIZE, which is counted.
  const std::vector<std::uint8_t> too_big(70000, 0);
  CHECK_FALSE(sender.send(too_big));
  const UdpSenderCounters c = sender.counters();
  CHECK(c.datagrams_sent == 1);
  CHECK(c.send_failures == 1);
  CHECK(c.last_errno == EMSGSIZE);
}

TEST_CASE("UDP: a loopback destination binds the socket to 127.0.0.1, any other is left to the kernel") {
  test::LoopbackReceiver receiver;
  UdpSender sender({"127.0.0.1", receiver.port()});
  // Bound at construction, before any send: the kernel's port on 127.0.0.1, not 0.0.0.0.
  const UdpDestination bound = sender.localAddress();
  CHECK(bound.host == "127.0.0.1");
  CHECK(bound.port != 0);
  // The receiver sees the datagram come from that address and port.
  const std::vector<std::uint8_t> bytes = {1, 2, 3};
  REQUIRE(sender.send(bytes));
  std::string source;
  CHECK(receiver.receive(2000, &source) == bytes);
  CHECK(source == bound.text());
  // Anywhere in 127.0.0.0/8, and "localhost", is loopback.
  for (const char* host : {"localhost", "127.1.2.3"}) {
    CAPTURE(host);
    CHECK(UdpSender({host, 9}).localAddress().host == "127.0.0.1");
  }
  // Another destination (TEST-NET-1, RFC 5737; nothing is sent) stays unbound until the first
  // sendto, which picks the source address from the route.
  const UdpDestination unbound = UdpSender({"192.0.2.1", 9}).localAddress();
  CHECK(unbound.host == "0.0.0.0");
  CHECK(unbound.port == 0);
}

TEST_CASE("PoseStreamer: both streams, sequence numbers counting up") {
  test::LoopbackReceiver pose_rx, vmc_rx;
  PoseStreamerParams p;
  p.pose = UdpDestination{"127.0.0.1", pose_rx.port()};
  p.vmc = UdpDestination{"127.0.0.1", vmc_rx.port()};
  p.vmc_rate_hz = 100.0;  // the samples' rate: a bundle per sample
  PoseStreamer streamer(p);
  const auto t0 = PoseStreamer::Clock::now();
  for (int i = 0; i < 3; ++i) {
    PoseFrame f;
    f.t_s = 0.01 * i;
    streamer.send(f, t0 + std::chrono::milliseconds(10 * i));
  }
  for (std::uint32_t i = 0; i < 3; ++i) {
    const DecodedPose d = decodePoseDatagram(pose_rx.receive(2000));
    REQUIRE(d.error == DatagramError::kNone);
    CHECK(d.sequence == i);
    CHECK(d.session_id == streamer.sessionId());
    const auto bundle = vmc_rx.receive(2000);
    REQUIRE(bundle.size() > 16);
    CHECK(std::string(bundle.begin(), bundle.begin() + 7) == "#bundle");
  }
  const PoseStreamerCounters c = streamer.counters();
  CHECK(c.frames == 3);
  CHECK(c.pose.datagrams_sent == 3);
  CHECK(c.vmc.datagrams_sent == 3);
  CHECK(c.vmc.send_failures == 0);
}

TEST_CASE("PoseStreamer: two senders on one port are told apart by session id, with no phantom losses") {
  // Two viewers on one machine, both on the default port: their datagrams interleave.
  test::LoopbackReceiver receiver;
  PoseStreamerParams p;
  p.pose = UdpDestination{"127.0.0.1", receiver.port()};
  p.vmc.reset();
  PoseStreamer a(p), b(p);
  REQUIRE(a.sessionId() != b.sessionId());
  // b has run for a while when the receiver starts counting: its sequence is 1000 ahead.
  constexpr std::uint32_t kHeadStart = 1000;
  std::uint32_t drained = 0;
  for (std::uint32_t i = 0; i < kHeadStart; ++i) {
    b.send(PoseFrame{});
    drained += receiver.receive(2000).empty() ? 0 : 1;
  }
  REQUIRE(drained == kHeadStart);
  constexpr std::uint32_t kEach = 50;
  for (std::uint32_t i = 0; i < kEach; ++i) {
    PoseFrame f;
    f.t_s = 0.01 * i;
    a.send(f);
    if (i % 3 != 0) b.send(f);  // irregular interleaving: b lags, then catches up
    if (i % 3 == 2) b.send(f);
  }
  while (b.counters().frames < kHeadStart + kEach) b.send(PoseFrame{});

  PoseLossCounter by_session, as_one_stream;
  for (std::uint32_t i = 0; i < 2 * kEach; ++i) {
    DecodedPose d = decodePoseDatagram(receiver.receive(2000));
    REQUIRE(d.error == DatagramError::kNone);
    by_session.add(d);
    d.session_id.reset();  // what a receiver sees without the session id (version 1)
    as_one_stream.add(d);
  }
  const auto senders = by_session.senders();
  REQUIRE(senders.size() == 2);
  for (const PoseStreamer* s : {&a, &b}) {
    const PoseSenderStats stats = senders.at(s->sessionId());
    CHECK(stats.received == kEach);
    CHECK(stats.lost == 0);
    CHECK(stats.late == 0);
  }
  CHECK(senders.at(a.sessionId()).newest_sequence == kEach - 1);
  CHECK(senders.at(b.sessionId()).newest_sequence == kHeadStart + kEach - 1);
  // Counted as one stream, the gap between the two sequences reads as losses.
  const PoseSenderStats mixed = as_one_stream.senders().at(PoseLossCounter::kNoSessionId);
  MESSAGE("the two senders counted as one stream: " << mixed.lost << " phantom losses, " << mixed.late << " late");
  CHECK(mixed.lost == kHeadStart + kEach - 2 * kEach);
}

namespace {

// Debian's liblo `oscdump` on a loopback port the kernel just handed out, its stdout piped
// back. Construct only when available().
class Oscdump {
 public:
  static bool available() { return !std::string(ARMTRACKER_OSCDUMP).empty(); }

  Oscdump() {
    {
      test::LoopbackReceiver probe;  // a free port, released for oscdump to take
      port_ = probe.port();
    }
    int out_pipe[2];
    REQUIRE(::pipe2(out_pipe, O_CLOEXEC) == 0);
    child_ = ::fork();
    REQUIRE(child_ >= 0);
    if (child_ == 0) {
      ::dup2(out_pipe[1], STDOUT_FILENO);
      const std::string port_text = std::to_string(port_);
      ::execl(ARMTRACKER_OSCDUMP, "oscdump", "-L", port_text.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(out_pipe[1]);
    out_ = out_pipe[0];
  }
  ~Oscdump() {
    ::kill(child_, SIGTERM);
    ::waitpid(child_, nullptr, 0);
    ::close(out_);
  }
  Oscdump(const Oscdump&) = delete;
  Oscdump& operator=(const Oscdump&) = delete;
  std::uint16_t port() const { return port_; }

  // oscdump needs a moment to bind: calls send() every 100 ms until `count` lines are back
  // (at most 10 s). Each line is "TIMETAG ADDRESS TYPES VALUES"; oscdump stamps the arrival
  // time, dropped here.
  std::vector<std::string> lines(std::size_t count, const std::function<void()>& send) {
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline &&
           static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) < count) {
      send();
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 100) == 1) {
        char buffer[4096];
        const ssize_t n = ::read(out_, buffer, sizeof buffer);
        if (n <= 0) break;
        text.append(buffer, static_cast<std::size_t>(n));
      }
    }
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line) && out.size() < count;) out.push_back(line.substr(line.find(' ') + 1));
    return out;
  }

 private:
  std::uint16_t port_ = 0;
  pid_t child_ = -1;
  int out_ = -1;
};

// The streamer's clock for the bundles oscdump gets: 100 ms apart, each one due at 60 Hz.
std::function<void()> sendEvery100ms(PoseStreamer& streamer, const PoseFrame& frame) {
  const auto t0 = PoseStreamer::Clock::now();
  return [&streamer, frame, t0, k = 0]() mutable { streamer.send(frame, t0 + std::chrono::milliseconds(100 * k++)); };
}

std::string f6(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%f", static_cast<double>(static_cast<float>(v + 0.0)));
  return b;
}

std::string boneLine(const std::string& address, const std::string& name, const Eigen::Vector3d& p, double qx, double qy,
                     double qz, double qw) {
  return address + " sfffffff \"" + name + "\" " + f6(p.x()) + " " + f6(p.y()) + " " + f6(p.z()) + " " + f6(qx) + " " +
         f6(qy) + " " + f6(qz) + " " + f6(qw);
}

// A Bone/Pos or Root/Pos line as oscdump prints it: "ADDRESS sfffffff "NAME" px py pz qx qy qz qw".
struct DumpedBone {
  std::string address, name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

DumpedBone parseBoneLine(const std::string& line) {
  std::istringstream in(line);
  DumpedBone b;
  std::string types;
  double v[7] = {};
  in >> b.address >> types >> b.name;
  for (double& x : v) in >> x;
  REQUIRE_MESSAGE(in, "not a bone line: " << line);
  CHECK(types == "sfffffff");
  b.name = b.name.substr(1, b.name.size() - 2);  // the quotes
  b.position = Eigen::Vector3d(v[0], v[1], v[2]);
  b.rotation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
  return b;
}

// "/VMC/Ext/T f 0.300000" carries the streamer's clock: a multiple of the 100 ms between sends.
void checkTimeLine(const std::string& line) {
  CHECK(line.rfind("/VMC/Ext/T f ", 0) == 0);
  const double t_s = std::stod(line.substr(13));
  CHECK(t_s >= 0.0);
  CHECK(std::abs(t_s * 10.0 - std::round(t_s * 10.0)) < 1e-4);
}

}  // namespace

TEST_CASE("VMC: oscdump (liblo) prints the bundle's messages as expected (no model: the humanoid skeleton)") {
  if (!Oscdump::available()) {
    MESSAGE("skipped: oscdump not found at configure time (Debian package liblo-tools)");
    return;
  }
  Oscdump oscdump;
  ArmGeometry geometry;  // right arm, 0.30 m, 0.25 m
  PoseStreamerParams params;
  params.pose.reset();
  params.vmc = UdpDestination{"127.0.0.1", oscdump.port()};
  params.geometry = geometry;
  PoseStreamer streamer(params);
  PoseFrame f;
  f.t_s = 12.5;
  f.q_G_from_upperarm = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));  // arm swung forward
  f.elbow_rad = kPi / 2;
  f.status = StreamStatus::kTracking;
  const std::vector<std::string> lines = oscdump.lines(7, sendEvery100ms(streamer, f));
  REQUIRE(lines.size() == 7);

  const HumanoidSkeleton s = humanoidSkeleton(geometry);
  const auto offset = [&](int joint) { return unityFromG(s.joints[static_cast<std::size_t>(joint)].offset_G_m); };
  const double h = std::sqrt(0.5);
  CHECK(lines[0] == "/VMC/Ext/OK iiii 1 3 0 1");  // loaded, calibrated, normal mode, tracking
  checkTimeLine(lines[1]);
  CHECK(lines[2] == "/VMC/Ext/Root/Pos sfffffff \"root\" 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000 1.000000");
  CHECK(lines[3] == boneLine("/VMC/Ext/Bone/Pos", "RightShoulder", offset(s.shoulder), 0, 0, 0, 1));
  // 90° about z_G (up) is 90° about −Y in Unity's left-handed axes: (0, −√½, 0, √½).
  CHECK(lines[4] == boneLine("/VMC/Ext/Bone/Pos", "RightUpperArm", offset(s.upper_arm), 0, -h, 0, h));
  CHECK(lines[5] == "/VMC/Ext/Bone/Pos sfffffff \"RightLowerArm\" 0.300000 0.000000 0.000000 0.000000 -0.707107 0.000000 0.707107");
  CHECK(lines[6] == "/VMC/Ext/Bone/Pos sfffffff \"RightHand\" 0.250000 0.000000 0.000000 0.000000 0.000000 0.000000 1.000000");
}

TEST_CASE("VMC: oscdump (liblo) receives both bone forms of a drawn rig with rotated rest bones") {
  if (!Oscdump::available()) {
    MESSAGE("skipped: oscdump not found at configure time (Debian package liblo-tools)");
    return;
  }
  const ArmGeometry geometry = test::fixtureGeometry(ArmSide::kRight);
  const test::FittedRig fitted(test::rotatedBoneHumanoid(), geometry);
  const auto chain = fitted.chain();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));  // arm swung forward
  const double theta = kPi / 2;
  // Expected, apart from the VMC code: the normalised form by its definition (turns from the
  // T-pose in the model's axes, offsets between the model's joints), the non-normalised form
  // as the viewer's retargeter poses the model's nodes.
  const auto rest = fitted.model.globalTransforms(fitted.model.restPose());
  const std::vector<assets::Transform> drawn = fitted.retargeter.pose(q, theta).local_pose;
  const Eigen::Quaterniond hinge(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));  // right arm: +θ about z_G
  const char* names[] = {"RightShoulder", "RightUpperArm", "RightLowerArm", "RightHand"};
  std::vector<DumpedBone> dumped[2];
  for (const VmcMode mode : {VmcMode::kNonNormalised, VmcMode::kNormalised}) {
    CAPTURE(vmcModeName(mode));
    Oscdump oscdump;
    PoseStreamerParams params;
    params.pose.reset();
    params.vmc = UdpDestination{"127.0.0.1", oscdump.port()};
    params.geometry = geometry;
    params.vmc_rig = assets::vmcRig(fitted.model, fitted.rig, fitted.retargeter);
    params.vmc_mode = mode;
    PoseStreamer streamer(params);
    PoseFrame f;
    f.q_G_from_upperarm = q;
    f.elbow_rad = theta;
    f.status = StreamStatus::kInitialising;
    const std::vector<std::string> lines = oscdump.lines(7, sendEvery100ms(streamer, f));
    REQUIRE(lines.size() == 7);
    CHECK(lines[0] == "/VMC/Ext/OK iiii 1 2 0 0");  // loaded, calibrating (the T-pose window), not tracking
    checkTimeLine(lines[1]);
    for (std::size_t k = 0; k < 4; ++k) {
      CAPTURE(names[k]);
      const DumpedBone b = parseBoneLine(lines[3 + k]);
      CHECK(b.address == "/VMC/Ext/Bone/Pos");
      CHECK(b.name == names[k]);
      const std::size_t node = static_cast<std::size_t>(chain[k]);
      Eigen::Vector3d position;
      Eigen::Quaterniond rotation;
      if (mode == VmcMode::kNonNormalised) {
        position = unityFromGltf(fitted.model.nodes[node].local.translation);
        rotation = unityFromGltf(drawn[node].rotation);
      } else {
        const std::size_t from = static_cast<std::size_t>(k == 0 ? fitted.model.nodes[node].parent : chain[k - 1]);
        position = unityFromGltf(glm::vec3(rest[node][3]) - glm::vec3(rest[from][3]));
        rotation = k == 1 ? unityFromG(q) : k == 2 ? unityFromG(hinge) : Eigen::Quaterniond::Identity();
      }
      // oscdump prints 6 decimals.
      CHECK((b.position - position).norm() < 2e-6);
      CHECK(test::angleDeg(b.rotation, rotation) < 1e-3);
      dumped[mode == VmcMode::kNormalised].push_back(b);
    }
  }
  // The forms differ for this rig: the same pose, other numbers.
  for (std::size_t k = 0; k < 4; ++k) CHECK(test::angleDeg(dumped[0][k].rotation, dumped[1][k].rotation) > 10.0);
}
