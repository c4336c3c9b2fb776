#pragma once
// The simulator's parameter checks, one message for every field:
//   "MotionSpec.tpose_s = -1 s, expected a finite value in [0, 1000] s"
// with numbers in their shortest exact form (std::to_chars), so the message shows the value
// as it was given.
#include <string>
#include <string_view>

namespace armtracker::sim {

std::string shortestNumber(double value);
// Throws std::invalid_argument unless value is finite and lo ≤ value ≤ hi (0 < value ≤ hi
// with open_low).
void requireFiniteIn(std::string_view owner, std::string_view field, double value, double lo, double hi,
                     std::string_view unit, bool open_low = false);

}  // namespace armtracker::sim
