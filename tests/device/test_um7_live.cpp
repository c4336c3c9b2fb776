// `--protocol um7` against the virtual UM7 over a real pseudo-terminal, both ways: the host
// sets the UM7 up (or keeps its rates) and tracks whatever form it broadcasts in; the virtual
// UM7 answers a third-party driver's handshake; a baud switch, a UM7 at the wrong baud and an
// unplug (a power cycle) behave as with the real sensor.
#include <doctest/doctest.h>

#include <atomic>
#include <functional>
#include <thread>

#include "armtracker/device/serial_port.hpp"
#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"

using namespace armtracker;
using namespace armtracker::device;
using armtracker::sim::streamSimulation;
using armtracker::sim::StreamParams;
using namespace std::chrono_literals;

namespace {

struct LiveRun {
  std::uint64_t generated = 0;
  std::uint64_t states = 0;
  pipeline::PipelineStats stats;
};

// The pipeline over a DeviceSource (`source`, path filled in) while the virtual UM7 (`stream`)
// streams; the host opens the port first, as a user starts the tracker before the sensor.
LiveRun runLive(StreamParams stream, pipeline::DeviceSourceParams source, std::chrono::milliseconds sensor_late = {}) {
  VirtualDevice device;
  source.path = device.linkPath();
  source.protocol = WireProtocol::kUm7;
  stream.protocol = WireProtocol::kUm7;
  std::atomic<std::uint64_t> states{0};
  pipeline::PipelineParams params;
  params.on_state = [&](const pipeline::ArmState&, const pipeline::RawSample&) { states.fetch_add(1); };
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source); });
  pipe.start();
  for (int i = 0; i < 500 && !pipe.stats().link.connected; ++i) std::this_thread::sleep_for(2ms);
  REQUIRE(pipe.stats().link.connected);
  std::atomic<bool> stop{false};
  LiveRun run;
  std::this_thread::sleep_for(sensor_late);
  run.generated = streamSimulation(device, stream, stop);
  for (int i = 0; i < 100 && states.load() < run.generated; ++i) std::this_thread::sleep_for(10ms);
  pipe.stop();
  run.states = states.load();
  run.stats = pipe.stats();
  return run;
}

StreamParams motion(double seconds, double pace) {
  StreamParams stream;
  stream.motion.motion = sim::Motion::kShoulderFlexion;
  stream.motion.seed = 3;
  stream.seconds = seconds;
  stream.speed = pace;
  return stream;
}

}  // namespace

TEST_CASE("--protocol um7 tracks every broadcast form the UM7 is left in (host keeps the rates): >= 95 % of samples") {
  struct Form {
    um7::Broadcast broadcast;
    bool single_registers;
  };
  for (const Form form : {Form{um7::Broadcast::kAllRaw, false}, Form{um7::Broadcast::kRaw, false},
                          Form{um7::Broadcast::kRaw, true}, Form{um7::Broadcast::kProcessed, false},
                          Form{um7::Broadcast::kAllProcessed, false}}) {
    const std::string form_name = um7::broadcastName(form.broadcast);
    CAPTURE(form_name);
    CAPTURE(form.single_registers);
    StreamParams stream = motion(4.0, 4.0);
    stream.um7.broadcast = form.broadcast;
    stream.um7.single_registers = form.single_registers;
    pipeline::DeviceSourceParams source;
    source.um7_setup.broadcast.reset();  // keep
    const LiveRun run = runLive(stream, source);
    MESSAGE(form_name << std::string(form.single_registers ? " (single registers)" : "") << ": " << run.states << " of "
                      << run.generated << " samples tracked");
    CHECK(run.generated == 401);
    CHECK(run.states >= 0.95 * static_cast<double>(run.generated));
    REQUIRE(run.stats.link.um7);
    const Um7Status& u = *run.stats.link.um7;
    CHECK(u.state == "configured");
    CHECK(u.firmware == "U71C");
    CHECK(u.setup == "firmware U71C, broadcast rates kept as the UM7 had them, 115200 baud");
    const bool processed = form.broadcast == um7::Broadcast::kProcessed || form.broadcast == um7::Broadcast::kAllProcessed;
    CHECK((u.processed_samples == run.states) == processed);
    CHECK(u.health_packets >= 3);  // 1 Hz over 4 s of UM7 time
    REQUIRE(u.health);
    CHECK_FALSE(u.health->comm_overflow);
    CHECK(u.torn_readings == 0);
    CHECK(run.stats.link.crc_failures == 0);
  }
}

TEST_CASE("--protocol um7 sets the UM7 to the form asked for, from any form it starts in") {
  for (const um7::Broadcast asked : {um7::Broadcast::kAllRaw, um7::Broadcast::kRaw, um7::Broadcast::kProcessed}) {
    const std::string asked_name = um7::broadcastName(asked);
    CAPTURE(asked_name);
    StreamParams stream = motion(3.0, 4.0);
    stream.um7.broadcast = asked == um7::Broadcast::kProcessed ? um7::Broadcast::kAllRaw : um7::Broadcast::kAllProcessed;
    pipeline::DeviceSourceParams source;
    source.um7_setup.broadcast = asked;
    const LiveRun run = runLive(stream, source);
    REQUIRE(run.stats.link.um7);
    const Um7Status& u = *run.stats.link.um7;
    CHECK(u.state == "configured");
    CHECK(u.setup == std::string("firmware U71C, ") + um7::broadcastName(asked) + " at 100 Hz, health 1 Hz, 115200 baud");
    CHECK(run.states >= 0.95 * static_cast<double>(run.generated));
    // The setup's three exchanges take a few samples' time; after them every sample is of the
    // form asked for, and the switch loses none.
    const bool processed = asked == um7::Broadcast::kProcessed;
    if (processed) {
      CHECK(u.processed_samples + 10 >= run.states);
    } else {
      CHECK(u.processed_samples <= 10);
    }
  }
}

TEST_CASE("--protocol um7 --um7-baud 230400: the UM7 confirms at 115200, both switch, tracking goes on") {
  StreamParams stream = motion(3.0, 4.0);
  pipeline::DeviceSourceParams source;
  source.um7_setup.baud = 230400;
  const LiveRun run = runLive(stream, source);
  REQUIRE(run.stats.link.um7);
  CHECK(run.stats.link.um7->setup == "firmware U71C, all-raw at 100 Hz, health 1 Hz, 230400 baud");
  CHECK(run.states >= 0.95 * static_cast<double>(run.generated));
  CHECK(run.stats.link.crc_failures == 0);
}

TEST_CASE("--protocol um7 with the UM7 at another baud: the setup fails with the reason, nothing is tracked") {
  StreamParams stream = motion(1.5, 1.0);  // 1.5 s: longer than the setup's 5 × 100 ms
  stream.um7.baud = 57600;
  const LiveRun run = runLive(stream, {});
  REQUIRE(run.stats.link.um7);
  CHECK(run.stats.link.um7->state == "failed");
  CHECK(run.stats.link.um7->setup ==
        "UM7 setup failed: no reply to GET_FW_REVISION after 5 tries of 100 ms: is a UM7 connected, at 115200 baud?");
  CHECK(run.states == 0);
  CHECK(run.stats.link.bytes > 1000);  // noise arrived, and was not taken for samples
}

TEST_CASE("--protocol um7 with a UM7 that powers up after the port opened: set up once it talks") {
  StreamParams stream = motion(3.0, 4.0);
  stream.um7.broadcast = um7::Broadcast::kRaw;
  const LiveRun run = runLive(stream, {}, 800ms);  // the first setup gives up after 500 ms of silence
  REQUIRE(run.stats.link.um7);
  CHECK(run.stats.link.um7->state == "configured");
  CHECK(run.stats.link.um7->setup == "firmware U71C, all-raw at 100 Hz, health 1 Hz, 115200 baud");
  CHECK(run.states >= 0.95 * static_cast<double>(run.generated));
}

TEST_CASE("--protocol um7 across an unplug: the UM7 comes back with its flash settings and is set up again") {
  StreamParams stream = motion(6.0, 4.0);
  stream.um7.broadcast = um7::Broadcast::kAllProcessed;  // its flash
  stream.unplug_every_s = 3.0;  // unplugged from 3 to 4 s
  stream.unplug_for_s = 1.0;
  pipeline::DeviceSourceParams source;
  source.reconnect_interval = 20ms;
  const LiveRun run = runLive(stream, source);  // asks for all raw
  REQUIRE(run.stats.link.um7);
  const Um7Status& u = *run.stats.link.um7;
  CHECK(run.stats.link.reconnects == 1);
  CHECK(u.state == "configured");
  // Without a new setup after the power cycle, the 4 s after it would come from the processed
  // registers; with it, at most the samples before the setup's reply (a few per open).
  CHECK(u.processed_samples < 20);
  CHECK(run.states >= 0.95 * static_cast<double>(run.generated - 100));  // the unplugged second
}

TEST_CASE("virtual UM7 answers a third-party driver's handshake (ros-drivers/um7: sendWaitAck, GET_FW_VERSION)") {
  VirtualDevice device;
  StreamParams stream = motion(3.0, 1.0);
  stream.protocol = WireProtocol::kUm7;
  SerialPort port(device.linkPath(), SerialParams{});
  std::atomic<bool> stop{false};
  std::thread streamer([&] { streamSimulation(device, stream, stop); });
  um7::Parser parser;
  // Every good packet that arrives within `period`, to `on_packet` (true: stop reading).
  const auto readPackets = [&](std::chrono::milliseconds period, const std::function<bool(const um7::Packet&)>& on_packet) {
    const auto deadline = std::chrono::steady_clock::now() + period;
    std::array<std::uint8_t, 512> buffer{};
    while (std::chrono::steady_clock::now() < deadline) {
      std::size_t n = 0;
      if (port.read(buffer, n, 20ms) != SerialPort::ReadStatus::kData) continue;
      parser.feed(std::span(buffer.data(), n));
      um7::Packet p;
      for (um7::ParseStatus s; (s = parser.next(p)) != um7::ParseStatus::kNeedMore;) {
        if (s == um7::ParseStatus::kPacket && on_packet(p)) return;
      }
    }
  };
  // As that driver does: send, then read packets until one has the request's address.
  const auto sendWaitAck = [&](const um7::Packet& request) -> std::optional<um7::Packet> {
    for (int attempt = 0; attempt < 5; ++attempt) {
      REQUIRE(port.write(um7::encode(request), 100ms));
      std::optional<um7::Packet> answer;
      readPackets(200ms, [&](const um7::Packet& p) {
        if (p.address == request.address) answer = p;
        return answer.has_value();
      });
      if (answer) return answer;
    }
    return std::nullopt;
  };
  const std::array<std::uint32_t, 1> settings = {um7::ComSettings{}.toRegister()};  // 115200
  const auto settings_ack = sendWaitAck(um7::writeRequest(um7::kCregComSettings, settings));
  REQUIRE(settings_ack);
  CHECK(um7::isCompletion(*settings_ack, um7::kCregComSettings));
  const std::array<std::uint32_t, 1> rates2 = {20u};  // all raw at 20 Hz
  const auto rates_ack = sendWaitAck(um7::writeRequest(um7::kCregComRates2, rates2));
  REQUIRE(rates_ack);
  CHECK(um7::isCompletion(*rates_ack, um7::kCregComRates2));
  const auto firmware = sendWaitAck(um7::command(um7::kCmdGetFwRevision));
  REQUIRE(firmware);
  CHECK(um7::firmwareRevision(*firmware) == std::optional<std::string>("U71C"));
  // The broadcasts now come at 20 Hz: count the all-raw batches over one second.
  int batches = 0;
  readPackets(1000ms, [&](const um7::Packet& p) {
    batches += p.address == um7::kDregGyroRawXy && p.registers() == 11;
    return false;
  });
  CHECK(batches >= 17);
  CHECK(batches <= 23);
  stop.store(true);
  streamer.join();
}
