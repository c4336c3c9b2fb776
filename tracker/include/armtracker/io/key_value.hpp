#pragma once
// `name = value` parameter files: one assignment per line, '#' comments and blank lines
// allowed. The reader hands each assignment to a callback; errors are "FILE:LINE: what".
#include <functional>
#include <string>
#include <string_view>

namespace armtracker::io {

struct KeyValueLine {
  std::string_view key;    // trimmed
  std::string_view value;  // trimmed, comment removed
  std::size_t line = 0;    // 1-based
};

// Calls `assign` for every assignment. `assign` returns an empty string when the line is
// used, else the problem ("unknown parameter 'x'"), which becomes "DISPLAY:LINE: problem" in
// the std::runtime_error thrown.
void forEachKeyValue(std::string_view text, std::string_view display_name,
                     const std::function<std::string(const KeyValueLine&)>& assign);

// A finite number that is the whole value, or empty.
bool parseNumber(std::string_view text, double& value);

}  // namespace armtracker::io
