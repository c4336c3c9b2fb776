#include "tracking_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/tracking/track_progress.hpp"
#include "cli_errors.hpp"
#include "option_checks.hpp"
#include "progress.hpp"

namespace armtracker::cli {

namespace {

const std::string kYawResetOption = "--yaw-reset-at";

}  // namespace

void addGeometryOptions(CLI::App& command, ArmGeometry& geometry) {
  addNumber(command, "--upper-arm", geometry.upper_arm_length_m, "M", "l_u, shoulder to elbow, m")->capture_default_str();
  addNumber(command, "--forearm", geometry.forearm_length_m, "M", "l_f, elbow to wrist, m")->capture_default_str();
}

void addTrackingOptions(CLI::App& command, TrackingArgs& args, FilterCount filters,
                        const std::vector<std::string>& each_filter_default) {
  addGeometryOptions(command, args.params.geometry);
  command.add_option("--side", args.side, "the arm that carries the IMU")
      ->type_name("right|left")
      ->check(oneOf({"right", "left"}))
      ->capture_default_str();
  command
      .add_option("--init", args.init,
                  "frame G from the still T-pose at the start, or ENU from the first accelerometer +\n"
                  "magnetometer sample")
      ->type_name("tpose|accmag")
      ->check(oneOf({"tpose", "accmag"}))
      ->capture_default_str();
  command
      .add_option("--lever-arm", args.lever_arm,
                  "turn G about the vertical by the accelerometer's lever-arm fit over the recording\n"
                  "(recordings only, live runs are causal; off: the T-pose's tilt alignment alone)")
      ->type_name("on|off")
      ->check(oneOf({"on", "off"}))
      ->capture_default_str();
  addFilterOptions(command, args.filter, filters, each_filter_default);
}

ArmTrackingParams trackingParams(const TrackingArgs& args) {
  ArmTrackingParams p = args.params;
  p.geometry.side = args.side == "right" ? ArmSide::kRight : ArmSide::kLeft;
  p.init = args.init == "tpose" ? InitMode::kTPose : InitMode::kAccMag;
  p.lever_arm_alignment = args.lever_arm == "on";
  p.filter_name = filterName(args.filter);
  p.filters = filterConfig(args.filter);
  asUsage([&] {
    p.validate();
    return 0;
  });
  return p;
}

void addYawResetOption(CLI::App& command, std::vector<std::string>& times_s) {
  command
      .add_option(kYawResetOption, times_s,
                  "a yaw reset at T s on the recording's clock (its t column), repeatable: the arm is in\n"
                  "the T-pose there, so G is turned about the vertical to give the upper arm heading 0\n"
                  "from that sample on, tilt and calibration kept; added to the resets the recording\n"
                  "holds ('# yaw_reset t_s=T' lines, as the viewer records them)")
      ->type_name("T")
      ->allow_extra_args(false);
}

void addYawResets(const std::vector<std::string>& times_s, ArmRecording& recording, const std::string& path) {
  for (const std::string& text : times_s) {
    double t_s = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), t_s);
    const bool number = error == std::errc{} && end == text.data() + text.size() && std::isfinite(t_s);
    const double first_s = recording.samples.empty() ? 0.0 : recording.samples.front().t_s;
    const double last_s = recording.samples.empty() ? 0.0 : recording.samples.back().t_s;
    if (!number || recording.samples.empty() || t_s < first_s || t_s > last_s) {
      char expected[160];
      std::snprintf(expected, sizeof expected, "a time in seconds within %s's samples, %g to %g s", path.c_str(),
                    first_s, last_s);
      throw UsageError(kYawResetOption + ": '" + text + "', expected " + expected);
    }
    recording.yaw_reset_t_s.push_back(t_s);
  }
}

std::string leverArmSummary(const ArmTrack& track) {
  if (!track.lever_arm) return "lever-arm alignment: off";
  const calibration::LeverArmFit& fit = *track.lever_arm;
  char text[256];
  if (!fit.valid) {
    std::snprintf(text, sizeof text, "lever-arm alignment: refused (%s); the T-pose's tilt alignment alone",
                  fit.refusal.c_str());
  } else {
    std::snprintf(text, sizeof text,
                  "lever-arm alignment: G turned %+.2f deg about the vertical (fit %+.2f +- %.2f deg, lever %.3f m, "
                  "%zu samples)",
                  -fit.yaw_applied_rad * kDegPerRad, fit.yaw_fit_rad * kDegPerRad, fit.yaw_std_rad * kDegPerRad,
                  fit.lever_sensor_m.norm(), fit.samples);
  }
  return text;
}

std::string yawResetSummary(const ArmTrack& track) {
  if (track.yaw_reset_indices.empty()) return "";
  std::string line = "yaw reset: G re-aligned at ";
  char text[64];
  for (std::size_t k = 0; k < track.yaw_reset_indices.size(); ++k) {
    std::snprintf(text, sizeof text, "%s%.2f s", k == 0 ? "" : ", ", track.t_s[track.yaw_reset_indices[k]]);
    line += text;
  }
  return line;
}

ArmTrack trackRecordingFile(const ArmRecording& recording, const ArmTrackingParams& params, const std::string& path) {
  try {
    Progress progress(path + ": tracking sample", recording.samples.size());
    return trackRecording(recording, params, [&progress](std::size_t samples_done) { progress.update(samples_done); });
  } catch (const NoTPoseError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace armtracker::cli
