#include "tracking_options.hpp"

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

ArmTrack trackRecordingFile(const io::ArmRecording& recording, const ArmTrackingParams& params, const std::string& path) {
  try {
    return trackRecording(recording, params);
  } catch (const NoTPoseError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace armtracker::cli
