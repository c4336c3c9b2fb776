#include "arm_error_table.hpp"

#include <cstdio>

namespace armtracker::cli {

void printArmErrorHeader(const char* label) {
  std::printf("%-34s %8s %8s %10s %10s\n", label, "elbow cm", "wrist cm", "upper deg", "angle deg");
}

void printArmErrors(const char* label, const ArmErrors& e) {
  std::printf("%-34s %8.2f %8.2f %10.2f %10.2f\n", label, e.elbow_rmse_m * 100.0, e.wrist_rmse_m * 100.0,
              e.orientation_rmse_deg, e.elbow_angle_rmse_deg);
}

}  // namespace armtracker::cli
