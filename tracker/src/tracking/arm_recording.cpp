#include "armtracker/tracking/arm_recording.hpp"

#include <algorithm>

namespace armtracker {

std::vector<std::size_t> yawResetSamples(const ArmRecording& recording) {
  std::vector<std::size_t> indices;
  for (const double t_s : recording.yaw_reset_t_s) {
    const auto at = std::find_if(recording.samples.begin(), recording.samples.end(),
                                 [t_s](const ImuSample& s) { return s.t_s >= t_s; });
    if (at != recording.samples.end()) indices.push_back(static_cast<std::size_t>(at - recording.samples.begin()));
  }
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

}  // namespace armtracker
