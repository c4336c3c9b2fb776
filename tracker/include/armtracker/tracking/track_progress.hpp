#pragma once
// trackRecording (arm_tracking.hpp) telling how far it has got, for a command line that shows
// the progress of a long recording on a terminal.
#include <cstddef>
#include <functional>

#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker {

// How many samples apart on_progress hears of them.
inline constexpr std::size_t kTrackProgressSamples = 1000;

// trackRecording(recording, params), calling on_progress with the samples the filter has been
// through every kTrackProgressSamples and at the end.
ArmTrack trackRecording(const ArmRecording& recording, const ArmTrackingParams& params,
                        const std::function<void(std::size_t samples_done)>& on_progress);

}  // namespace armtracker
