// armtracker export: a recording tracked with the whole-arm tracker (as `armtracker track`)
// and written as BVH, glTF 2.0 animation, or per-sample ISB joint angles.
#include <cstdio>
#include <string>
#include <vector>

#include "armtracker/export/angles_csv.hpp"
#include "armtracker/export/bvh.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/text_file.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "export_gltf.hpp"
#include "filter_options.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

int runExport(const std::vector<std::string>& words) {
  std::vector<std::string> options = kTrackingOptions;
  options.insert(options.end(), {"--in", "--out", "--format", "--fps", kYawResetOption});
  const Args args(words, options, {});
  if (args.helpRequested()) {
    printUsage("export", SharedOptions::kTracking);
    std::printf("%s", kYawResetHelp);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const std::string format = args.required("--format");
  if (format != "bvh" && format != "gltf" && format != "angles") {
    throw UsageError("--format: '" + format + "', expected bvh, gltf or angles");
  }
  const ArmTrackingParams params = trackingParamsFromArgs(args);
  // The exports are in the body frame G (the BVH's and glTF's rest pose, the ISB angles'
  // thorax), which only the T-pose start gives.
  if (params.init != InitMode::kTPose) {
    throw UsageError("--init: '" + *args.value("--init") +
                     "', expected tpose (the default): the exports need the T-pose frame G, which accmag (ENU) "
                     "does not give");
  }
  const std::string in = args.required("--in");
  const std::string out = args.required("--out");
  const double fps = args.number("--fps", 0.0);
  if (args.has("--fps") && !(fps >= 1.0 && fps <= 1000.0)) {
    throw UsageError("--fps: " + *args.value("--fps") + ", expected frames per second in [1, 1000]");
  }
  io::ArmRecording recording = io::readArmRecording(in);
  if (recording.elbow_rad.empty() && recording.pot_raw.empty()) {
    throw UsageError(in + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  if (recording.samples.size() < 2) {
    throw UsageError(in + ": " + std::to_string(recording.samples.size()) + " samples, expected at least 2");
  }
  addYawResetsFromArgs(args, recording, in);
  const ArmTrack track = trackRecordingFile(recording, params, in);
  const double frame_time_s = fps > 0.0 ? 1.0 / fps : exports::medianSampleInterval_s(track);
  if (format == "bvh") {
    io::writeTextFile(out, exports::bvhText(track, params.geometry, frame_time_s));
  } else if (format == "angles") {
    exports::writeIsbAnglesCsv(out, track, params.geometry.side);
  } else {
    writeGltfExport(out, track, params.geometry, frame_time_s);
  }
  std::fprintf(stderr, "%s: %zu samples tracked -> %s (%s)\n%s: %s\n", in.c_str(), recording.samples.size(),
               out.c_str(), format.c_str(), in.c_str(), leverArmSummary(track).c_str());
  if (const std::string resets = yawResetSummary(track); !resets.empty()) std::fprintf(stderr, "%s: %s\n", in.c_str(), resets.c_str());
  return 0;
}

}  // namespace armtracker::cli
