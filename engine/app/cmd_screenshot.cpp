// armtracker screenshot: one headless EGL frame of the tracked arm, as a PNG; --panels draws
// the viewer's ImGui panels over it, docked at the right edge.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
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
#include "cli_errors.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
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

struct ScreenshotArgs {
  std::string out;
  std::optional<std::string> quat;
  std::optional<double> elbow_deg;
  std::optional<double> heading_std_deg;
  std::optional<std::string> replay;
  std::optional<double> at_s;
  bool panels = false;
  TrackingArgs tracking;
  ViewArgs view;
};

int runScreenshot(const ScreenshotArgs& args) {
  const ArmTrackingParams params = trackingParams(args.tracking);
  const ViewOptions options = viewOptions(args.view);
  const bool from_pose = args.quat || args.elbow_deg;
  const bool from_replay = args.replay || args.at_s;
  if (from_pose == from_replay || (from_pose && !args.quat) || (from_replay && !args.replay)) {
    throw UsageError("give either --quat W,X,Y,Z --elbow DEG or --replay REC.csv --at T");
  }

  view::ArmPoseSample now;
  std::vector<view::ArmPoseSample> history;
  if (from_pose) {
    now.q_G_from_upperarm = parseQuaternion(*args.quat);
    now.elbow_rad = args.elbow_deg.value_or(0.0) * kRadPerDeg;
    if (args.heading_std_deg) {
      if (!(*args.heading_std_deg > 0.0 && *args.heading_std_deg <= 90.0)) {
        throw UsageError("--heading-std: " + std::to_string(*args.heading_std_deg) + ", expected a value in (0, 90] deg");
      }
      now.heading_std_rad = *args.heading_std_deg * kRadPerDeg;
    }
  } else {
    if (args.heading_std_deg) throw UsageError("--heading-std goes with --quat (a replay draws the tracked std)");
    const std::string& replay = *args.replay;
    const double at_s = args.at_s.value_or(0.0);
    const ArmRecording recording = io::readArmRecording(replay);
    const auto samples = poseSamples(trackRecordingFile(recording, params, replay));
    if (samples.empty() || at_s < samples.front().t_s || at_s > samples.back().t_s) {
      char range[96];
      std::snprintf(range, sizeof range, "%.3f..%.3f s", samples.empty() ? 0.0 : samples.front().t_s,
                    samples.empty() ? 0.0 : samples.back().t_s);
      char at[32];
      std::snprintf(at, sizeof at, "%g", at_s);
      throw UsageError(std::string("--at ") + at + ": outside the recording's time range " + range);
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
  const bool panels = args.panels;
  const DockedLayout docked = dockedLayout(panels, ui::PanelLayout{}, options.width, options.width, options.height);
  gfx::RenderTarget target(docked.view_width_px, options.height, 4);
  const auto camera = cameraFor(arm_view, options.camera, params.geometry.side == ArmSide::kRight);
  renderer.draw(arm_view.scene(now, history, camera, options.scene), target);
  renderer.resolve(target);
  gfx::writePng(args.out, panels ? withPanels(target, options.width, options.height, params) : target.readPixels());
  std::fprintf(stderr, "screenshot %dx%d (%s; %s) -> %s\n", options.width, options.height, context.platform().c_str(),
               context.renderer().c_str(), args.out.c_str());
  return 0;
}

}  // namespace

void addScreenshot(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ScreenshotArgs>();
  CLI::App* command =
      app.add_subcommand("screenshot", "render one frame headless (EGL) to a PNG: a given pose, or a recording at time T");
  command->footer(
      "Give either --quat and --elbow, or --replay and --at; --replay tracks the recording and draws its\n"
      "state at T seconds with the last 4 s of elbow and wrist paths. --heading-fan draws the heading's\n"
      "+-2 sigma as a faint fan at the elbow: the tracked std with --replay, --heading-std with --quat.");
  command->add_option("--out", args->out, "the frame written")->type_name("FILE.png")->required();
  command->add_option("--quat", args->quat, "q_u, the upper arm's orientation in the paper's frame G (identity = the T-pose)")
      ->type_name("W,X,Y,Z");
  addNumber(*command, "--elbow", args->elbow_deg, "DEG", "with --quat: the elbow's flexion (default 0)");
  addNumber(*command, "--heading-std", args->heading_std_deg, "DEG",
            "with --quat and --heading-fan: the heading's 1 sigma the fan shows (default none: no fan)");
  command->add_option("--replay", args->replay, "the recording drawn")->type_name("REC.csv");
  addNumber(*command, "--at", args->at_s, "T", "with --replay: the time drawn, s (default 0)");
  command->add_flag("--panels", args->panels, "draw the viewer's ImGui panels over the frame, docked at the right");
  addViewOptions(*command, args->view);
  addTrackingOptions(*command, args->tracking);
  commands.push_back({command, [args] { return runScreenshot(*args); }});
}

}  // namespace armtracker::cli
