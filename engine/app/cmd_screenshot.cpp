// armtracker screenshot: one headless EGL frame of the tracked arm, as a PNG; --panels draws
// the viewer's ImGui panels over it, docked at the right edge.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/gfx/headless_context.hpp"
#include "armtracker/gfx/image_io.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/ui/imgui_layer.hpp"
#include "armtracker/ui/panels.hpp"
#include "docked_frame.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "tracking_options.hpp"
#include "view_options.hpp"

namespace armtracker::cli {
namespace {

Eigen::Quaterniond parseQuaternion(const std::string& text) {
  double w = 0, x = 0, y = 0, z = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &w, &x, &y, &z, &tail) != 4) {
    throw UsageError("--quat: '" + text + "', expected w,x,y,z (e.g. 1,0,0,0 for the T-pose)");
  }
  const Eigen::Quaterniond q(w, x, y, z);
  if (!std::isfinite(q.norm()) || q.norm() < 1e-6) throw UsageError("--quat: '" + text + "' is not a rotation (norm ~0 or not finite)");
  return q.normalized();
}

// The viewer's panels docked at the right edge beside `view`, as a fresh session shows them:
// the wizard at its first step, the tuning tab with the filter's params. The whole frame.
gfx::Image8 withPanels(const gfx::RenderTarget& view, int width, int height, const ArmTrackingParams& params) {
  ui::ImGuiLayer layer;
  const calibration::CalibrationWizard wizard;
  ui::PanelViews views;
  views.calibration.wizard = &wizard;
  views.filter.filter_name = params.filter_name;
  views.filter.config = params.filters;
  ui::PanelStates states;
  states.select_tab = ui::PanelTab::kTuning;
  const gfx::RenderTarget frame(width, height, 1);
  // ImGui sizes a new window on its first frame and draws it on the next.
  for (int n = 0; n < 2; ++n) {
    layer.beginFrame(width, height, 1.0 / 60.0);
    ui::PanelEdits edits;  // nobody clicks in a screenshot
    ui::drawPanels(views, edits, states, width, height);
    placeView(view, &frame, width, height);
    layer.endFrame();
  }
  return frame.readPixels();
}

}  // namespace

int runScreenshot(const std::vector<std::string>& words) {
  std::vector<std::string> value_options = kTrackingOptions;
  value_options.insert(value_options.end(), kViewValueOptions.begin(), kViewValueOptions.end());
  value_options.insert(value_options.end(), {"--out", "--quat", "--elbow", "--replay", "--at"});
  std::vector<std::string> flag_options = kViewFlagOptions;
  flag_options.push_back("--panels");
  const Args args(words, value_options, flag_options);
  if (args.helpRequested()) {
    printUsage("screenshot", SharedOptions::kTracking);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const std::string out = args.required("--out");
  const ArmTrackingParams params = trackingParamsFromArgs(args);
  const ViewOptions options = viewOptionsFromArgs(args);
  const bool from_pose = args.has("--quat") || args.has("--elbow");
  const bool from_replay = args.has("--replay") || args.has("--at");
  if (from_pose == from_replay) throw UsageError("give either --quat W,X,Y,Z --elbow DEG or --replay REC.csv --at T");

  view::ArmPoseSample now;
  std::vector<view::ArmPoseSample> history;
  if (from_pose) {
    now.q_G_from_upperarm = parseQuaternion(args.required("--quat"));
    now.elbow_rad = args.number("--elbow", 0.0) * kRadPerDeg;
  } else {
    const std::string replay = args.required("--replay");
    const double at_s = args.number("--at", 0.0);
    const io::ArmRecording recording = io::readArmRecording(replay);
    const auto samples = poseSamples(trackRecordingFile(recording, params, replay));
    if (samples.empty() || at_s < samples.front().t_s || at_s > samples.back().t_s) {
      char range[96];
      std::snprintf(range, sizeof range, "%.3f..%.3f s", samples.empty() ? 0.0 : samples.front().t_s,
                    samples.empty() ? 0.0 : samples.back().t_s);
      throw UsageError("--at " + args.required("--at") + ": outside the recording's time range " + range);
    }
    std::size_t i = 0;
    while (i + 1 < samples.size() && samples[i + 1].t_s <= at_s) ++i;
    now = samples[i];
    history.assign(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  }

  gfx::HeadlessContext context;
  gfx::Renderer renderer;
  const view::ArmView arm_view(options.model_file, params.geometry, options.rig);
  // With the panels the view is narrower, beside them, as in the viewer.
  const bool panels = args.has("--panels");
  const DockedLayout docked = dockedLayout(panels, ui::PanelLayout{}, options.width, options.width, options.height);
  gfx::RenderTarget target(docked.view_width_px, options.height, 4);
  const auto camera = cameraFor(arm_view, options.camera, params.geometry.side == ArmSide::kRight);
  renderer.draw(arm_view.scene(now, history, camera, options.scene), target);
  renderer.resolve(target);
  gfx::writePng(out, panels ? withPanels(target, options.width, options.height, params) : target.readPixels());
  std::fprintf(stderr, "screenshot %dx%d (%s; %s) -> %s\n", options.width, options.height, context.platform().c_str(),
               context.renderer().c_str(), out.c_str());
  return 0;
}

}  // namespace armtracker::cli
