#include "arm_error_table.hpp"

#include <cstdio>

namespace armtracker::cli {

void printArmErrorHeader(const char* label) {
  std::printf("%-34s %8s %8s %10s %10s %6s %8s\n", label, "elbow cm", "wrist cm", "upper deg", "angle deg", "NEES",
              "hdg 2sd%");
}

void printArmErrors(const char* label, const ArmErrors& e, const eval::AttitudeConsistency& consistency) {
  std::printf("%-34s %8.2f %8.2f %10.2f %10.2f", label, e.elbow_rmse_m * 100.0, e.wrist_rmse_m * 100.0,
              e.orientation_rmse_deg, e.elbow_angle_rmse_deg);
  if (consistency.samples == 0) {
    std::printf(" %6s %8s\n", "-", "-");
  } else {
    std::printf(" %6.2f %8.1f\n", consistency.nees_mean, consistency.heading_within_2sigma * 100.0);
  }
}

}  // namespace armtracker::cli
