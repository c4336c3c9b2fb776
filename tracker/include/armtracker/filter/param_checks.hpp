#pragma once
// Range checks for parameter structs: one message format for every field.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace armtracker {

// Throws std::invalid_argument "NAME = VALUE, expected DESCRIPTION" unless lo ≤ value ≤ hi
// (or lo < value when open_low) and value is finite.
inline void requireInRange(std::string_view name, double value, double lo, double hi, bool open_low = false) {
  const bool ok = std::isfinite(value) && (open_low ? value > lo : value >= lo) && value <= hi;
  if (ok) return;
  std::ostringstream message;
  message << name << " = " << value << ", expected a value in " << (open_low ? "(" : "[") << lo << ", " << hi << "]";
  throw std::invalid_argument(message.str());
}

inline void requirePositive(std::string_view name, double value) {
  requireInRange(name, value, 0.0, 1e300, true);
}

}  // namespace armtracker
