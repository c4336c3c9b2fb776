#include "armtracker/sim/range_check.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace armtracker::sim {

std::string shortestNumber(double value) {
  char text[32];
  const std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
  return std::string(text, written.ptr);
}

void requireFiniteIn(std::string_view owner, std::string_view field, double value, double lo, double hi,
                     std::string_view unit, bool open_low) {
  if (std::isfinite(value) && (open_low ? value > lo : value >= lo) && value <= hi) return;
  // Appended piece by piece: GCC 12's -Wrestrict misfires on literal + std::string chains.
  std::string message(owner);
  for (const std::string_view piece : {std::string_view("."), field, std::string_view(" = ")}) message += piece;
  message += shortestNumber(value);
  message += ' ';
  message += unit;
  message += ", expected a finite value in ";
  message += open_low ? '(' : '[';
  message += shortestNumber(lo);
  message += ", ";
  message += shortestNumber(hi);
  message += "] ";
  message += unit;
  throw std::invalid_argument(message);
}

}  // namespace armtracker::sim
