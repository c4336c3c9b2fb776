#include "viewer_loop.hpp"

#include "docked_frame.hpp"
#include "exercise_overlay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <thread>

#include "armtracker/audio/confirmation_sound.hpp"
#include "armtracker/gfx/headless_context.hpp"
#include "armtracker/gfx/image_io.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/gfx/window.hpp"
#include "armtracker/ui/imgui_layer.hpp"
#include "armtracker/ui/view_status.hpp"
#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/patient_view.hpp"
#include "armtracker/ui/ui_probe.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace armtracker::cli {
namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

class StatsCollector {
 public:
  void add(double frame_ms, std::optional<double> age_ms) {
    frame_ms_.push_back(frame_ms);
    if (age_ms) age_ms_.push_back(*age_ms);
  }
  FrameStats finish() const {
    FrameStats s;
    s.frames = frame_ms_.size();
    for (double f : frame_ms_) s.frame_ms_mean += f / static_cast<double>(std::max<std::size_t>(1, s.frames));
    s.frame_ms_p99 = percentile(frame_ms_, 0.99);
    s.sample_age_ms_p50 = percentile(age_ms_, 0.5);
    s.sample_age_ms_p99 = percentile(age_ms_, 0.99);
    return s;
  }

 private:
  std::vector<double> frame_ms_, age_ms_;
};

// One frame's tracker input: the newest state and the trail's history.
struct TrackerSnapshot {
  view::ArmPoseSample now;
  std::vector<view::ArmPoseSample> history;
  pipeline::ArmState state;
};

TrackerSnapshot snapshot(const pipeline::Pipeline& pipeline, double trail_seconds, std::vector<pipeline::ArmState>& scratch) {
  TrackerSnapshot s;
  s.state = pipeline.latest();
  s.now = {s.state.t_s, s.state.q_G_from_upperarm, s.state.elbow_rad};
  pipeline.historySeconds(scratch, trail_seconds);
  s.history.reserve(scratch.size());
  for (const auto& h : scratch) s.history.push_back({h.t_s, h.q_G_from_upperarm, h.elbow_rad});
  return s;
}

std::optional<double> sampleAgeMs(const pipeline::ArmState& state) {
  if (state.sample_counter == 0) return std::nullopt;
  return std::chrono::duration<double, std::milli>(Clock::now() - state.arrival_time).count();
}

// The drawn arm follows the tracked one: a profile put into use (another side or other
// lengths) refits the model. True if it was rebuilt (the caller re-aims its camera).
bool followArm(const viewer::ViewerSession& session, const ViewOptions& options, std::unique_ptr<view::ArmView>& arm_view) {
  const ArmGeometry& want = session.geometry();
  const ArmGeometry& have = arm_view->geometry();
  if (want.side == have.side && want.upper_arm_length_m == have.upper_arm_length_m &&
      want.forearm_length_m == have.forearm_length_m) {
    return false;
  }
  arm_view = std::make_unique<view::ArmView>(options.model_file, want, options.rig);
  return true;
}

// Frames per second over the last ~second (an exponential average of the frame period).
class FrameRate {
 public:
  void frame(Clock::time_point now) {
    if (last_) {
      const double period_s = std::chrono::duration<double>(now - *last_).count();
      mean_period_s_ = mean_period_s_ > 0.0 ? 0.95 * mean_period_s_ + 0.05 * period_s : period_s;
    }
    last_ = now;
  }
  double perSecond() const { return mean_period_s_ > 0.0 ? 1.0 / mean_period_s_ : 0.0; }

 private:
  std::optional<Clock::time_point> last_;
  double mean_period_s_ = 0.0;
};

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
  const std::string line = ui::statusLine(st, frame_rate.perSecond(), sampleAgeMs(latest));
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

// Ctrl+plus, Ctrl+minus and Ctrl+0 set the text size, as in a browser.
void applyTextSizeKey(const gfx::KeyPress& key, ui::PanelLayout& layout) {
  if (!key.ctrl) return;
  switch (key.key) {
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: layout.text_scale = ui::steppedTextScale(layout.text_scale, +1); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: layout.text_scale = ui::steppedTextScale(layout.text_scale, -1); break;
    case GLFW_KEY_0: case GLFW_KEY_KP_0: layout.text_scale = ui::steppedTextScale(layout.text_scale, 0); break;
    default: break;
  }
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

// A session started since the last frame (from the tab or the command line) hides the panels:
// the patient's view takes the window. P brings them back.
void followExerciseSessions(const ui::ExerciseView& exercise, std::uint64_t& seen, bool& show_panels) {
  if (exercise.sessions != seen) {
    seen = exercise.sessions;
    if (exercise.phase == ui::ExercisePhase::kRunning) show_panels = false;
  }
}

}  // namespace

void printFrameStats(const FrameStats& stats, const pipeline::PipelineStats& p) {
  std::fprintf(stderr,
               "viewer: %zu frames, %.1f ms/frame mean (p99 %.1f); newest sample's age at submission p50 %.1f ms, "
               "p99 %.1f ms\n"
               "pipeline: %s; %llu samples at %.1f Hz, arrival->published p50 %.0f us p99 %.0f us; link: %llu frames ok, "
               "%llu lost, %llu CRC failures, %llu resyncs, %llu reconnects\n",
               stats.frames, stats.frame_ms_mean, stats.frame_ms_p99, stats.sample_age_ms_p50, stats.sample_age_ms_p99,
               p.source.c_str(), static_cast<unsigned long long>(p.samples), p.sample_rate_hz, p.latency_p50_us,
               p.latency_p99_us, static_cast<unsigned long long>(p.link.frames_ok),
               static_cast<unsigned long long>(p.link.lost_frames), static_cast<unsigned long long>(p.link.crc_failures),
               static_cast<unsigned long long>(p.link.resyncs), static_cast<unsigned long long>(p.link.reconnects));
  if (!p.last_error.empty()) std::fprintf(stderr, "pipeline: last error: %s\n", p.last_error.c_str());
  if (p.link.um7) std::fprintf(stderr, "device: %s\n", device::um7Summary(*p.link.um7).c_str());
}

FrameStats runViewerHeadless(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
                             const ViewerRun& run) {
  gfx::HeadlessContext context;
  gfx::Renderer renderer;
  std::optional<ui::ImGuiLayer> layer;
  // With the panels, the view is drawn into its own target and placed beside them in `frame`.
  std::unique_ptr<gfx::RenderTarget> frame;
  if (run.panels) {
    layer.emplace();
    frame = std::make_unique<gfx::RenderTarget>(options.width, options.height, 1);
  }
  ui::PanelStates& states = session.panelStates();
  states.select_tab = ui::PanelTab::kTuning;  // the sheet shows the live NIS plots
  std::unique_ptr<view::ArmView> arm_view = std::make_unique<view::ArmView>(options.model_file, params.geometry, options.rig);
  std::unique_ptr<gfx::RenderTarget> view_target;
  gfx::OrbitCamera camera = cameraFor(*arm_view, options.camera, params.geometry.side == ArmSide::kRight);
  std::fprintf(stderr, "viewer: headless (%s; %s), %dx%d, model %s (%zu triangles)\n", context.platform().c_str(),
               context.renderer().c_str(), options.width, options.height, options.model_file.c_str(),
               arm_view->triangleCount());
  StatsCollector stats;
  FrameRate frame_rate;
  bool show_panels = run.panels;
  std::uint64_t exercise_sessions = 0;
  std::vector<gfx::Image8> sheet;
  std::vector<pipeline::ArmState> scratch;
  const auto start = Clock::now();
  const double seconds = run.seconds > 0.0 ? run.seconds : 15.0;
  int captured = 0;
  auto previous_frame = start;
  while (true) {
    const auto frame_start = Clock::now();
    const double elapsed_s = std::chrono::duration<double>(frame_start - start).count();
    // input: none headless. newest tracker state → pose → scene
    if (elapsed_s >= seconds || !session.connected() || session.pipeline().finished()) break;
    if (followArm(session, options, arm_view)) camera = cameraFor(*arm_view, options.camera, session.geometry().side == ArmSide::kRight);
    if (layer) layer->setTextScale(states.layout.text_scale);
    const ui::PanelViews& views = session.views();
    followExerciseSessions(views.exercise, exercise_sessions, show_panels);
    const DockedLayout docked = dockedLayout(show_panels, states.layout, options.width, options.width, options.height);
    fitViewTarget(view_target, docked.view_width_px, options.height);
    const TrackerSnapshot s = snapshot(session.pipeline(), options.scene.trail_seconds, scratch);
    gfx::FrameScene scene = arm_view->scene(s.now, s.history, camera, options.scene);
    addExercise(views.exercise, *arm_view, scene);
    renderer.draw(scene, *view_target);
    // UI, docked at the right edge beside the view (the contact sheet shows it too)
    ui::PanelEdits edits;
    if (layer) {
      renderer.resolve(*view_target);
      layer->beginFrame(options.width, options.height, std::chrono::duration<double>(frame_start - previous_frame).count());
      ui::probe::beginFrame();
      if (show_panels) ui::drawPanels(views, edits, states, options.width, options.height);
      frame_rate.frame(frame_start);
      drawViewStatus(session, s.state, views.device.heading, docked.view_width, options.height, frame_rate);
      ui::drawPatientView(views.exercise, docked.view_width, static_cast<float>(options.height));
      placeView(*view_target, *frame);
      layer->endFrame();
      ui::probe::endFrame();
    }
    previous_frame = frame_start;
    glFlush();
    const auto age_ms = sampleAgeMs(s.state);  // at submission
    glFinish();
    stats.add(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count(), age_ms);
    // Capture frame k at (k + 1) / N of the run.
    if (captured < run.sheet_frames && elapsed_s >= seconds * (captured + 1) / (run.sheet_frames + 1)) {
      if (!layer) renderer.resolve(*view_target);
      sheet.push_back(layer ? frame->readPixels() : view_target->readPixels());
      ++captured;
    }
    session.apply(edits);  // between frames
  }
  if (session.connected()) session.pipeline().stop();
  if (!sheet.empty()) {
    gfx::writePng(run.sheet_file, gfx::contactSheet(sheet, 4));
    std::fprintf(stderr, "viewer: no display, so the run was rendered headless: %d frames -> %s\n", captured,
                 run.sheet_file.c_str());
  }
  return stats.finish();
}

FrameStats runViewerWindow(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
                           const ViewerRun& run) {
  gfx::Window window(options.width, options.height, "armtracker");
  gfx::Renderer renderer;
  // The patient's view's chime on a reached target (silent without an audio device).
  audio::ConfirmationSound sound;
  std::fprintf(stderr, "viewer: confirmation sound: %s\n", sound.status().c_str());
  std::optional<double> last_touch_t_s;
  ui::ImGuiLayer layer(window.handle());
  ui::PanelStates& states = session.panelStates();
  bool show_panels = run.panels;
  std::uint64_t exercise_sessions = 0;
  std::unique_ptr<view::ArmView> arm_view = std::make_unique<view::ArmView>(options.model_file, params.geometry, options.rig);
  bool right = params.geometry.side == ArmSide::kRight;
  gfx::OrbitCamera camera = cameraFor(*arm_view, options.camera, right);
  view::ArmViewOptions scene_options = options.scene;
  std::unique_ptr<gfx::RenderTarget> target;
  StatsCollector stats;
  FrameRate frame_rate;
  std::vector<pipeline::ArmState> scratch;
  std::string shader_error;
  const auto start = Clock::now();
  auto previous_frame = start;
  std::fprintf(stderr,
               "viewer: drag to orbit (left), pan (right); wheel zooms; 1 front, 2 side, 3 top, 4 three-quarter; T trails, G "
               "gizmo; Y yaw reset (arm in T-pose); P panels; Ctrl+plus / Ctrl+minus text size; shaders reload when saved; Esc quits\n");
  while (!window.shouldClose()) {
    const auto frame_start = Clock::now();
    if (run.seconds > 0.0 && std::chrono::duration<double>(frame_start - start).count() >= run.seconds) break;
    // input (the panels take the mouse and keys they are using)
    gfx::WindowInput input = window.poll();
    if (show_panels && layer.wantsMouse()) input.left_drag = input.right_drag = input.middle_drag = false, input.scroll_y = 0.0;
    if (show_panels && layer.wantsKeyboard()) input.keys.clear();
    if (input.left_drag) camera.orbit(static_cast<float>(-input.cursor_dx * 0.008), static_cast<float>(input.cursor_dy * 0.008));
    if (input.right_drag || input.middle_drag) {
      const float k = 0.0015f * camera.distance_m;
      camera.pan(static_cast<float>(-input.cursor_dx) * k, static_cast<float>(input.cursor_dy) * k);
    }
    if (input.scroll_y != 0.0) camera.zoom(static_cast<float>(std::pow(0.9, input.scroll_y)));
    bool yaw_reset_key = false;
    for (const gfx::KeyPress& key : input.keys) {
      applyTextSizeKey(key, states.layout);
      switch (key.ctrl ? 0 : key.key) {
        case GLFW_KEY_ESCAPE: window.requestClose(); break;
        case GLFW_KEY_1: camera.applyPreset(gfx::CameraPreset::kFront, right); break;
        case GLFW_KEY_2: camera.applyPreset(gfx::CameraPreset::kSide, right); break;
        case GLFW_KEY_3: camera.applyPreset(gfx::CameraPreset::kTop, right); break;
        case GLFW_KEY_4: camera.applyPreset(gfx::CameraPreset::kThreeQuarter, right); break;
        case GLFW_KEY_T: scene_options.trails = !scene_options.trails; break;
        case GLFW_KEY_G: scene_options.sensor_gizmo = !scene_options.sensor_gizmo; break;
        case GLFW_KEY_P: show_panels = !show_panels; break;
        case GLFW_KEY_Y: yaw_reset_key = true; break;
        default: break;
      }
    }
    if (const std::string error = renderer.reloadIfChanged(); error != shader_error) {
      shader_error = error;
      if (!error.empty()) std::fprintf(stderr, "viewer: shader reload failed, keeping the previous shaders:\n%s\n", error.c_str());
    }
    // newest tracker state → pose → scene, in the view beside the panels
    int width = 0, height = 0;
    window.framebufferSize(width, height);
    if (width <= 0 || height <= 0) {  // minimised
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      continue;
    }
    // ImGui lays out in window coordinates, which differ from pixels on a HiDPI screen.
    int window_width = width, window_height = height;
    glfwGetWindowSize(window.handle(), &window_width, &window_height);
    const ui::PanelViews& views = session.views();
    if (run.panels) followExerciseSessions(views.exercise, exercise_sessions, show_panels);
    const DockedLayout docked = dockedLayout(show_panels, states.layout, width, window_width, window_height);
    fitViewTarget(target, docked.view_width_px, height);
    if (!session.connected()) {  // disconnected from the device panel: the last pose stays
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (followArm(session, options, arm_view)) {
      right = session.geometry().side == ArmSide::kRight;
      camera = cameraFor(*arm_view, options.camera, right);
    }
    const TrackerSnapshot s = session.connected() ? snapshot(session.pipeline(), scene_options.trail_seconds, scratch)
                                                  : TrackerSnapshot{};
    gfx::FrameScene scene = arm_view->scene(s.now, s.history, camera, scene_options);
    addExercise(views.exercise, *arm_view, scene);
    renderer.draw(scene, *target);
    renderer.resolve(*target);
    // The resolved sRGB image goes to the window's framebuffer as it is, at its left.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glClearColor(0.06f, 0.06f, 0.06f, 1.0f);  // the panels' background, under their column
    glClear(GL_COLOR_BUFFER_BIT);
    target->blitTo(0, target->width(), target->height());
    // UI: the panels beside the view, the banner and status bar over it
    ui::PanelEdits edits;
    layer.setTextScale(states.layout.text_scale);
    layer.beginFrame(width, height, std::chrono::duration<double>(frame_start - previous_frame).count());
    ui::probe::beginFrame();
    if (show_panels) ui::drawPanels(views, edits, states, window_width, window_height);
    frame_rate.frame(frame_start);
    drawViewStatus(session, s.state, views.device.heading, docked.view_width, window_height, frame_rate);
    if (yaw_reset_key) edits.device.yaw_reset = true;  // as the Device tab's button
    ui::drawPatientView(views.exercise, docked.view_width, static_cast<float>(window_height));
    // A target reached since the last frame chimes once, with its "Well done!".
    if (const auto touch = views.exercise.progress.last_touch_t_s; touch && touch != last_touch_t_s) sound.play();
    last_touch_t_s = views.exercise.progress.last_touch_t_s;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    layer.endFrame();
    ui::probe::endFrame();
    previous_frame = frame_start;
    // present
    const auto age_ms = sampleAgeMs(s.state);  // at submission
    window.swapBuffers();
    stats.add(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count(), age_ms);
    session.apply(edits);  // between frames
  }
  if (session.connected()) session.pipeline().stop();
  return stats.finish();
}

}  // namespace armtracker::cli
