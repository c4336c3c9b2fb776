#include "tracking_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "cli_args.hpp"
#include "filter_options.hpp"

namespace armtracker::cli {

const std::vector<std::string> kTrackingOptions = {"--upper-arm", "--forearm", "--side", "--init", "--lever-arm", "--filter", "--params"};

ArmTrackingParams trackingParamsFromArgs(const Args& args) {
  ArmTrackingParams p;
  p.geometry.upper_arm_length_m = args.number("--upper-arm", p.geometry.upper_arm_length_m);
  p.geometry.forearm_length_m = args.number("--forearm", p.geometry.forearm_length_m);
  const std::string side = args.value("--side").value_or("right");
  if (side != "right" && side != "left") throw UsageError("--side: '" + side + "', expected right or left");
  p.geometry.side = side == "right" ? ArmSide::kRight : ArmSide::kLeft;
  const std::string init = args.value("--init").value_or("tpose");
  if (init != "tpose" && init != "accmag") throw UsageError("--init: '" + init + "', expected tpose or accmag");
  p.init = init == "tpose" ? InitMode::kTPose : InitMode::kAccMag;
  const std::string lever = args.value("--lever-arm").value_or("on");
  if (lever != "on" && lever != "off") throw UsageError("--lever-arm: '" + lever + "', expected on or off");
  p.lever_arm_alignment = lever == "on";
  p.filter_name = filterNameFromArgs(args);
  p.filters = filterConfigFromArgs(args);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return p;
}

void addYawResetsFromArgs(const Args& args, io::ArmRecording& recording, const std::string& path) {
  for (const std::string& text : args.values(kYawResetOption)) {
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

ArmTrack trackRecordingFile(const io::ArmRecording& recording, const ArmTrackingParams& params, const std::string& path) {
  try {
    return trackRecording(recording, params);
  } catch (const NoTPoseError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace armtracker::cli
