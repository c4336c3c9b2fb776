// The serial code path over real pseudo-terminals: the virtual device feeds SerialPort and
// the DeviceSource; unplugging (closing the pty master) and replugging (a new pty behind the
// same symlink) are survived; the pipeline over a device tracks as the batch code does.
#include <doctest/doctest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>

#include "armtracker/device/link_decoder.hpp"
#include "armtracker/device/serial_port.hpp"
#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"

using namespace armtracker;
using namespace armtracker::device;
using armtracker::sim::streamSimulation;
using armtracker::sim::StreamParams;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

atl_sample_t sampleFor(std::uint32_t k) {
  atl_sample_t s{};
  s.sequence = static_cast<std::uint16_t>(k);
  s.tracker_time_us = 10000u * k;
  s.gyro_raw[0] = static_cast<std::int16_t>(k);
  s.accel_raw[2] = 4096;
  s.mag_raw[1] = 500;
  s.pot_adc_lsb = 300;
  s.flags = ATL_FLAG_POT_VALID;
  return s;
}

// Reads from the port until `count` frames were accepted or `limit` passed.
std::vector<atl_sample_t> readFrames(SerialPort& port, LinkDecoder& decoder, std::size_t count,
                                     std::chrono::milliseconds limit, SerialPort::ReadStatus& last) {
  std::vector<atl_sample_t> frames;
  std::array<std::uint8_t, 512> buffer{};
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (frames.size() < count && std::chrono::steady_clock::now() < deadline) {
    std::size_t n = 0;
    last = port.read(buffer, n, 20ms);
    if (last == SerialPort::ReadStatus::kDisconnected) break;
    for (std::size_t i = 0; i < n; ++i) {
      if (auto f = decoder.push(buffer[i])) frames.push_back(f->sample);
    }
  }
  return frames;
}

// The supervisor opens the port on its own thread: wait for it before streaming, so that no
// frame is written before anyone reads.
void waitConnected(const pipeline::Pipeline& pipe) {
  for (int i = 0; i < 500 && !pipe.stats().link.connected; ++i) std::this_thread::sleep_for(2ms);
  REQUIRE(pipe.stats().link.connected);
}

}  // namespace

TEST_CASE("serial port over a pty: frames arrive, unplug is detected, replug at the same path works") {
  VirtualDevice device;
  CHECK(fs::is_symlink(device.linkPath()));
  CHECK(fs::read_symlink(device.linkPath()) == device.slavePath());
  SerialPort port(device.linkPath(), SerialParams{});
  LinkDecoder decoder;
  for (std::uint32_t k = 0; k < 20; ++k) REQUIRE(device.sendFrame(sampleFor(k)));
  SerialPort::ReadStatus last{};
  const auto frames = readFrames(port, decoder, 19, 2000ms, last);
  REQUIRE(frames.size() == 19);  // the first frame is the anchor
  CHECK(frames.back().sequence == 19);
  CHECK(frames.back().tracker_time_us == 190000u);

  std::size_t n = 0;
  std::array<std::uint8_t, 64> buffer{};
  CHECK(port.read(buffer, n, 30ms) == SerialPort::ReadStatus::kTimeout);
  device.unplug();
  CHECK(port.read(buffer, n, 200ms) == SerialPort::ReadStatus::kDisconnected);
  CHECK_FALSE(fs::exists(device.linkPath()));
  CHECK_THROWS_WITH_AS(SerialPort(device.linkPath(), SerialParams{}), doctest::Contains("No such file"), DeviceError);

  device.replug();
  port = SerialPort(device.linkPath(), SerialParams{});
  decoder.restartFraming();
  for (std::uint32_t k = 50; k < 60; ++k) REQUIRE(device.sendFrame(sampleFor(k)));
  const auto after = readFrames(port, decoder, 10, 2000ms, last);
  // The history goes on across the replug: 20..49 were lost, 50 follows 19 within the window.
  REQUIRE(after.size() == 10);
  CHECK(after.front().sequence == 50);
  CHECK(decoder.stats().lost_frames == 30);
}

TEST_CASE("serial port: errors name the path, bad baud rates are refused, a regular file is no tty") {
  CHECK_THROWS_WITH_AS(SerialPort("/nonexistent/ttyACM9", SerialParams{}),
                       doctest::Contains("/nonexistent/ttyACM9: open failed"), DeviceError);
  VirtualDevice device;
  SerialParams odd;
  odd.baud = 12345;
  CHECK_THROWS_WITH_AS(SerialPort(device.linkPath(), odd), doctest::Contains("baud rate 12345"), DeviceError);
  const fs::path file = fs::temp_directory_path() / ("armtracker-notatty-" + std::to_string(::getpid()));
  std::ofstream(file) << "x";
  CHECK_THROWS_WITH_AS(SerialPort(file, SerialParams{}), doctest::Contains("not a terminal"), DeviceError);
  fs::remove(file);
}

TEST_CASE("listCandidatePorts: by-id first, then ttyACM*, then ttyUSB*") {
  const fs::path dev = fs::temp_directory_path() / ("armtracker-dev-" + std::to_string(::getpid()));
  fs::create_directories(dev / "serial" / "by-id");
  for (const char* name : {"ttyUSB0", "ttyACM1", "ttyACM0", "ttyS0", "null"}) std::ofstream(dev / name);
  std::ofstream(dev / "serial" / "by-id" / "usb-Pololu_Corporation_Wixel_A-if00");
  const std::vector<fs::path> ports = listCandidatePorts(dev);
  REQUIRE(ports.size() == 4);
  CHECK(ports[0].filename() == "usb-Pololu_Corporation_Wixel_A-if00");
  CHECK(ports[1].filename() == "ttyACM0");
  CHECK(ports[2].filename() == "ttyACM1");
  CHECK(ports[3].filename() == "ttyUSB0");
  fs::remove_all(dev);
  CHECK(listCandidatePorts(dev).empty());  // a missing directory is no error
}

TEST_CASE("DeviceSource survives unplug and replug, counts the reconnect and the lost frames") {
  VirtualDevice device;
  pipeline::DeviceSourceParams params;
  params.path = device.linkPath();
  params.reconnect_interval = 20ms;
  pipeline::DeviceSource source(params);
  pipeline::RawSample sample;
  const auto nextSample = [&](std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (source.next(sample, 20ms) == pipeline::SourceResult::kSample) return true;
    }
    return false;
  };
  for (std::uint32_t k = 0; k < 10; ++k) device.sendFrame(sampleFor(k));
  for (int i = 0; i < 9; ++i) REQUIRE(nextSample(1000ms));
  CHECK(sample.imu.t_s == doctest::Approx(0.09));
  CHECK(sample.pot_counts == 300.0);
  CHECK(sample.imu.accel_sensor_mps2.z() == doctest::Approx(9.80665));
  device.unplug();
  CHECK(source.next(sample, 100ms) == pipeline::SourceResult::kTimeout);
  CHECK(source.linkStats().disconnects == 1);
  CHECK_FALSE(source.linkStats().connected);
  device.replug();
  // Frames 10..29 were "sent" while unplugged (lost); 30.. arrive after the reconnect. Send
  // until the source has reopened the port (it retries every 20 ms).
  std::uint32_t k = 30;
  bool got = false;
  for (int attempt = 0; attempt < 100 && !got; ++attempt) {
    device.sendFrame(sampleFor(k++));
    got = source.next(sample, 20ms) == pipeline::SourceResult::kSample;
  }
  REQUIRE(got);
  const pipeline::LinkStats st = source.linkStats();
  CHECK(st.reconnects == 1);
  CHECK(st.connected);
  CHECK(sample.imu.t_s > 0.3 - 1e-9);
  CHECK(st.lost_frames == static_cast<std::uint64_t>(std::llround(sample.imu.t_s * 100.0)) - 10);  // 10 … k−1
}

TEST_CASE("Pipeline over the virtual device: the live states equal batch tracking of the same motion") {
  VirtualDevice device;
  StreamParams stream;
  stream.motion.motion = sim::Motion::kHandToMouth;
  stream.motion.seed = 5;
  stream.seconds = 5.0;
  stream.speed = 10.0;  // 100 Hz → 1000 frames/s over the pty
  // The same samples as a recording, without the first (the link's anchor frame).
  sim::MotionSpec spec = stream.motion;
  spec.duration_s = stream.seconds;
  ArmRecording recording =
      sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), stream.sensors, stream.geometry, stream.seconds, spec.seed));
  recording.samples.erase(recording.samples.begin());
  recording.pot_raw.erase(recording.pot_raw.begin());
  recording.truth.erase(recording.truth.begin());
  // The link carries whole microseconds; the batch run gets the same stamps, so both fix the
  // T-pose reference at the same sample.
  for (ImuSample& imu : recording.samples) imu.t_s = static_cast<double>(std::llround(imu.t_s * 1e6)) * 1e-6;
  // The batch run to match is the live tracker's pass alone, without what hindsight adds.
  ArmTrackingParams causal;
  causal.hindsight = false;
  const ArmTrack batch = trackRecording(recording, causal);

  std::vector<pipeline::ArmState> states;  // written by the worker, read after stop()
  pipeline::PipelineParams params;
  params.on_state = [&](const pipeline::ArmState& s, const pipeline::RawSample&) { states.push_back(s); };
  pipeline::DeviceSourceParams source_params;
  source_params.path = device.linkPath();
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source_params); });
  pipe.start();
  waitConnected(pipe);
  std::atomic<bool> stop{false};
  CHECK(streamSimulation(device, stream, stop) == 501);
  for (int i = 0; i < 100 && pipe.stats().samples < 500; ++i) std::this_thread::sleep_for(10ms);
  pipe.stop();
  const pipeline::PipelineStats st = pipe.stats();
  CHECK(st.link.frames_ok == 500);
  CHECK(st.link.crc_failures == 0);
  CHECK(st.link.lost_frames == 0);
  REQUIRE(states.size() == 500);
  double worst_rad = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    CHECK(states[i].t_s == recording.samples[i].t_s);
    if (states[i].status != pipeline::TrackingStatus::kTracking) continue;
    worst_rad = std::max(worst_rad, so3::angleBetween(states[i].q_G_from_upperarm, batch.q_G_from_upperarm[i]));
    CHECK(states[i].elbow_rad == doctest::Approx(batch.elbow_rad[i]).epsilon(1e-12));
  }
  // Raw counts → SI differs from the simulator's quantisation by rounding only (last bits).
  CHECK(worst_rad < 1e-6);
  CHECK(st.latency_p99_us > 0.0);
  MESSAGE("arrival -> published latency over the pty: p50 " << st.latency_p50_us << " us, p99 " << st.latency_p99_us
                                                            << " us");
}

TEST_CASE("Pipeline over the virtual device with corruption, loss and disconnects: no crash, stats add up") {
  LinkFaults faults;
  faults.byte_corruption_rate = 0.01;
  faults.frame_loss_rate = 0.02;
  faults.seed = 3;
  VirtualDevice device({}, faults);
  StreamParams stream;
  stream.seconds = 6.0;
  stream.speed = 5.0;
  stream.unplug_every_s = 2.0;  // two unplugs of 0.5 s in 6 s
  stream.unplug_for_s = 0.5;
  pipeline::PipelineParams params;
  params.link_lost_after = 40ms;  // 0.5 s of motion at speed 5 is 100 ms of wall time
  pipeline::DeviceSourceParams source_params;
  source_params.path = device.linkPath();
  source_params.reconnect_interval = 10ms;
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source_params); });
  pipe.start();
  waitConnected(pipe);
  std::atomic<bool> stop{false};
  std::atomic<bool> saw_link_lost{false};
  std::thread watcher([&] {
    while (!stop.load()) {
      if (pipe.latest().status == pipeline::TrackingStatus::kLinkLost) saw_link_lost.store(true);
      std::this_thread::sleep_for(2ms);
    }
  });
  streamSimulation(device, stream, stop);
  for (int i = 0; i < 200 && pipe.latest().status != pipeline::TrackingStatus::kLinkLost; ++i) std::this_thread::sleep_for(10ms);
  stop.store(true);
  watcher.join();
  pipe.stop();
  const pipeline::PipelineStats st = pipe.stats();
  MESSAGE("frames sent " << device.stats().frames_sent << ", lost by fault " << device.stats().frames_lost
                         << ", accepted " << st.link.frames_ok << ", CRC " << st.link.crc_failures << ", framing "
                         << st.link.framing_errors << ", lost (gaps) " << st.link.lost_frames << ", reconnects "
                         << st.link.reconnects);
  CHECK(device.stats().unplugs == 2);
  CHECK(st.link.reconnects == 2);
  CHECK(saw_link_lost.load());
  CHECK(st.link.crc_failures > 0);
  // Of 601 frames, 100 fall in the unplugged windows, 2 % are lost and ~29 % corrupted: ~350
  // when the machine keeps pace; a loaded machine stretches the reconnects, so the bounds
  // leave room (the exact accounting of corruption is the 1 % test's job).
  CHECK(st.link.frames_ok > 150);
  CHECK(st.link.lost_frames > 100);
  // After the stream the link is lost (reported within link_lost_after plus scheduling); the
  // last sample's own state was tracking.
  CHECK(pipe.latest().status == pipeline::TrackingStatus::kLinkLost);
  std::vector<pipeline::ArmState> last;
  REQUIRE(pipe.history(last, 1) == 1);
  CHECK(last[0].status == pipeline::TrackingStatus::kTracking);
  CHECK(st.worker_restarts == 0);
}

TEST_CASE("Pipeline over a virtual UM7 (its own protocol over the pty): the orientation equals batch tracking") {
  VirtualDevice device;
  StreamParams stream;
  stream.protocol = WireProtocol::kUm7;
  stream.motion.motion = sim::Motion::kShoulderFlexion;
  stream.motion.seed = 2;
  stream.seconds = 4.0;
  stream.speed = 10.0;
  sim::MotionSpec spec = stream.motion;
  spec.duration_s = stream.seconds;
  ArmRecording recording =
      sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), stream.sensors, stream.geometry, stream.seconds, spec.seed));
  // The UM7's time registers are floats.
  for (ImuSample& imu : recording.samples) imu.t_s = static_cast<double>(static_cast<float>(imu.t_s));
  // The batch run to match is the live tracker's pass alone, without what hindsight adds.
  ArmTrackingParams causal;
  causal.hindsight = false;
  const ArmTrack batch = trackRecording(recording, causal);

  std::vector<pipeline::ArmState> states;
  pipeline::PipelineParams params;
  params.on_state = [&](const pipeline::ArmState& s, const pipeline::RawSample&) { states.push_back(s); };
  pipeline::DeviceSourceParams source_params;
  source_params.path = device.linkPath();
  source_params.protocol = WireProtocol::kUm7;
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source_params); });
  pipe.start();
  waitConnected(pipe);
  std::atomic<bool> stop{false};
  CHECK(streamSimulation(device, stream, stop) == 401);
  for (int i = 0; i < 100 && pipe.stats().samples < 401; ++i) std::this_thread::sleep_for(10ms);
  pipe.stop();
  const pipeline::PipelineStats st = pipe.stats();
  CHECK(st.link.frames_ok == 401);  // no anchor frame: the UM7 has no sequence numbers
  CHECK(st.link.crc_failures == 0);
  REQUIRE(states.size() == 401);
  double worst_rad = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    CHECK(states[i].elbow_rad == 0.0);  // no potentiometer on a bare UM7
    if (states[i].status == pipeline::TrackingStatus::kTracking) {
      worst_rad = std::max(worst_rad, so3::angleBetween(states[i].q_G_from_upperarm, batch.q_G_from_upperarm[i]));
    }
  }
  CHECK(worst_rad < 1e-6);  // raw counts → SI: rounding only
}

TEST_CASE("Pipeline whose device cannot be opened: retried, then kFailed with the path and the reason") {
  pipeline::PipelineParams params;
  params.max_restarts = 2;
  params.restart_delay = 1ms;
  pipeline::DeviceSourceParams source_params;
  source_params.path = "/nonexistent/ttyACM3";
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source_params); });
  pipe.start();
  for (int i = 0; i < 400 && pipe.stats().status != pipeline::TrackingStatus::kFailed; ++i) std::this_thread::sleep_for(5ms);
  const pipeline::PipelineStats st = pipe.stats();
  pipe.stop();
  CHECK(st.status == pipeline::TrackingStatus::kFailed);
  CHECK(st.worker_restarts == 2);
  CHECK(st.last_error == "opening the source: /nonexistent/ttyACM3: open failed: No such file or directory");
}
