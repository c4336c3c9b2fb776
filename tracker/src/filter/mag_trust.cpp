#include "armtracker/filter/mag_trust.hpp"

namespace armtracker {

std::string_view magTrustText(MagTrust trust) {
  switch (trust) {
    case MagTrust::kNotReported: return "not reported";
    case MagTrust::kUsed: return "in use";
    case MagTrust::kNoReading: return "no valid reading";
    case MagTrust::kNormOff: return "field strength off";
    case MagTrust::kDipOff: return "field dip off";
    case MagTrust::kTurning: return "field turning against the gyro";
    case MagTrust::kSettling: return "settling after a disturbance";
    case MagTrust::kGated: return "heading jump rejected";
  }
  return "unknown";
}

}  // namespace armtracker
