// The host's side of a UM7 connected directly, without a pty: the virtual UM7's answers to
// every class of host packet, its broadcasts and UART model; the sample assembler over every
// broadcast form (and torn, slow and missing parts); the setup's exchange, retries and
// refusals against the virtual UM7 through a simulated wire.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>

#include "armtracker/device/um7_configurator.hpp"
#include "armtracker/device/um7_samples.hpp"
#include "armtracker/device/virtual_um7.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

using namespace armtracker;
using namespace armtracker::device;
using Bytes = std::vector<std::uint8_t>;
using Packets = std::vector<Bytes>;

namespace {

std::vector<um7::Packet> parse(const Packets& encoded) {
  um7::Parser parser;
  std::vector<um7::Packet> out;
  for (const Bytes& b : encoded) {
    parser.feed(b);
    um7::Packet p;
    for (um7::ParseStatus s; (s = parser.next(p)) != um7::ParseStatus::kNeedMore;) {
      REQUIRE(s == um7::ParseStatus::kPacket);
      out.push_back(p);
    }
  }
  return out;
}

// The virtual UM7's single reply to one host packet.
um7::Packet ask(VirtualUm7& um7, const Bytes& request) {
  Packets replies;
  um7.receive(request, replies);
  const std::vector<um7::Packet> packets = parse(replies);
  REQUIRE(packets.size() == 1);
  return packets[0];
}

um7::Packet ask(VirtualUm7& um7, const um7::Packet& request) { return ask(um7, um7::encode(request)); }

// Simulated sensor samples of an arm motion (seed 4), as the virtual device streams them.
std::vector<sim::SimSample> motion(double seconds) {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kShoulderAbduction;
  spec.duration_s = seconds;
  spec.seed = 4;
  return sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, ArmGeometry{}, seconds, spec.seed);
}

// The virtual UM7 broadcasting `samples` with `params`, its packets fed to an assembler;
// `tamper` may drop packets (return false).
struct Broadcast {
  std::vector<um7::AssembledSample> samples;
  um7::AssemblyStats stats;
  std::uint64_t packets = 0;
};
Broadcast broadcast(const std::vector<sim::SimSample>& samples, VirtualUm7Params params,
                    const std::function<void(VirtualUm7&)>& setup = {},
                    const std::function<bool(const Bytes&, std::size_t)>& keep = {}) {
  VirtualUm7 um7(params);
  if (setup) setup(um7);
  um7::SampleAssembler assembler({}, RawScalingParams{}, 2048);
  Broadcast out;
  double previous_t_s = samples.front().t_s - 0.01;
  for (const sim::SimSample& s : samples) {
    Packets packets;
    um7.sample(s.imu, s.t_s, s.t_s - previous_t_s, packets);
    previous_t_s = s.t_s;
    for (const Bytes& bytes : packets) {
      if (keep && !keep(bytes, out.packets++)) continue;
      for (const um7::Packet& p : parse({bytes})) assembler.push(p, out.samples);
    }
  }
  out.stats = assembler.stats();
  return out;
}

// As a host would: CREG_COM_RATES1 written with another raw magnetometer rate.
void setRawMagRate(VirtualUm7& um7, std::uint8_t hz) {
  um7::BroadcastRates r = um7.rates();
  r.raw_mag_hz = hz;
  Packets ignored;
  um7.receive(um7::encode(um7::writeRequest(um7::kCregComRates1, std::array<std::uint32_t, 1>{r.toRegisters()[0]})), ignored);
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

TEST_CASE("virtual UM7: reads, writes, commands and every error reply, as the datasheet says") {
  VirtualUm7 um7;
  SUBCASE("a batch read of the rates returns them; a data register read returns its value") {
    const um7::Packet rates = ask(um7, um7::readRequest(um7::kCregComRates1, 7));
    CHECK(rates.type.has_data);
    CHECK(rates.address == um7::kCregComRates1);
    REQUIRE(rates.registers() == 7);
    CHECK(rates.reg(1) == 100u);  // RATES2: all raw at 100 Hz (the power-up form)
    CHECK(rates.reg(5) == (4u << 16));  // RATES6: health code 4 = 1 Hz
    const um7::Packet settings = ask(um7, um7::readRequest(um7::kCregComSettings));
    CHECK(um7::ComSettings::fromRegister(settings.reg(0)).baud_code == 5);  // 115200
    const um7::Packet health = ask(um7, um7::readRequest(um7::kDregHealth));
    CHECK(health.address == um7::kDregHealth);
    CHECK(health.registers() == 1);
  }
  SUBCASE("a write is confirmed by COMMAND_COMPLETE and takes effect") {
    const auto regs = um7::broadcastRates(um7::Broadcast::kProcessed, 50, 5).toRegisters();
    const um7::Packet done = ask(um7, um7::writeRequest(um7::kCregComRates1, regs));
    CHECK(um7::isCompletion(done, um7::kCregComRates1));
    CHECK_FALSE(done.type.command_failed);
    CHECK(um7.rates().proc_gyro_hz == 50);
    CHECK(um7.rates().all_raw_hz == 0);
    CHECK(um7.stats().writes == 1);
  }
  SUBCASE("a write to a data register fails (COMMAND_FAILED); the register is unchanged") {
    const um7::Packet failed = ask(um7, um7::writeRequest(um7::kDregGyroRawXy, std::array<std::uint32_t, 1>{7u}));
    CHECK(um7::isCompletion(failed, um7::kDregGyroRawXy));
    CHECK(failed.type.command_failed);
    CHECK(ask(um7, um7::readRequest(um7::kDregGyroRawXy)).reg(0) == 0u);
  }
  SUBCASE("error replies: bad checksum 0xFD, unknown address 0xFE, batch past the array 0xFF") {
    Bytes corrupted = um7::encode(um7::readRequest(um7::kCregComSettings));
    corrupted.back() ^= 0x01;
    CHECK(ask(um7, corrupted).address == um7::kReplyBadChecksum);
    CHECK(ask(um7, um7::readRequest(0x30)).address == um7::kReplyUnknownAddress);
    um7::Packet hidden = um7::readRequest(um7::kCregComSettings);
    hidden.type.hidden = true;
    CHECK(ask(um7, hidden).address == um7::kReplyUnknownAddress);
    CHECK(ask(um7, um7::readRequest(0x19, 3)).address == um7::kReplyInvalidBatchSize);  // 0x19..0x1B, the last is 0x1A
    CHECK(ask(um7, um7::readRequest(0x86, 4)).address == um7::kReplyInvalidBatchSize);  // past DREG_GPS_SAT_11_12
    CHECK(ask(um7, Bytes{'s', 'n', 'p', 0xC0, 0x01, 0x01, 0x74}).address == um7::kReplyInvalidBatchSize);  // BL 0
    CHECK(um7.stats().bad_checksums == 1);
    CHECK(um7.stats().unknown_addresses == 2);
    CHECK(um7.stats().invalid_batches == 3);
  }
  SUBCASE("commands: the firmware revision, flash commit and power cycle, factory reset") {
    CHECK(um7::firmwareRevision(ask(um7, um7::command(um7::kCmdGetFwRevision))) == std::optional<std::string>("U71C"));
    CHECK(um7::isCompletion(ask(um7, um7::command(um7::kCmdZeroGyros)), um7::kCmdZeroGyros));
    CHECK(um7::isCompletion(ask(um7, um7::command(um7::kCmdResetEkf)), um7::kCmdResetEkf));
    const auto raw = um7::broadcastRates(um7::Broadcast::kRaw, 20, 0).toRegisters();
    ask(um7, um7::writeRequest(um7::kCregComRates1, raw));
    um7.powerCycle();  // not committed: back to all raw
    CHECK(um7.rates().all_raw_hz == 100);
    ask(um7, um7::writeRequest(um7::kCregComRates1, raw));
    CHECK(um7::isCompletion(ask(um7, um7::command(um7::kCmdFlashCommit)), um7::kCmdFlashCommit));
    um7.powerCycle();
    CHECK(um7.rates().raw_gyro_hz == 20);
    ask(um7, um7::command(um7::kCmdResetToFactory));
    CHECK(um7.rates().all_raw_hz == 100);
    CHECK(um7.rates().raw_gyro_hz == 0);
  }
}

TEST_CASE("virtual UM7: health at its rate code, a baud too low for the rates overflows, and health says so") {
  const std::vector<sim::SimSample> samples = motion(4.0);  // 401 samples at 100 Hz
  VirtualUm7Params params;
  params.health_code = 5;  // 2 Hz
  std::size_t health = 0;
  broadcast(samples, params, {}, [&](const Bytes& b, std::size_t) {
    health += b[4] == um7::kDregHealth;
    return true;
  });
  CHECK(health == 8);  // 4 s at 2 Hz
  params.baud = 9600;  // 960 bytes/s against 100 × 51 bytes/s of all-raw batches
  params.health_code = 4;
  std::size_t bytes = 0, overflowed_health = 0;
  const Broadcast slow = broadcast(samples, params, {}, [&](const Bytes& b, std::size_t) {
    bytes += b.size();
    if (b[4] == um7::kDregHealth) overflowed_health += um7::Health::fromRegister((b[5] << 24) | (b[6] << 16) | (b[7] << 8) | b[8]).comm_overflow;
    return true;
  });
  CHECK(bytes <= 4 * 960 + 2 * 51);  // the UART's bound, plus the 20 ms queue
  CHECK(bytes > 3 * 960);
  CHECK(overflowed_health == 4);
  CHECK(slow.samples.size() < samples.size() / 3);
}

TEST_CASE("UM7 sample assembly: every broadcast form gives the same samples") {
  const std::vector<sim::SimSample> samples = motion(3.0);
  VirtualUm7Params params;
  const Broadcast all_raw = broadcast(samples, params);
  REQUIRE(all_raw.samples.size() == samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    CHECK(all_raw.samples[i].imu.t_s == static_cast<double>(static_cast<float>(samples[i].t_s)));
    CHECK_FALSE(all_raw.samples[i].processed);
    CHECK_FALSE(all_raw.samples[i].mag_held);
    // Rounded to whole counts: 1/16.4 °/s, 1/4096 g, 0.092 µT.
    CHECK((all_raw.samples[i].imu.gyro_sensor_rad_s - samples[i].imu.gyro_sensor_rad_s).norm() < 1e-3);
    CHECK((all_raw.samples[i].imu.mag_sensor_ut - samples[i].imu.mag_sensor_ut).norm() < 0.1);
  }
  const auto same = [&](const Broadcast& b) {
    REQUIRE(b.samples.size() == all_raw.samples.size());
    for (std::size_t i = 0; i < b.samples.size(); ++i) {
      CHECK(b.samples[i].imu.t_s == all_raw.samples[i].imu.t_s);
      CHECK(b.samples[i].imu.gyro_sensor_rad_s == all_raw.samples[i].imu.gyro_sensor_rad_s);
      CHECK(b.samples[i].imu.accel_sensor_mps2 == all_raw.samples[i].imu.accel_sensor_mps2);
      CHECK(b.samples[i].imu.mag_sensor_ut == all_raw.samples[i].imu.mag_sensor_ut);
    }
  };
  SUBCASE("per-sensor raw batches") {
    params.broadcast = um7::Broadcast::kRaw;
    same(broadcast(samples, params));
  }
  SUBCASE("single registers, raw") {
    params.broadcast = um7::Broadcast::kRaw;
    params.single_registers = true;
    same(broadcast(samples, params));
  }
  SUBCASE("the all-raw batch as single registers") {
    params.single_registers = true;
    same(broadcast(samples, params));
  }
  SUBCASE("raw and processed both broadcast: the raw ones make the samples") {
    const Broadcast both = broadcast(samples, params, [](VirtualUm7& um7) {
      Packets ignored;
      um7.receive(um7::encode(um7::writeRequest(um7::kCregComRates4, std::array<std::uint32_t, 1>{100u})), ignored);
    });
    same(both);
  }
  for (const um7::Broadcast form : {um7::Broadcast::kProcessed, um7::Broadcast::kAllProcessed}) {
    const std::string form_name = um7::broadcastName(form);
    CAPTURE(form_name);
    params.broadcast = form;
    params.single_registers = false;
    const Broadcast processed = broadcast(samples, params);
    REQUIRE(processed.samples.size() == samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const ImuSample& got = processed.samples[i].imu;
      CHECK(processed.samples[i].processed);
      // Floats: 7 digits of °/s and g; the field's direction (its norm is the UM7's unit norm × 50 µT).
      CHECK((got.gyro_sensor_rad_s - samples[i].imu.gyro_sensor_rad_s).norm() < 1e-5);
      CHECK((got.accel_sensor_mps2 - samples[i].imu.accel_sensor_mps2).norm() < 1e-5);
      CHECK(angleBetween(got.mag_sensor_ut, samples[i].imu.mag_sensor_ut) < 1e-6);
      CHECK(std::abs(got.mag_sensor_ut.norm() / samples[i].imu.mag_sensor_ut.norm() - 50.0 / samples[0].imu.mag_sensor_ut.norm()) < 1e-5);
    }
  }
}

TEST_CASE("UM7 sample assembly: a lost register drops its reading, never tears it, slow and absent magnetometers") {
  const std::vector<sim::SimSample> samples = motion(2.0);  // 201 samples
  VirtualUm7Params params;
  params.broadcast = um7::Broadcast::kRaw;
  SUBCASE("single registers with one gyro XY lost: that reading is dropped, its sample too") {
    params.single_registers = true;
    bool dropped = false;
    int gyro_xy_seen = 0;
    const Broadcast b = broadcast(samples, params, {}, [&](const Bytes& bytes, std::size_t) {
      if (bytes[4] == um7::kDregGyroRawXy && ++gyro_xy_seen == 50) {
        dropped = true;
        return false;
      }
      return true;
    });
    CHECK(dropped);
    CHECK(b.stats.torn_readings == 1);
    CHECK(b.samples.size() == samples.size() - 1);
    const Broadcast whole = broadcast(samples, params);
    // Every sample that was made is one the whole stream made too.
    std::size_t j = 0;
    for (const um7::AssembledSample& s : b.samples) {
      while (j < whole.samples.size() && whole.samples[j].imu.t_s != s.imu.t_s) ++j;
      REQUIRE(j < whole.samples.size());
      CHECK(s.imu.gyro_sensor_rad_s == whole.samples[j].imu.gyro_sensor_rad_s);
    }
  }
  SUBCASE("magnetometer at half the rate: the newest reading is held for the samples between") {
    const Broadcast b = broadcast(samples, params, [](VirtualUm7& um7) { setRawMagRate(um7, 50); });
    CHECK(b.samples.size() >= samples.size() - 1);  // the last one waits for a part that never comes
    CHECK(b.stats.mag_held >= samples.size() / 2 - 1);
    CHECK(b.stats.mag_missing == 1);  // the first sample: no field had come yet
    CHECK(std::isnan(b.samples.front().imu.mag_sensor_ut.x()));
    for (std::size_t i = 1; i < b.samples.size(); ++i) CHECK(std::isfinite(b.samples[i].imu.mag_sensor_ut.x()));
  }
  SUBCASE("no magnetometer broadcast: samples without a field (NaN), counted") {
    const Broadcast b = broadcast(samples, params, [](VirtualUm7& um7) { setRawMagRate(um7, 0); });
    CHECK(b.samples.size() == samples.size() - 1);
    CHECK(b.stats.mag_missing == b.samples.size());
    CHECK(std::isnan(b.samples.front().imu.mag_sensor_ut.x()));
    CHECK(std::isfinite(b.samples.front().imu.gyro_sensor_rad_s.x()));
  }
}

TEST_CASE("UM7 sample assembly: plausibility of the time, restarts, magnetometer range") {
  um7::SampleAssembler assembler({}, RawScalingParams{}, 2048);
  std::vector<um7::AssembledSample> out;
  const auto sampleAt = [&](double t_s, std::int16_t mag_x) {
    um7::RawSensors raw;
    raw.accel_lsb = {0, 0, 4096};
    raw.mag_lsb = {mag_x, 0, 300};
    raw.gyro_time_s = raw.accel_time_s = raw.mag_time_s = static_cast<float>(t_s);
    const auto regs = raw.toRegisters();
    assembler.push(um7::dataPacket(um7::kDregGyroRawXy, regs), out);
  };
  sampleAt(100.0, 200);
  sampleAt(100.01, 200);
  sampleAt(100.005, 200);  // backwards: implausible
  sampleAt(102.0, 200);    // a jump over a second: implausible
  sampleAt(100.02, 3000);  // beyond the HMC5883L's range
  sampleAt(3.0, 200);      // far back: the UM7 restarted
  sampleAt(3.01, 200);
  sampleAt(9.0, 200);      // far ahead: dropped ...
  sampleAt(9.01, 200);     // ... but the next follows it: a gap in the stream, tracking goes on
  sampleAt(9.02, 200);
  REQUIRE(out.size() == 6);
  CHECK(out[2].restart);
  CHECK(out[2].imu.t_s == doctest::Approx(3.0));
  CHECK_FALSE(out[3].restart);
  CHECK(out[4].imu.t_s == doctest::Approx(9.01));
  CHECK(assembler.stats().implausible == 4);
  um7::Packet health = um7::dataPacket(um7::kDregHealth, std::array<std::uint32_t, 1>{1u << 2});
  CHECK(assembler.push(health, out));
  REQUIRE(assembler.health());
  CHECK(assembler.health()->gyro_failed);
  CHECK(assembler.health()->describe() == "gyro failed");
  CHECK_FALSE(assembler.push(um7::command(um7::kCregComRates1), out));  // a reply, not data
  CHECK_THROWS_AS(um7::SampleAssembler({.part_tolerance_s = 0.0}, RawScalingParams{}, 2048), std::invalid_argument);
}

namespace {

// The host's setup against a UM7 over a simulated wire, 1 ms a step: `wire` may change or
// drop what the host sends; `answer` replaces the virtual UM7's answer when it returns one.
struct SetupRun {
  um7::Configurator setup;
  VirtualUm7 um7;
  std::function<bool(Bytes&)> wire;                                     // false: lost
  std::function<std::optional<um7::Packet>(const um7::Packet&)> answer;  // an impostor's answer
  std::vector<unsigned> baud_switches;
  unsigned host_baud;
  SetupRun(um7::ConfigParams params, VirtualUm7Params um7_params = {}, unsigned port_baud = 115200)
      : setup(params, port_baud), um7(um7_params), host_baud(port_baud) {}

  void run(int max_ms = 3000) {
    auto now = um7::Configurator::Clock::time_point{} + std::chrono::seconds(1);
    for (int ms = 0; ms < max_ms && setup.state() == um7::Configurator::State::kRunning; ++ms) {
      now += std::chrono::milliseconds(1);
      const std::optional<um7::Packet> request = setup.poll(now);
      if (!request) continue;
      Bytes bytes = um7::encode(*request);
      if (wire && !wire(bytes)) continue;
      if (host_baud != um7.baud()) continue;  // the UM7 hears noise
      std::vector<um7::Packet> replies;
      if (const std::optional<um7::Packet> fake = answer ? answer(*request) : std::nullopt) {
        replies.push_back(*fake);
      } else {
        Packets encoded;
        const unsigned reply_baud = um7.baud();
        um7.receive(bytes, encoded);
        if (reply_baud != host_baud) continue;
        replies = parse(encoded);
      }
      for (const um7::Packet& p : replies) setup.onPacket(p, now);
      if (const std::optional<unsigned> b = setup.takeBaudSwitch()) {
        baud_switches.push_back(*b);
        host_baud = *b;
      }
    }
  }
};

}  // namespace

TEST_CASE("UM7 setup: firmware, settings and rates, each acknowledged, the UM7 then broadcasts what was asked") {
  VirtualUm7Params start;
  start.broadcast = um7::Broadcast::kProcessed;
  start.firmware = "U7AE";
  um7::ConfigParams params;
  params.broadcast = um7::Broadcast::kRaw;
  params.rate_hz = 50;
  SetupRun run(params, start);
  run.run();
  CHECK(run.setup.state() == um7::Configurator::State::kDone);
  CHECK(run.setup.firmware() == "U7AE");
  CHECK(run.setup.summary() == "firmware U7AE, raw at 50 Hz, health 1 Hz, 115200 baud");
  CHECK(run.setup.resends() == 0);
  CHECK(run.um7.rates().toRegisters() == um7::broadcastRates(um7::Broadcast::kRaw, 50, 4).toRegisters());
  CHECK(run.um7.configRegisters()[um7::kCregComRates7] == 0u);
  CHECK(run.um7.stats().writes == 1);  // the rates; the baud was right
  CHECK(run.baud_switches.empty());

  SUBCASE("keep: the rates are read around, not written") {
    params.broadcast.reset();
    SetupRun keep(params, start);
    keep.run();
    CHECK(keep.setup.state() == um7::Configurator::State::kDone);
    CHECK(keep.um7.stats().writes == 0);
    CHECK(keep.um7.rates().proc_gyro_hz == 100);
    CHECK(keep.setup.summary() == "firmware U7AE, broadcast rates kept as the UM7 had them, 115200 baud");
  }
}

TEST_CASE("UM7 setup: a baud change is a read-modify-write of CREG_COM_SETTINGS, confirmed at the old rate") {
  um7::ConfigParams params;
  params.baud = 230400;
  SetupRun run(params);
  // GPS settings the switch must keep.
  Packets ignored;
  um7::ComSettings gps;
  gps.gps_baud_code = 3;
  gps.gps_enabled = true;
  gps.sat_enabled = true;
  run.um7.receive(um7::encode(um7::writeRequest(um7::kCregComSettings, std::array<std::uint32_t, 1>{gps.toRegister()})), ignored);
  run.run();
  CHECK(run.setup.state() == um7::Configurator::State::kDone);
  CHECK(run.baud_switches == std::vector<unsigned>{230400});
  CHECK(run.um7.baud() == 230400);
  const um7::ComSettings after = um7::ComSettings::fromRegister(run.um7.configRegisters()[um7::kCregComSettings]);
  CHECK(after.gps_baud_code == 3);
  CHECK(after.gps_enabled);
  CHECK(after.sat_enabled);
  CHECK(run.setup.summary() == "firmware U71C, all-raw at 100 Hz, health 1 Hz, 230400 baud");  // rates sent at the new rate
}

TEST_CASE("UM7 setup: damaged and unanswered requests are resent, refusals and silence end it with the reason") {
  SUBCASE("the first request arrives damaged: the UM7's 0xFD reply makes the host resend at once") {
    SetupRun run({});
    int sends = 0;
    run.wire = [&](Bytes& b) {
      if (sends++ == 0) b[5] ^= 0x10;
      return true;
    };
    run.run(50);  // well inside one reply timeout: the resend did not wait for it
    CHECK(run.setup.state() == um7::Configurator::State::kDone);
    CHECK(run.setup.resends() == 1);
    CHECK(run.um7.stats().bad_checksums == 1);
  }
  SUBCASE("lost requests are resent after the reply timeout") {
    SetupRun run({});
    int sends = 0;
    run.wire = [&](Bytes&) { return sends++ % 2 == 1; };  // every other one lost
    run.run();
    CHECK(run.setup.state() == um7::Configurator::State::kDone);
    CHECK(run.setup.resends() == 3);
  }
  SUBCASE("COMMAND_FAILED is resent until the write succeeds") {
    SetupRun run({});
    int failures = 0;
    run.answer = [&](const um7::Packet& request) -> std::optional<um7::Packet> {
      if (request.address != um7::kCregComRates1 || failures++ >= 2) return std::nullopt;
      um7::Packet failed = um7::command(um7::kCregComRates1);
      failed.type.command_failed = true;
      return failed;
    };
    run.run();
    CHECK(run.setup.state() == um7::Configurator::State::kDone);
    CHECK(run.setup.resends() == 2);
  }
  SUBCASE("an unknown-address reply ends the setup with the step named") {
    SetupRun run({});
    run.answer = [](const um7::Packet& request) -> std::optional<um7::Packet> {
      if (request.address != um7::kCregComRates1) return std::nullopt;
      return um7::command(um7::kReplyUnknownAddress);
    };
    run.run();
    CHECK(run.setup.state() == um7::Configurator::State::kFailed);
    CHECK(run.setup.summary() == "UM7 setup failed: the UM7 refused the CREG_COM_RATES1..7 write (unknown address)");
    CHECK(run.setup.firmware() == "U71C");
  }
  SUBCASE("a UM7 at another baud never answers: five tries, then the reason with the port's rate") {
    VirtualUm7Params slow;
    slow.baud = 57600;
    SetupRun run({}, slow);
    run.run();
    CHECK(run.setup.state() == um7::Configurator::State::kFailed);
    CHECK(run.setup.summary() ==
          "UM7 setup failed: no reply to GET_FW_REVISION after 5 tries of 100 ms: is a UM7 connected, at 115200 baud?");
    CHECK(run.setup.resends() == 4);
  }
  SUBCASE("bad parameters are named") {
    um7::ConfigParams bad;
    bad.baud = 100000;
    CHECK_THROWS_WITH_AS(um7::Configurator(bad, 115200), doctest::Contains("um7::ConfigParams.baud = 100000"), std::invalid_argument);
    bad = {};
    bad.rate_hz = 0;
    CHECK_THROWS_AS(um7::Configurator(bad, 115200), std::invalid_argument);
  }
}
