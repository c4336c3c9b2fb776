#pragma once
// Helpers shared by the tests: rotation comparison by angle, and the location of the data
// kept outside the repository.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "armtracker/math/so3.hpp"

namespace armtracker::test {

inline double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return so3::angleBetween(a, b) * 180.0 / 3.14159265358979323846;
}

// ../shared/data/broad beside the checkout, or empty if it is absent (a bare clone).
inline std::filesystem::path broadDir() {
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_SHARED_DIR) / "data" / "broad";
  return std::filesystem::exists(dir / "README.md") ? dir : std::filesystem::path{};
}

}  // namespace armtracker::test
