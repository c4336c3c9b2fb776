#pragma once
// The whole-arm tracking options that track, evaluate, export, view, screenshot, exercise and
// bench arm share: --upper-arm, --forearm, --side, --init, --lever-arm, --filter, --params;
// --yaw-reset-at for those that track a recording; and the lines that say what the lever-arm
// alignment and the yaw resets did.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "armtracker/tracking/arm_tracking.hpp"
#include "filter_options.hpp"

namespace armtracker::cli {

struct TrackingArgs {
  ArmTrackingParams params;  // --upper-arm and --forearm write its geometry
  std::string side = "right";
  std::string init = "tpose";
  std::string lever_arm = "on";
  FilterArgs filter;
};

// --upper-arm M and --forearm M: l_u and l_f (simulate takes them alone).
void addGeometryOptions(CLI::App& command, ArmGeometry& geometry);

// The geometry's options, --side, --init, --lever-arm and the filter's options.
void addTrackingOptions(CLI::App& command, TrackingArgs& args, FilterCount filters = FilterCount::kOne,
                        const std::vector<std::string>& each_filter_default = {});
// The params the options give, validated (UsageError naming the field and the range).
ArmTrackingParams trackingParams(const TrackingArgs& args);

// --yaw-reset-at T, repeatable: the commands that track a recording (track --in, evaluate,
// export) take it. The times stay words until the recording is read, as their range is its own.
void addYawResetOption(CLI::App& command, std::vector<std::string>& times_s);
// Adds each --yaw-reset-at to recording.yaw_reset_t_s. Throws UsageError naming the option, the
// value and the recording (`path`) when T is not a number within its first to last sample time.
void addYawResets(const std::vector<std::string>& times_s, ArmRecording& recording, const std::string& path);

// trackRecording on the recording read from `path`, with its progress on a terminal
// (progress.hpp); a recording with no still T-pose (NoTPoseError) becomes an InputError (exit
// status 2, no pointer to the options: the command line was right) that names the file and the
// reason, so it is refused rather than tracked in a G that is no T-pose.
ArmTrack trackRecordingFile(const ArmRecording& recording, const ArmTrackingParams& params, const std::string& path);

// What the lever-arm fit did, in one line: the turn applied about the vertical, or why not
// ("lever-arm alignment: ..."; track and export print it after the recording's name).
std::string leverArmSummary(const ArmTrack& track);

// The yaw resets applied, in one line ("yaw reset: G re-aligned at 12.34 s, 20.5 s"), or "" when
// none was (track and export print it after the lever-arm line).
std::string yawResetSummary(const ArmTrack& track);

}  // namespace armtracker::cli
