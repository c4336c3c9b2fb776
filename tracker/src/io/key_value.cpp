#include "armtracker/io/key_value.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace armtracker::io {

namespace {
std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}
}  // namespace

void forEachKeyValue(std::string_view text, std::string_view display_name,
                     const std::function<std::string(const KeyValueLine&)>& assign) {
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto fail = [&](const std::string& what) {
      std::ostringstream message;
      message << display_name << ":" << line_number << ": " << what;
      throw std::runtime_error(message.str());
    };
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected 'name = value', got '" + std::string(line) + "'");
    const std::string problem = assign({trim(line.substr(0, eq)), trim(line.substr(eq + 1)), line_number});
    if (!problem.empty()) fail(problem);
  }
}

bool parseNumber(std::string_view text, double& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && ptr == text.data() + text.size() && std::isfinite(value);
}

}  // namespace armtracker::io
