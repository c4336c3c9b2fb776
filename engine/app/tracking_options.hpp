#pragma once
// The whole-arm tracking options that track, evaluate, export, view, screenshot and the live
// commands share: --upper-arm, --forearm, --side, --init, --lever-arm, --filter, --params;
// and the line that says what the lever-arm alignment did.
#include <string>
#include <vector>

#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::cli {

class Args;

extern const std::vector<std::string> kTrackingOptions;

// Their help, printed (with the filter options' kFilterOptionsHelp after it) by every command
// that takes them, where the usage line says "[track's options]".
inline const char* const kTrackingOptionsHelp =
    "track's options:\n"
    "  --upper-arm M      l_u, shoulder to elbow, m (default 0.30)\n"
    "  --forearm M        l_f, elbow to wrist, m (default 0.25)\n"
    "  --side right|left  the arm that carries the IMU (default right)\n"
    "  --init tpose|accmag  frame G from the still T-pose at the start (default), or ENU from the\n"
    "                     first accelerometer + magnetometer sample\n"
    "  --lever-arm on|off turn G about the vertical by the accelerometer's lever-arm fit over the\n"
    "                     recording (default on; recordings only, live runs are causal)\n";

// Throws UsageError naming the option and the expected values.
ArmTrackingParams trackingParamsFromArgs(const Args& args);

// --yaw-reset-at T, repeatable: the commands that track a recording (track --in, evaluate,
// export) take it; each prints kYawResetHelp after its usage.
inline const std::string kYawResetOption = "--yaw-reset-at";
inline const char* const kYawResetHelp =
    "  --yaw-reset-at T   a yaw reset at T s on the recording's clock (its t column), repeatable: the\n"
    "                     arm is in the T-pose there, so G is turned about the vertical to give the upper\n"
    "                     arm heading 0 from that sample on, tilt and calibration kept; added to the\n"
    "                     resets the recording holds ('# yaw_reset t_s=T' lines, as the viewer records them)\n";
// Adds each --yaw-reset-at to recording.yaw_reset_t_s. Throws UsageError naming the option, the
// value and the recording (`path`) when T is not a number within its first to last sample time.
void addYawResetsFromArgs(const Args& args, io::ArmRecording& recording, const std::string& path);

// trackRecording on the recording read from `path`; a recording with no still T-pose
// (NoTPoseError) becomes an InputError (exit status 2, no usage: the command line was right)
// that names the file and the reason, so it is refused rather than tracked in a G that is no
// T-pose.
ArmTrack trackRecordingFile(const io::ArmRecording& recording, const ArmTrackingParams& params, const std::string& path);

// What the lever-arm fit did, in one line: the turn applied about the vertical, or why not
// ("lever-arm alignment: ..."; track and export print it after the recording's name).
std::string leverArmSummary(const ArmTrack& track);

// The yaw resets applied, in one line ("yaw reset: G re-aligned at 12.34 s, 20.5 s"), or "" when
// none was (track and export print it after the lever-arm line).
std::string yawResetSummary(const ArmTrack& track);

}  // namespace armtracker::cli
