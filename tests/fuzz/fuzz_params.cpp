// libFuzzer target: the `name = value` parameter files — the key_value reader itself, the
// filter params (`section.field = value`, then validated as a whole) and the sensor-model
// params. Invariants: no crash or sanitizer report; bad input throws std::runtime_error or
// std::invalid_argument (both with a message), nothing else; every assignment handed out is
// trimmed and on a line that exists.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/io/filter_params_io.hpp"
#include "armtracker/io/key_value.hpp"
#include "armtracker/io/sensor_params_io.hpp"

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (const char c : text) lines += c == '\n' ? 1 : 0;
  try {
    armtracker::io::forEachKeyValue(text, "fuzz.txt", [&](const armtracker::io::KeyValueLine& kv) -> std::string {
      check(kv.line >= 1 && kv.line <= lines);
      check(kv.key.empty() || (!isBlank(kv.key.front()) && !isBlank(kv.key.back())));
      check(kv.value.empty() || (!isBlank(kv.value.front()) && !isBlank(kv.value.back())));
      double value = 0.0;
      if (armtracker::io::parseNumber(kv.value, value)) check(value - value == 0.0);  // finite
      return {};
    });
  } catch (const std::runtime_error& e) {
    check(std::string_view(e.what()).find("fuzz.txt:") == 0);
  }
  try {
    armtracker::FilterConfig config;
    armtracker::io::parseFilterParams(text, "filters.txt", config);
    for (const std::string& name : armtracker::filterNames()) (void)armtracker::makeFilter(name, config);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  try {
    armtracker::sim::SensorModelParams params;
    armtracker::io::parseSensorParams(text, "sensors.txt", params);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
