#include "tracking_options.hpp"

#include <stdexcept>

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


}  // namespace armtracker::cli
