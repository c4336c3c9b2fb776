#pragma once
// Runs an orientation filter over a recording, one causal pass, one output per sample.
#include <Eigen/Geometry>
#include <vector>

#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/io/imu_csv.hpp"

namespace armtracker::cli {

struct FilterRun {
  std::vector<Eigen::Quaterniond> q_world_from_sensor;  // one per sample
  double seconds = 0.0;                                  // wall time inside update()
};

FilterRun runFilter(OrientationFilter& filter, const io::ImuRecording& recording);

// "rejected: 3 gyro, 0 accel, 12 mag, 1 stamps, 0 gaps of 5000 samples" on stderr when any.
void reportRejections(const char* what, const RejectionCounts& counts);

}  // namespace armtracker::cli
