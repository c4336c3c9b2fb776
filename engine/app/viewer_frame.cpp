#include "viewer_frame.hpp"

#include <cmath>

#include "armtracker/ui/patient_view.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "armtracker/ui/view_status.hpp"
#include "docked_frame.hpp"
#include "exercise_overlay.hpp"

namespace armtracker::cli {
namespace {

// One frame's tracker input: the newest state and the trail's history.
struct TrackerSnapshot {
  view::ArmPoseSample now;
  std::vector<view::ArmPoseSample> history;
  pipeline::ArmState state;
};

TrackerSnapshot snapshot(const pipeline::Pipeline& pipeline, double trail_seconds, std::vector<pipeline::ArmState>& scratch) {
  TrackerSnapshot s;
  s.state = pipeline.latest();
  s.now = {s.state.t_s, s.state.q_G_from_upperarm, s.state.elbow_rad, s.state.heading_std_rad};
  pipeline.historySeconds(scratch, trail_seconds);
  s.history.reserve(scratch.size());
  for (const auto& h : scratch) s.history.push_back({h.t_s, h.q_G_from_upperarm, h.elbow_rad});
  return s;
}

std::optional<double> ageMs(const pipeline::ArmState& state) {
  if (state.sample_counter == 0) return std::nullopt;
  return std::chrono::duration<double, std::milli>(Clock::now() - state.arrival_time).count();
}

// The viewer's status over the view (view_status.hpp): the banner when the figure is not
// live, and the status bar. Between beginFrame and endFrame.
void drawViewStatus(viewer::ViewerSession& session, const pipeline::ArmState& latest, const ui::HeadingView& heading,
                    float view_width, int height, const FrameRate& frame_rate) {
  std::optional<ui::LinkBanner> banner;
  pipeline::PipelineStats st;
  if (!session.connected()) {
    banner = ui::LinkBanner{"DISCONNECTED: the figure shows the last pose. Connect from the Device tab.", true};
  } else {
    st = session.pipeline().stats();
    std::optional<double> since_s;
    if (latest.sample_counter > 0) since_s = std::chrono::duration<double>(Clock::now() - latest.arrival_time).count();
    banner = ui::linkBanner(st.status, since_s, st.source, st.last_error, latest.tpose_status,
                            latest.upper_arm_elevation_rad);
  }
  if (banner) ui::drawLinkBanner(*banner, view_width, static_cast<float>(height));
  const std::string line = ui::statusLine(st, frame_rate.perSecond(), ageMs(latest));
  const float status_bar_top = ui::drawStatusBar(line, view_width, static_cast<float>(height));
  // The heading badge while the figure is live: a frozen or waiting figure has the banner.
  const std::optional<ui::HeadingBadge> badge =
      session.connected() && st.status == pipeline::TrackingStatus::kTracking ? ui::headingBadge(heading.mag) : std::nullopt;
  if (badge) ui::drawHeadingBadge(*badge, view_width, status_bar_top, static_cast<float>(height));
  ui::probe::text("heading.badge", badge ? badge->title + (badge->detail.empty() ? "" : ": " + badge->detail) : "");
  ui::probe::text("banner", banner ? banner->text : "");
  ui::probe::text("status", line);
  ui::probe::number("view.width", view_width);
}

// The exercise in the scene: targets, guide, path and a touch's confirmation.
void addExercise(const ui::ExerciseView& exercise, const view::ArmView& arm_view, gfx::FrameScene& scene) {
  if (exercise.phase != ui::ExercisePhase::kRunning && exercise.phase != ui::ExercisePhase::kPaused) return;
  addExerciseOverlay(exercise.overlay, arm_view.shoulderWorld(), scene);
  // A halo that pulses (once a second) around the active target, so it is found at a glance.
  if (exercise.progress.active_target && !exercise.overlay.markers.empty() && std::isfinite(exercise.progress.t_s)) {
    gfx::Marker halo = scene.markers.back();
    const double pulse = 0.5 + 0.5 * std::sin(2.0 * 3.14159265358979 * exercise.progress.t_s);
    halo.radius_m *= static_cast<float>(1.35 + 0.25 * pulse);
    halo.color.a = static_cast<float>(0.15 + 0.2 * pulse);
    scene.markers.push_back(halo);
  }
  addTouchConfirmation(exercise.progress, arm_view.shoulderWorld(), scene);
}

}  // namespace

void FrameRate::frame(Clock::time_point now) {
  if (last_) {
    const double period_s = std::chrono::duration<double>(now - *last_).count();
    mean_period_s_ = mean_period_s_ > 0.0 ? 0.95 * mean_period_s_ + 0.05 * period_s : period_s;
  }
  last_ = now;
}

ViewerFrame::ViewerFrame(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
                         ui::ImGuiLayer* layer, bool panels)
    : session_(session),
      options_(options),
      layer_(layer),
      panels_(panels),
      show_panels_(panels),
      arm_view_(std::make_unique<view::ArmView>(options.model_file, params.geometry, options.rig)),
      camera_(cameraFor(*arm_view_, options.camera, rightArm())),
      scene_options_(options.scene),
      previous_frame_(Clock::now()) {}

// The drawn arm follows the tracked one: a profile put into use (another side or other
// lengths) refits the model, and the camera is aimed at it afresh.
void ViewerFrame::followArm() {
  const ArmGeometry& want = session_.geometry();
  const ArmGeometry& have = arm_view_->geometry();
  if (want.side == have.side && want.upper_arm_length_m == have.upper_arm_length_m &&
      want.forearm_length_m == have.forearm_length_m) {
    return;
  }
  arm_view_ = std::make_unique<view::ArmView>(options_.model_file, want, options_.rig);
  camera_ = cameraFor(*arm_view_, options_.camera, rightArm());
}

ui::PanelEdits ViewerFrame::draw(const FrameSurface& surface, Clock::time_point frame_start) {
  followArm();
  const ui::PanelViews& views = session_.views();
  views_ = &views;
  // A session started since the last frame (from the tab or the command line) hides the
  // panels: the patient's view takes the window.
  if (panels_ && views.exercise.sessions != exercise_sessions_seen_) {
    exercise_sessions_seen_ = views.exercise.sessions;
    if (views.exercise.phase == ui::ExercisePhase::kRunning) show_panels_ = false;
  }
  ui::PanelLayout& layout = session_.panelStates().layout;
  const DockedLayout docked = dockedLayout(show_panels_, layout, surface.width_px, surface.ui_width, surface.ui_height);
  fitViewTarget(view_target_, docked.view_width_px, surface.height_px);
  // Disconnected (from the device panel), the figure keeps the last pose.
  const TrackerSnapshot s = session_.connected()
                                ? snapshot(session_.pipeline(), scene_options_.trail_seconds, history_scratch_)
                                : TrackerSnapshot{};
  state_ = s.state;
  gfx::FrameScene scene = arm_view_->scene(s.now, s.history, camera_, scene_options_);
  addExercise(views.exercise, *arm_view_, scene);
  renderer_.draw(scene, *view_target_);
  ui::PanelEdits edits;
  if (layer_) {
    renderer_.resolve(*view_target_);
    placeView(*view_target_, surface.frame, surface.width_px, surface.height_px);
    drawUi(surface, docked.view_width, frame_start, edits);
  }
  previous_frame_ = frame_start;
  return edits;
}

// The panels beside the view, the banner, status bar and patient's view over it.
void ViewerFrame::drawUi(const FrameSurface& surface, float view_width, Clock::time_point frame_start,
                         ui::PanelEdits& edits) {
  ui::PanelStates& states = session_.panelStates();
  layer_->setTextScale(states.layout.text_scale);
  layer_->beginFrame(surface.width_px, surface.height_px, std::chrono::duration<double>(frame_start - previous_frame_).count());
  ui::probe::beginFrame();
  if (show_panels_) ui::drawPanels(*views_, edits, states, surface.ui_width, surface.ui_height);
  frame_rate_.frame(frame_start);
  drawViewStatus(session_, state_, views_->device.heading, view_width, surface.ui_height, frame_rate_);
  ui::drawPatientView(views_->exercise, view_width, static_cast<float>(surface.ui_height));
  layer_->endFrame();
  ui::probe::endFrame();
}

std::optional<double> ViewerFrame::sampleAgeMs() const { return ageMs(state_); }

gfx::Image8 ViewerFrame::readView() {
  renderer_.resolve(*view_target_);
  return view_target_->readPixels();
}

}  // namespace armtracker::cli
