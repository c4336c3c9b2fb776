#pragma once
// One viewer frame, the same for the window and the headless loop (docs/conventions.md,
// "Panels and the frame loop"): newest tracker state → pose → scene (with the exercise's
// overlay) → draw → UI (the panels beside the view, the status and the patient's view over
// it). The loops differ only in where a frame comes from and goes: the window's input and
// swap, or an offscreen frame captured onto the contact sheet.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/gfx/camera.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/ui/imgui_layer.hpp"
#include "armtracker/ui/panels.hpp"
#include "armtracker/view/arm_view.hpp"
#include "armtracker/viewer/viewer_session.hpp"
#include "view_options.hpp"

namespace armtracker::cli {

using Clock = std::chrono::steady_clock;

// Where a frame goes and its size. Framebuffer pixels and window coordinates (ImGui's) differ
// on a HiDPI screen; headless they are the same.
struct FrameSurface {
  const gfx::RenderTarget* frame = nullptr;  // headless, with a UI; nullptr: the window's framebuffer
  int width_px = 0, height_px = 0;
  int ui_width = 0, ui_height = 0;
};

// Frames per second over the last ~second (an exponential average of the frame period).
class FrameRate {
 public:
  void frame(Clock::time_point now);
  double perSecond() const { return mean_period_s_ > 0.0 ? 1.0 / mean_period_s_ : 0.0; }

 private:
  std::optional<Clock::time_point> last_;
  double mean_period_s_ = 0.0;
};

class ViewerFrame {
 public:
  // `layer` nullptr: the 3-D view alone, no UI (headless without panels). `panels`: the run
  // shows the panels (then a newly started exercise hides them; P brings them back).
  ViewerFrame(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
              ui::ImGuiLayer* layer, bool panels);

  // Draws one frame onto `surface` and returns the panels' edits, which the loop applies
  // after presenting (ViewerSession::apply), so the panels never touch the pipeline.
  ui::PanelEdits draw(const FrameSurface& surface, Clock::time_point frame_start);
  // The drawn state's newest sample's age now, in ms (none before the first sample): the loop
  // takes it when it submits the frame.
  std::optional<double> sampleAgeMs() const;
  // This frame's panel views (valid until the next draw()).
  const ui::PanelViews& views() const { return *views_; }
  // Headless without a UI: the view's image (resolved here, only when captured).
  gfx::Image8 readView();

  // What the window's mouse and keys change between frames.
  gfx::OrbitCamera& camera() { return camera_; }
  view::ArmViewOptions& sceneOptions() { return scene_options_; }
  bool showPanels() const { return show_panels_; }
  void togglePanels() { show_panels_ = !show_panels_; }
  bool rightArm() const { return arm_view_->geometry().side == ArmSide::kRight; }
  // Re-reads the shaders when a file changed; the error when that failed, else empty.
  std::string reloadShadersIfChanged() { return renderer_.reloadIfChanged(); }

  const view::ArmView& armView() const { return *arm_view_; }

 private:
  void followArm();
  void drawUi(const FrameSurface& surface, float view_width, Clock::time_point frame_start, ui::PanelEdits& edits);

  viewer::ViewerSession& session_;
  const ViewOptions& options_;
  ui::ImGuiLayer* layer_;
  bool panels_;
  bool show_panels_;
  gfx::Renderer renderer_;
  std::unique_ptr<view::ArmView> arm_view_;
  gfx::OrbitCamera camera_;
  view::ArmViewOptions scene_options_;
  std::unique_ptr<gfx::RenderTarget> view_target_;
  const ui::PanelViews* views_ = nullptr;
  pipeline::ArmState state_;  // the drawn one
  std::vector<pipeline::ArmState> history_scratch_;
  std::uint64_t exercise_sessions_seen_ = 0;
  Clock::time_point previous_frame_;  // the UI's time step is the time since
  FrameRate frame_rate_;
};

}  // namespace armtracker::cli
