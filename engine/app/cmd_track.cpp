// armtracker track / evaluate: whole-arm tracking from recordings, and its accuracy against a
// recording's truth.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/arm_track_csv.hpp"
#include "armtracker/pipeline/device_source.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"
#include "arm_error_table.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "device_options.hpp"
#include "option_checks.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

struct TrackArgs {
  std::optional<std::string> in;
  std::optional<std::string> device;
  std::string out;
  std::optional<double> seconds;
  std::vector<std::string> yaw_resets_s;
  bool with_std = false;
  TrackingArgs tracking;
  DeviceArgs device_options;
};

io::ArmTrackCsvColumns trackColumns(const TrackArgs& args) { return {.attitude_std = args.with_std}; }

// track --device: the live pipeline (the same LiveArmTracker as the viewer) for `seconds` of
// wall time; every state past the T-pose window goes to the CSV, the link statistics to stderr.
int trackDevice(const TrackArgs& args, const ArmTrackingParams& tracking) {
  const std::string& device = *args.device;
  const std::string& out = args.out;
  const double seconds = args.seconds.value_or(10.0);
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
    // The state carries the two stds only: a covariance level in G with just those.
    AttitudeUncertainty u;
    u.covariance_G_rad2.diagonal() << s.tilt_std_rad * s.tilt_std_rad, s.tilt_std_rad * s.tilt_std_rad,
        s.heading_std_rad * s.heading_std_rad;
    track.attitude_uncertainty.push_back(std::isnan(s.heading_std_rad) ? std::nullopt : std::optional(u));
  };
  pipeline::DeviceSourceParams source = deviceSource(args.device_options, device);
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
  io::writeArmTrackCsv(out, track, trackColumns(args));
  std::fprintf(stderr, "%s: %zu samples tracked -> %s\n", device.c_str(), track.t_s.size(), out.c_str());
  return 0;
}

int runTrack(const TrackArgs& args) {
  const ArmTrackingParams params = trackingParams(args.tracking);
  if (args.with_std && !filterKeepsCovariance(params.filter_name)) {
    throw UsageError("--with-std: filter '" + params.filter_name +
                     "' keeps no covariance, so there is no std to write (expected --filter robust or paper)");
  }
  if (args.device) {
    if (args.in) throw UsageError("--in and --device: give one input");
    if (!args.yaw_resets_s.empty()) throw UsageError("--yaw-reset-at goes with --in (a recording's time)");
    return trackDevice(args, params);
  }
  if (const auto option = args.device_options.firstGiven()) throw UsageError(*option + " goes with --device");
  if (args.seconds) throw UsageError("--seconds goes with --device");
  if (!args.in) throw UsageError("give --in REC.csv or --device PATH");
  const std::string& in = *args.in;
  ArmRecording recording = io::readArmRecording(in);
  if (recording.elbow_rad.empty() && recording.pot_raw.empty()) {
    throw UsageError(in + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  addYawResets(args.yaw_resets_s, recording, in);
  const ArmTrack track = trackRecordingFile(recording, params, in);
  io::writeArmTrackCsv(args.out, track, trackColumns(args));
  std::fprintf(stderr, "%s: %zu samples tracked -> %s\n%s: %s\n", in.c_str(), recording.samples.size(), args.out.c_str(),
               in.c_str(), leverArmSummary(track).c_str());
  if (const std::string resets = yawResetSummary(track); !resets.empty()) std::fprintf(stderr, "%s: %s\n", in.c_str(), resets.c_str());
  return 0;
}

struct EvaluateArgs {
  std::string in;
  std::vector<std::string> yaw_resets_s;
  TrackingArgs tracking;
};

int runEvaluate(const EvaluateArgs& args) {
  const ArmTrackingParams params = trackingParams(args.tracking);
  const std::string& in = args.in;
  ArmRecording recording = io::readArmRecording(in);
  if (recording.truth.empty()) throw UsageError(in + ": no truth columns (true_q_w.., true_elbow_x.., ...)");
  addYawResets(args.yaw_resets_s, recording, in);
  const ArmTrack track = trackRecordingFile(recording, params, in);
  const ArmErrors e = armErrors(track, recording);
  std::printf("%s\n", leverArmSummary(track).c_str());
  printArmErrorHeader("RMSE");
  printArmErrors(in.c_str(), e, eval::attitudeConsistency(track, recording));
  std::printf("%-34s %8.2f %8.2f\n", "paper (Xsens MVN, Section IV)", 4.0, 10.0);
  return 0;
}

}  // namespace

void addTrack(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* command = app.add_subcommand("track", "track the whole arm (filter + elbow angle + eqs. 5-8) over a recording");
  command->footer(
      "Writes t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z: metres,\n"
      "shoulder at the origin, in the paper's frame G (--init tpose: the arm's frame in the initial\n"
      "still T-pose; its first 2 s calibrate the IMU's tilt on the arm, and with --lever-arm on the\n"
      "accelerometer's lever arm over the whole recording its turn about the vertical, as far as the\n"
      "motion shows it) or ENU (--init accmag). The elbow angle is elbow_deg when the recording has\n"
      "it, else pot_raw with the potentiometer calibration. The recording's yaw resets ('# yaw_reset\n"
      "t_s=T' lines, as the viewer records its Yaw reset) and each --yaw-reset-at T turn G about the\n"
      "vertical from that sample on, so the upper arm's heading there is the T-pose's (0).\n"
      "--with-std adds heading_std_deg,tilt_std_deg: the 1 sigma of the upper arm's attitude error\n"
      "about G's vertical (G's own uncertainty from the T-pose included) and per horizontal axis, nan\n"
      "before G is fixed; the robust and paper filters keep the covariance they come from.\n"
      "With --device it tracks live from a serial port (the tracker's dongle, or virtual-device)\n"
      "without a window, writes the samples after the T-pose window, and prints the link statistics\n"
      "(rate, lost frames, CRC failures, resyncs, reconnects, latency) on stderr, every 5 s and at the\n"
      "end. --protocol um7 reads a UM7 connected directly (no elbow angle): at every open it reads the\n"
      "UM7's firmware revision and baud and sets its broadcast rates (each request acknowledged, resent\n"
      "up to 5 times), then takes samples from whatever form the UM7 sends its sensor registers in;\n"
      "the setup's result and the UM7's health are logged.");
  command->add_option("--in", args->in, "the recording tracked")->type_name("REC.csv");
  command->add_option("--device", args->device, "instead of --in: a tracker live on this serial port")->type_name("PATH");
  command->add_option("--out", args->out, "the tracked arm written")->type_name("ARM.csv")->required();
  command->add_flag("--with-std", args->with_std,
                    "add the columns heading_std_deg,tilt_std_deg (1 sigma of the attitude error, deg)");
  addTrackingOptions(*command, args->tracking);
  addYawResetOption(*command, args->yaw_resets_s);
  const std::string device_group = "Device options (with --device)";
  addNumber(*command, "--seconds", args->seconds, "S", "how long to track (default 10)")->group(device_group);
  addDeviceOptions(*command, args->device_options, device_group);
  commands.push_back({command, [args] { return runTrack(*args); }});

  auto evaluate_args = std::make_shared<EvaluateArgs>();
  CLI::App* evaluate = app.add_subcommand("evaluate", "track a recording that has truth and print the arm's errors");
  evaluate->footer(
      "Prints elbow and wrist position RMSE (cm), upper-arm orientation RMSE (deg) and elbow angle\n"
      "RMSE (deg) against the recording's truth, beside the paper's 4 cm / 10 cm.");
  evaluate->add_option("recording", evaluate_args->in, "a recording with truth (simulate writes one)")
      ->type_name("REC.csv")
      ->required();
  addTrackingOptions(*evaluate, evaluate_args->tracking);
  addYawResetOption(*evaluate, evaluate_args->yaw_resets_s);
  commands.push_back({evaluate, [evaluate_args] { return runEvaluate(*evaluate_args); }});
}

}  // namespace armtracker::cli
