// armtracker track / evaluate: whole-arm tracking from recordings, and its accuracy against a
// recording's truth.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <string>
#include <vector>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/arm_track_csv.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "arm_error_table.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "device_options.hpp"
#include "filter_options.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

// track --device: the live pipeline (the same LiveArmTracker as the viewer) for `seconds` of
// wall time; every state past the T-pose window goes to the CSV, the link statistics to stderr.
int trackDevice(const Args& args, const ArmTrackingParams& tracking) {
  const std::string device = args.required("--device");
  const std::string out = args.required("--out");
  const double seconds = args.number("--seconds", 10.0);
  if (!(seconds > 0.0 && seconds <= 86400.0)) throw UsageError("--seconds: expected (0, 86400]");
  pipeline::PipelineParams params;
  params.tracking = tracking;
  ArmTrack track;  // filled on the worker thread, read after stop() has joined it
  params.on_state = [&track](const pipeline::ArmState& s, const pipeline::RawSample&) {
    if (s.status != pipeline::TrackingStatus::kTracking) return;
    track.t_s.push_back(s.t_s);
    track.q_G_from_upperarm.push_back(s.q_G_from_upperarm);
    track.elbow_rad.push_back(s.elbow_rad);
    track.elbow_G_m.push_back(s.elbow_G_m);
    track.wrist_G_m.push_back(s.wrist_G_m);
  };
  pipeline::DeviceSourceParams source = deviceSourceFromArgs(args, device);
  source.require_at_open = true;
  pipeline::Pipeline live(params, [&source] { return std::make_unique<pipeline::DeviceSource>(source); });
  live.start();
  const auto begin = std::chrono::steady_clock::now();
  const auto end = begin + std::chrono::duration<double>(seconds);
  auto next_log = begin + std::chrono::seconds(5);
  std::uint64_t filter_resets = 0;
  std::string um7_state, um7_health = "ok";
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const pipeline::PipelineStats now = live.stats();  // one copy per check, not one per line
    if (now.status == pipeline::TrackingStatus::kFailed) break;
    // A UM7's setup and health, once per change: its firmware and what it now broadcasts (or
    // why not), and any flag its health packets raise or clear.
    if (const std::optional<device::Um7Status>& um7 = now.link.um7) {
      if (um7->state != um7_state) {
        um7_state = um7->state;
        if (um7_state != "configuring") std::fprintf(stderr, "%s: UM7 %s: %s\n", device.c_str(), um7_state.c_str(), um7->setup.c_str());
      }
      if (um7->health && um7->health->describe() != um7_health) {
        um7_health = um7->health->describe();
        std::fprintf(stderr, "%s: UM7 health: %s\n", device.c_str(), um7_health.c_str());
      }
    }
    if (now.filter_resets > filter_resets) {
      filter_resets = now.filter_resets;
      std::fprintf(stderr, "%s: the filter diverged (NIS far beyond its bound) and re-initialised from acc+mag (%llu so far)\n",
                   device.c_str(), static_cast<unsigned long long>(filter_resets));
    }
    if (std::chrono::steady_clock::now() >= next_log) {
      next_log += std::chrono::seconds(5);
      std::fprintf(stderr, "%s: %s, %llu samples, %.1f Hz, lost %llu, CRC failures %llu, reconnects %llu\n",
                   device.c_str(), pipeline::trackingStatusName(now.status), static_cast<unsigned long long>(now.samples),
                   now.sample_rate_hz, static_cast<unsigned long long>(now.link.lost_frames),
                   static_cast<unsigned long long>(now.link.crc_failures),
                   static_cast<unsigned long long>(now.link.reconnects));
    }
  }
  live.stop();
  const pipeline::PipelineStats st = live.stats();
  std::fprintf(stderr,
               "%s: %llu samples (%zu tracked), %.1f Hz tracker time, lost %llu, CRC failures %llu, framing errors %llu, "
               "implausible %llu, resyncs %llu, disconnects %llu, reconnects %llu, latency arrival->published p50 "
               "%.1f us p99 %.1f us\n",
               device.c_str(), static_cast<unsigned long long>(st.samples), track.t_s.size(),
               track.t_s.size() > 1 ? static_cast<double>(track.t_s.size() - 1) / (track.t_s.back() - track.t_s.front()) : 0.0,
               static_cast<unsigned long long>(st.link.lost_frames), static_cast<unsigned long long>(st.link.crc_failures),
               static_cast<unsigned long long>(st.link.framing_errors), static_cast<unsigned long long>(st.link.implausible),
               static_cast<unsigned long long>(st.link.resyncs), static_cast<unsigned long long>(st.link.disconnects),
               static_cast<unsigned long long>(st.link.reconnects), st.latency_p50_us, st.latency_p99_us);
  if (!st.last_error.empty()) std::fprintf(stderr, "%s: %s\n", device.c_str(), st.last_error.c_str());
  if (st.link.um7) std::fprintf(stderr, "%s: %s\n", device.c_str(), um7Summary(*st.link.um7).c_str());
  if (track.t_s.empty()) {
    std::fprintf(stderr, "%s: no sample was tracked in %.1f s (is the tracker sending? the first %.1f s are the T-pose)\n",
                 device.c_str(), seconds, tracking.tpose_alignment_s);
    return 1;
  }
  io::writeArmTrackCsv(out, track);
  std::fprintf(stderr, "%s: %zu samples tracked -> %s\n", device.c_str(), track.t_s.size(), out.c_str());
  return 0;
}

}  // namespace

int runTrack(const std::vector<std::string>& words) {
  std::vector<std::string> options = kTrackingOptions;
  options.insert(options.end(), {"--in", "--out", "--device", "--seconds", kYawResetOption});
  options.insert(options.end(), kDeviceOptions.begin(), kDeviceOptions.end());
  const Args args(words, options, {});
  if (args.helpRequested()) {
    printUsage("track", SharedOptions::kTracking);
    std::printf("with --in:\n%sdevice options (with --device):\n%s", kYawResetHelp, kDeviceOptionsHelp);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const ArmTrackingParams params = trackingParamsFromArgs(args);
  if (args.has("--device")) {
    if (args.has("--in")) throw UsageError("--in and --device: give one input");
    if (args.has(kYawResetOption)) throw UsageError(kYawResetOption + " goes with --in (a recording's time)");
    return trackDevice(args, params);
  }
  for (const std::string& option : kDeviceOptions) {
    if (args.has(option)) throw UsageError(option + " goes with --device");
  }
  if (args.has("--seconds")) throw UsageError("--seconds goes with --device");
  const std::string in = args.required("--in");
  const std::string out = args.required("--out");
  io::ArmRecording recording = io::readArmRecording(in);
  if (recording.elbow_rad.empty() && recording.pot_raw.empty()) {
    throw UsageError(in + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  addYawResetsFromArgs(args, recording, in);
  const ArmTrack track = trackRecordingFile(recording, params, in);
  io::writeArmTrackCsv(out, track);
  std::fprintf(stderr, "%s: %zu samples tracked -> %s\n%s: %s\n", in.c_str(), recording.samples.size(), out.c_str(),
               in.c_str(), leverArmSummary(track).c_str());
  if (const std::string resets = yawResetSummary(track); !resets.empty()) std::fprintf(stderr, "%s: %s\n", in.c_str(), resets.c_str());
  return 0;
}

int runEvaluate(const std::vector<std::string>& words) {
  std::vector<std::string> options = kTrackingOptions;
  options.push_back(kYawResetOption);
  const Args args(words, options, {});
  if (args.helpRequested()) {
    printUsage("evaluate", SharedOptions::kTracking);
    std::printf("%s", kYawResetHelp);
    return 0;
  }
  if (args.positional().size() != 1) throw UsageError("evaluate needs one recording");
  const ArmTrackingParams params = trackingParamsFromArgs(args);
  const std::string in = args.positional()[0];
  io::ArmRecording recording = io::readArmRecording(in);
  if (recording.truth.empty()) throw UsageError(in + ": no truth columns (true_q_w.., true_elbow_x.., ...)");
  addYawResetsFromArgs(args, recording, in);
  const ArmTrack track = trackRecordingFile(recording, params, in);
  const ArmErrors e = armErrors(track, recording);
  std::printf("%s\n", leverArmSummary(track).c_str());
  printArmErrorHeader("RMSE");
  printArmErrors(in.c_str(), e);
  std::printf("%-34s %8.2f %8.2f\n", "paper (Xsens MVN, Section IV)", 4.0, 10.0);
  return 0;
}

}  // namespace armtracker::cli
