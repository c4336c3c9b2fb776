// Fault soak of the live path: the virtual device (a real pty) streams 10 simulated minutes
// of arm motion with 1 % byte corruption, 5 % frame loss and an unplug of 1 s every
// simulated minute, into the threaded pipeline (DeviceSource → LiveArmTracker → publish).
// Asserts: no crash or worker restart; every accepted sample equals, field for field, the
// frame the device sent with that time stamp (none corrupted gets through); tracking again
// within 1 s of simulated time after each replug; resident memory after the last minute
// within 1 MiB of what it was after the first. ARMTRACKER_SOAK_MINUTES (default 10) makes it
// longer; ARMTRACKER_SOAK_SPEED (default 40: 10 minutes in 15 s of wall time) changes pace;
// ARMTRACKER_SOAK_RSS_MIB (default 1) is the growth allowed (a sanitizer's own shadow memory
// grows with the run: .ci/tsan raises it).
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/device/raw_scaling.hpp"
#include "armtracker/device/virtual_device.hpp"
#include "armtracker/sim/device_stream.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "reliability/memory.hpp"

using namespace armtracker;
using namespace armtracker::device;
using armtracker::sim::linkSampleFromSim;
using namespace std::chrono_literals;

namespace {

double envOr(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atof(text) : fallback;
}

struct Accepted {
  double t_s = 0.0;
  ImuSample imu;
  double pot_counts = -1.0;
  pipeline::TrackingStatus status = pipeline::TrackingStatus::kNoData;
};

bool sameReading(const ImuSample& a, const ImuSample& b) {
  return a.gyro_sensor_rad_s == b.gyro_sensor_rad_s && a.accel_sensor_mps2 == b.accel_sensor_mps2 &&
         a.mag_sensor_ut == b.mag_sensor_ut;
}

}  // namespace

TEST_CASE("fault soak: 10 simulated minutes, 1% corruption, 5% loss, an unplug a minute: no bad sample, quick recovery, flat memory") {
  const double minutes = envOr("ARMTRACKER_SOAK_MINUTES", 10.0);
  const double speed = envOr("ARMTRACKER_SOAK_SPEED", 40.0);
  const double rss_bound_mib = envOr("ARMTRACKER_SOAK_RSS_MIB", 1.0);
  REQUIRE(minutes >= 2.0);
  constexpr double kUnplugFor_s = 1.0;
  const double seconds = minutes * 60.0 + 5.0;  // the last unplug's replug and recovery included

  sim::MotionSpec spec;
  spec.motion = sim::Motion::kGivingDirections;
  spec.duration_s = seconds;
  spec.seed = 11;
  const sim::SensorModelParams sensors{};
  const std::vector<sim::SimSample> samples = sim::simulate(sim::ArmTrajectory(spec), sensors, ArmGeometry{}, seconds, spec.seed);
  const RawScalingParams scaling{};
  // What the device sends, indexed by sample number (stamps are k · 10 ms: unique, no wrap).
  std::vector<atl_sample_t> sent(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    sent[k] = linkSampleFromSim(samples[k], static_cast<std::uint16_t>(k),
                                static_cast<std::uint32_t>(std::llround(samples[k].t_s * 1e6)), scaling);
  }

  LinkFaults faults;
  faults.byte_corruption_rate = 0.01;
  faults.frame_loss_rate = 0.05;
  faults.seed = 5;
  VirtualDevice device({}, faults);

  std::vector<Accepted> accepted(samples.size());  // preallocated: the test's own memory stays flat
  std::atomic<std::size_t> accepted_count{0};
  pipeline::PipelineParams params;
  params.on_state = [&](const pipeline::ArmState& state, const pipeline::RawSample& raw) {
    const std::size_t i = accepted_count.load(std::memory_order_relaxed);
    if (i >= accepted.size()) return;
    accepted[i] = {raw.imu.t_s, raw.imu, raw.pot_counts.value_or(-1.0), state.status};
    accepted_count.store(i + 1, std::memory_order_relaxed);
  };
  pipeline::DeviceSourceParams source_params;
  source_params.path = device.linkPath();
  source_params.reconnect_interval = 2ms;  // 80 ms of simulated time at speed 40
  pipeline::Pipeline pipe(params, [&] { return std::make_unique<pipeline::DeviceSource>(source_params); });
  pipe.start();
  for (int i = 0; i < 500 && !pipe.stats().link.connected; ++i) std::this_thread::sleep_for(2ms);
  REQUIRE(pipe.stats().link.connected);

  std::vector<double> replug_times_s;
  std::size_t rss_after_first_minute = 0, rss_after_last_minute = 0;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  double next_unplug_s = 60.0;
  double replug_at_s = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t_s = samples[k].t_s;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s / speed)));
    if (t_s >= next_unplug_s) {
      if (next_unplug_s == 120.0) rss_after_first_minute = test::residentBytes();  // one full cycle done
      device.unplug();
      replug_at_s = t_s + kUnplugFor_s;
      next_unplug_s += 60.0;
    }
    if (t_s >= replug_at_s) {
      device.replug();
      replug_times_s.push_back(t_s);
      replug_at_s = std::numeric_limits<double>::infinity();
    }
    if (device.plugged()) device.sendFrame(sent[k]);
  }
  std::this_thread::sleep_for(50ms);  // the last frames through the pty
  rss_after_last_minute = test::residentBytes();
  pipe.stop();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const pipeline::PipelineStats st = pipe.stats();
  const VirtualDeviceStats& dev = device.stats();
  const std::size_t n = accepted_count.load();

  std::size_t corrupted_accepted = 0, unknown_stamp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const long long stamp_us = std::llround(accepted[i].t_s * 1e6);
    if (stamp_us % 10000 != 0 || stamp_us / 10000 >= static_cast<long long>(sent.size())) {
      ++unknown_stamp;
      continue;
    }
    const atl_sample_t& s = sent[static_cast<std::size_t>(stamp_us / 10000)];
    const ImuSample expected = imuFromRaw(s, accepted[i].t_s, scaling);
    if (!sameReading(expected, accepted[i].imu) || accepted[i].pot_counts != static_cast<double>(s.pot_adc_lsb)) {
      ++corrupted_accepted;
    }
  }
  // Recovery: the first state at or after each replug, and the first tracking one.
  double worst_recovery_s = 0.0;
  std::size_t recoveries = 0;
  for (const double replug_s : replug_times_s) {
    for (std::size_t i = 0; i < n; ++i) {
      if (accepted[i].t_s < replug_s || accepted[i].status != pipeline::TrackingStatus::kTracking) continue;
      worst_recovery_s = std::max(worst_recovery_s, accepted[i].t_s - replug_s);
      ++recoveries;
      break;
    }
  }
  const double rss_growth_mib =
      (static_cast<double>(rss_after_last_minute) - static_cast<double>(rss_after_first_minute)) / (1024.0 * 1024.0);
  MESSAGE("soak: " << seconds << " s simulated in " << wall_s << " s wall (speed " << speed << "); frames generated "
                   << samples.size() << ", sent " << dev.frames_sent << ", lost by fault " << dev.frames_lost
                   << ", unsent (unplugged) " << dev.frames_unsent << ", bytes corrupted " << dev.bytes_corrupted
                   << ", unplugs " << dev.unplugs);
  MESSAGE("soak: samples accepted " << n << ", corrupted accepted " << corrupted_accepted << ", unknown stamps "
                                    << unknown_stamp << "; link rejected: CRC " << st.link.crc_failures << ", framing "
                                    << st.link.framing_errors << ", implausible " << st.link.implausible << ", gaps "
                                    << st.link.lost_frames << "; reconnects " << st.link.reconnects << ", recoveries "
                                    << recoveries << ", worst " << worst_recovery_s << " s; filter rejected readings "
                                    << st.rejected_readings << ", filter resets " << st.filter_resets);
  MESSAGE("soak: RSS after minute 2 " << rss_after_first_minute / 1024 << " KiB, at the end " << rss_after_last_minute / 1024
                                      << " KiB (growth " << rss_growth_mib << " MiB), peak "
                                      << test::peakResidentBytes() / 1024 << " KiB");

  const std::size_t unplugs = static_cast<std::size_t>(std::floor(seconds / 60.0));
  CHECK(dev.unplugs == unplugs);
  CHECK(replug_times_s.size() == unplugs);
  CHECK(st.worker_restarts == 0);
  CHECK(st.link.reconnects == unplugs);
  CHECK(unknown_stamp == 0);
  CHECK(corrupted_accepted == 0);
  CHECK(dev.bytes_corrupted > 0);
  CHECK(st.link.crc_failures > 0);
  CHECK(recoveries == unplugs);
  CHECK(worst_recovery_s <= 1.0);
  // 34-byte frames: ~29 % hit by corruption, 5 % lost, 1/60 unplugged: ~2/3 arrive intact.
  CHECK(n > samples.size() / 2);
  CHECK(st.filter_resets == 0);
  // The pipeline's buffers are all fixed-size once running (history ring, decoder, pty buffer);
  // 1 MiB allows for the allocator's bookkeeping, not for per-sample growth (60000 samples).
  CHECK(rss_growth_mib < rss_bound_mib);
  CHECK(wall_s < seconds / speed + 30.0);
}
