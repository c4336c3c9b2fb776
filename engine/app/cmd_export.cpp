// armtracker export: a recording tracked with the whole-arm tracker (as `armtracker track`)
// and written as BVH, glTF 2.0 animation, or per-sample ISB joint angles.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/export/angles_csv.hpp"
#include "armtracker/export/bvh.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/text_file.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "export_gltf.hpp"
#include "option_checks.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

struct ExportArgs {
  std::string in;
  std::string format;
  std::string out;
  std::optional<double> fps;
  std::vector<std::string> yaw_resets_s;
  TrackingArgs tracking;
};

int runExport(const ExportArgs& args) {
  const ArmTrackingParams params = trackingParams(args.tracking);
  // The exports are in the body frame G (the BVH's and glTF's rest pose, the ISB angles'
  // thorax), which only the T-pose start gives.
  if (params.init != InitMode::kTPose) {
    throw UsageError("--init: '" + args.tracking.init +
                     "', expected tpose (the default): the exports need the T-pose frame G, which accmag (ENU) "
                     "does not give");
  }
  const std::string& in = args.in;
  const std::string& out = args.out;
  const std::string& format = args.format;
  const double fps = args.fps.value_or(0.0);
  if (args.fps && !(fps >= 1.0 && fps <= 1000.0)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", fps);
    throw UsageError(std::string("--fps: ") + text + ", expected frames per second in [1, 1000]");
  }
  ArmRecording recording = io::readArmRecording(in);
  if (recording.elbow_rad.empty() && recording.pot_raw.empty()) {
    throw UsageError(in + ": no elbow_deg or pot_raw column, so no elbow angle to track");
  }
  if (recording.samples.size() < 2) {
    throw UsageError(in + ": " + std::to_string(recording.samples.size()) + " samples, expected at least 2");
  }
  addYawResets(args.yaw_resets_s, recording, in);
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

}  // namespace

void addExport(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* command =
      app.add_subcommand("export", "track a recording and write it as BVH, glTF 2.0 animation or ISB joint angles");
  command->footer(
      "Tracks the recording as `armtracker track` does, in the T-pose frame G (--init accmag is refused:\n"
      "the exports need G), and prints what the lever-arm alignment did as track does. Then writes\n"
      "  bvh     a humanoid hierarchy (Hips .. Head, shoulders, arms, forearms, hands, legs) in its\n"
      "          T-pose, metres, Y up, facing +Z; the tracked arm's shoulder and elbow move\n"
      "  gltf    the human model (.glb) with the recorded motion as an animation\n"
      "  angles  CSV t,plane_of_elevation_deg,elevation_deg,axial_rotation_deg,elbow_flexion_deg: ISB\n"
      "          angles (Wu et al. 2005) of the humerus relative to the T-pose body frame\n"
      "BVH and glTF frames are interpolated between samples.");
  command->add_option("--in", args->in, "the recording tracked")->type_name("REC.csv")->required();
  command->add_option("--format", args->format, "what is written")
      ->type_name("bvh|gltf|angles")
      ->check(oneOf({"bvh", "gltf", "angles"}))
      ->required();
  command->add_option("--out", args->out, "the file written")->type_name("FILE")->required();
  addNumber(*command, "--fps", args->fps, "HZ",
            "BVH and glTF: frames 1/HZ apart, 1..1000 (default: the recording's median sample\n"
            "interval)");
  addTrackingOptions(*command, args->tracking);
  addYawResetOption(*command, args->yaw_resets_s);
  commands.push_back({command, [args] { return runExport(*args); }});
}

}  // namespace armtracker::cli
