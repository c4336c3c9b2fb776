#pragma once
// How far a track is from a recording's truth.
#include <cstddef>

#include "armtracker/tracking/arm_recording.hpp"
#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker {

struct ArmErrors {
  double elbow_rmse_m = 0.0;
  double wrist_rmse_m = 0.0;
  double orientation_rmse_deg = 0.0;  // geodesic angle of the upper-arm orientation
  double elbow_angle_rmse_deg = 0.0;
  std::size_t samples = 0;
};

// Over every sample with truth. Throws std::invalid_argument if the recording has no truth.
ArmErrors armErrors(const ArmTrack& track, const ArmRecording& recording);

}  // namespace armtracker
