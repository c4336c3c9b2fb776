#pragma once
// Output of `armtracker track`: one row per sample,
//   t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z
// metres, shoulder at the origin, in the frame the tracking used (G or ENU). Other tools and
// tests read it: keep it stable. With the attitude's std asked for, two columns follow,
//   heading_std_deg,tilt_std_deg
// the 1σ of the upper arm's attitude error about G's vertical and per horizontal axis
// (tracking/attitude_uncertainty.hpp), "nan" on the rows without one (before G was fixed); at
// the end, so that a reader of the first twelve columns reads either form.
#include <filesystem>

#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::io {

struct ArmTrackCsvColumns {
  // heading_std_deg and tilt_std_deg from track.attitude_uncertainty (default off).
  bool attitude_std = false;
};

// Throws std::runtime_error naming the file if it cannot be opened or written.
void writeArmTrackCsv(const std::filesystem::path& file, const ArmTrack& track, const ArmTrackCsvColumns& columns = {});

}  // namespace armtracker::io
