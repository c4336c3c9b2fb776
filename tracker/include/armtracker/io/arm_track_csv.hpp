#pragma once
// Output of `armtracker track`: one row per sample,
//   t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z
// metres, shoulder at the origin, in the frame the tracking used (G or ENU). Other tools and
// tests read it: keep it stable.
#include <filesystem>

#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::io {

// Throws std::runtime_error naming the file if it cannot be opened or written.
void writeArmTrackCsv(const std::filesystem::path& file, const ArmTrack& track);

}  // namespace armtracker::io
