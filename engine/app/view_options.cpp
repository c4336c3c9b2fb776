#include "view_options.hpp"

#include <cstdio>

#include "armtracker/io/text_file.hpp"
#include "cli_errors.hpp"
#include "option_checks.hpp"

namespace armtracker::cli {

void addViewOptions(CLI::App& command, ViewArgs& args) {
  command.add_option("--size", args.size, "the image, each side 16..8192 (default 1280x720)")->type_name("WxH");
  command.add_option("--model", args.model_file, "the human drawn (default assets/models/human.glb, or $ARMTRACKER_MODEL)")
      ->type_name("FILE.glb|.gltf");
  command.add_option("--rig", args.rig_file, "the model's bones for the tracked arm, 'upper_arm = NAME' lines")->type_name("FILE");
  command.add_option("--camera", args.camera, "the camera preset")
      ->type_name("front|side|top|three-quarter")
      ->check(oneOf({"front", "side", "top", "three-quarter"}))
      ->capture_default_str();
  command.add_flag("--no-trails", args.no_trails, "no elbow and wrist trails");
  command.add_flag("--no-gizmo", args.no_gizmo, "no sensor axes");
  command.add_flag("--heading-fan", args.heading_fan,
                   "the heading uncertainty as a faint fan at the elbow, +-2 sigma about the vertical (H in the window)");
}

ViewOptions viewOptions(const ViewArgs& args) {
  ViewOptions o;
  if (const auto& size = args.size) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
      throw UsageError("--size: '" + *size + "', expected WIDTHxHEIGHT, each 16..8192 (e.g. 1280x720)");
    }
    o.width = w;
    o.height = h;
  }
  o.model_file = args.model_file.value_or(view::defaultModelPath().string());
  o.camera = args.camera;
  if (const auto& rig = args.rig_file) o.rig = assets::parseRigOverrides(io::readTextFile(*rig), *rig);
  o.scene.trails = !args.no_trails;
  o.scene.sensor_gizmo = !args.no_gizmo;
  o.scene.heading_fan = args.heading_fan;
  return o;
}

gfx::OrbitCamera cameraFor(const view::ArmView& view, const std::string& preset, bool right_arm) {
  gfx::OrbitCamera camera = view.defaultCamera();
  if (preset == "front") camera.applyPreset(gfx::CameraPreset::kFront, right_arm);
  if (preset == "side") camera.applyPreset(gfx::CameraPreset::kSide, right_arm);
  if (preset == "top") camera.applyPreset(gfx::CameraPreset::kTop, right_arm);
  return camera;
}

std::vector<view::ArmPoseSample> poseSamples(const ArmTrack& track) {
  std::vector<view::ArmPoseSample> samples(track.t_s.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i] = {track.t_s[i], track.q_G_from_upperarm[i], track.elbow_rad[i]};
    if (i < track.attitude_uncertainty.size() && track.attitude_uncertainty[i]) {
      samples[i].heading_std_rad = headingStd_rad(*track.attitude_uncertainty[i]);
    }
  }
  return samples;
}

}  // namespace armtracker::cli
