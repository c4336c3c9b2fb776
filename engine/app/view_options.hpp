#pragma once
// Options that the viewer and screenshots share: image size, model, camera preset, overlays.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "armtracker/gfx/camera.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/view/arm_view.hpp"

namespace armtracker::cli {

struct ViewArgs {
  std::optional<std::string> size;  // WIDTHxHEIGHT
  std::optional<std::string> model_file;
  std::string camera = "three-quarter";
  std::optional<std::string> rig_file;
  bool no_trails = false;
  bool no_gizmo = false;
  bool heading_fan = false;
};

// --size, --model, --camera, --rig, --no-trails, --no-gizmo, --heading-fan.
void addViewOptions(CLI::App& command, ViewArgs& args);

struct ViewOptions {
  int width = 1280;
  int height = 720;
  std::string model_file;            // default: view::defaultModelPath()
  std::string camera = "three-quarter";
  assets::RigOverrides rig;          // from --rig FILE (`upper_arm = NAME` lines)
  view::ArmViewOptions scene;
};

// Throws UsageError naming the option, the value and what was expected.
ViewOptions viewOptions(const ViewArgs& args);
// The camera for the options' preset around the view's figure.
gfx::OrbitCamera cameraFor(const view::ArmView& view, const std::string& preset, bool right_arm);
// The tracker's states as the scene takes them.
std::vector<view::ArmPoseSample> poseSamples(const ArmTrack& track);

}  // namespace armtracker::cli
