// libFuzzer target: the JSON calibration profiles and filter presets (engine/ui config_store).
// The first byte chooses the reader, the rest is the file's text. Invariants: no crash or
// sanitizer report; bad input throws ConfigError naming the file, nothing else (no
// nlohmann exception escapes); what is accepted writes back to text that reads back to the
// same values (a preset's text is a fixed point; a profile's θ0 passes through degrees and
// radians, so there the fields are compared, not the text).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "armtracker/ui/config_store.hpp"

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

constexpr std::string_view kFile = "fuzz.json";

void profileRoundTrip(const std::string& text) {
  const auto profile = armtracker::ui::profileFromJsonText(text, std::string(kFile));
  const auto again = armtracker::ui::profileFromJsonText(armtracker::ui::profileToJsonText(profile), "again.json");
  check(again.user == profile.user && again.geometry.side == profile.geometry.side);
  check(again.geometry.upper_arm_length_m == profile.geometry.upper_arm_length_m);
  check(again.geometry.forearm_length_m == profile.geometry.forearm_length_m);
  check(again.height_m == profile.height_m && again.gyro_bias_sensor_rad_s == profile.gyro_bias_sensor_rad_s);
  check(again.potentiometer.has_value() == profile.potentiometer.has_value());
  check(again.magnetometer.has_value() == profile.magnetometer.has_value() && again.tpose.has_value() == profile.tpose.has_value());
}

void presetRoundTrip(const std::string& text) {
  const auto preset = armtracker::ui::presetFromJsonText(text, std::string(kFile));
  const std::string written = armtracker::ui::presetToJsonText(preset);
  check(armtracker::ui::presetToJsonText(armtracker::ui::presetFromJsonText(written, "again.json")) == written);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (data[0] % 2 == 0) {
      profileRoundTrip(text);
    } else {
      presetRoundTrip(text);
    }
  } catch (const armtracker::ui::ConfigError& e) {
    check(std::string_view(e.what()).find(kFile) == 0);
  }
  return 0;
}
