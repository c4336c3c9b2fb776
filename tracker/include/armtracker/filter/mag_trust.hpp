#pragma once
// Why the magnetometer did or did not correct the heading on a sample: what the viewer shows on
// the heading and the device panel spells out. One value per sample, from the filter that
// reports it (the robust UKF); the others report kNotReported.
#include <cstdint>
#include <string_view>

namespace armtracker {

enum class MagTrust : std::uint8_t {
  kNotReported,  // the filter does not say (paper UKF, Madgwick) or has not started
  kUsed,         // the heading update ran
  kNoReading,    // no valid magnetometer reading this sample (rejected as bad input)
  kNormOff,      // the field's strength departs from the reference
  kDipOff,       // the field's dip departs from the reference
  kTurning,      // the field turns in the sensor frame differently from what the gyro says
  kSettling,     // disturbed a moment ago: waiting until the field has stayed clean
  kGated,        // the heading innovation is too large to be believed
};

// True when the field is being distrusted (a disturbance), as opposed to used or unknown.
constexpr bool magDistrusted(MagTrust trust) {
  return trust == MagTrust::kNormOff || trust == MagTrust::kDipOff || trust == MagTrust::kTurning ||
         trust == MagTrust::kSettling || trust == MagTrust::kGated;
}

// A short phrase for panels: "in use", "field strength off", "field turning against the gyro", ...
std::string_view magTrustText(MagTrust trust);

}  // namespace armtracker
