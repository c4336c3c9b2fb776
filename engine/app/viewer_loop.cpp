#include "viewer_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "armtracker/audio/confirmation_sound.hpp"
#include "armtracker/gfx/headless_context.hpp"
#include "armtracker/gfx/image_io.hpp"
#include "armtracker/gfx/window.hpp"
#include "viewer_frame.hpp"

namespace armtracker::cli {
namespace {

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

// Ctrl+plus, Ctrl+minus and Ctrl+0 set the text size, as in a browser.
void applyTextSizeKey(const gfx::KeyPress& key, ui::PanelLayout& layout) {
  if (!key.ctrl) return;
  switch (key.key) {
    case gfx::Key::kEqual: case gfx::Key::kKeypadAdd: layout.text_scale = ui::steppedTextScale(layout.text_scale, +1); break;
    case gfx::Key::kMinus: case gfx::Key::kKeypadSubtract: layout.text_scale = ui::steppedTextScale(layout.text_scale, -1); break;
    case gfx::Key::k0: case gfx::Key::kKeypad0: layout.text_scale = ui::steppedTextScale(layout.text_scale, 0); break;
    default: break;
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
  // With the panels, the view is placed beside them in `frame`, which the sheet captures.
  std::optional<ui::ImGuiLayer> layer;
  std::unique_ptr<gfx::RenderTarget> frame;
  if (run.panels) {
    layer.emplace();
    frame = std::make_unique<gfx::RenderTarget>(options.width, options.height, 1);
  }
  session.panelStates().select_tab = ui::PanelTab::kTuning;  // the sheet shows the live NIS plots
  ViewerFrame viewer(session, params, options, layer ? &*layer : nullptr, run.panels);
  std::fprintf(stderr, "viewer: headless (%s; %s), %dx%d, model %s (%zu triangles)\n", context.platform().c_str(),
               context.renderer().c_str(), options.width, options.height, options.model_file.c_str(),
               viewer.armView().triangleCount());
  const FrameSurface surface{frame.get(), options.width, options.height, options.width, options.height};
  StatsCollector stats;
  std::vector<gfx::Image8> sheet;
  const auto start = Clock::now();
  const double seconds = run.seconds > 0.0 ? run.seconds : 15.0;
  int captured = 0;
  while (true) {
    const auto frame_start = Clock::now();
    const double elapsed_s = std::chrono::duration<double>(frame_start - start).count();
    if (elapsed_s >= seconds || !session.connected() || session.pipeline().finished()) break;
    const ui::PanelEdits edits = viewer.draw(surface, frame_start);  // no input headless
    context.submit();
    const auto age_ms = viewer.sampleAgeMs();  // at submission
    context.finish();
    stats.add(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count(), age_ms);
    // Capture frame k at (k + 1) / N of the run.
    if (captured < run.sheet_frames && elapsed_s >= seconds * (captured + 1) / (run.sheet_frames + 1)) {
      sheet.push_back(frame ? frame->readPixels() : viewer.readView());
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
  // The patient's view's chime on a reached target (silent without an audio device).
  audio::ConfirmationSound sound;
  std::fprintf(stderr, "viewer: confirmation sound: %s\n", sound.status().c_str());
  std::optional<double> last_touch_t_s;
  ui::ImGuiLayer layer(window);
  ViewerFrame viewer(session, params, options, &layer, run.panels);
  ui::PanelStates& states = session.panelStates();
  StatsCollector stats;
  std::string shader_error;
  const auto start = Clock::now();
  std::fprintf(stderr,
               "viewer: drag to orbit (left), pan (right); wheel zooms; 1 front, 2 side, 3 top, 4 three-quarter; T trails, G "
               "gizmo; H heading fan; Y yaw reset (arm in T-pose); P panels; Ctrl+plus / Ctrl+minus text size; shaders reload when saved; Esc quits\n");
  while (!window.shouldClose()) {
    const auto frame_start = Clock::now();
    if (run.seconds > 0.0 && std::chrono::duration<double>(frame_start - start).count() >= run.seconds) break;
    // input (the panels take the mouse and keys they are using)
    gfx::WindowInput input = window.poll();
    if (viewer.showPanels() && layer.wantsMouse()) input.left_drag = input.right_drag = input.middle_drag = false, input.scroll_y = 0.0;
    if (viewer.showPanels() && layer.wantsKeyboard()) input.keys.clear();
    gfx::OrbitCamera& camera = viewer.camera();
    if (input.left_drag) camera.orbit(static_cast<float>(-input.cursor_dx * 0.008), static_cast<float>(input.cursor_dy * 0.008));
    if (input.right_drag || input.middle_drag) {
      const float k = 0.0015f * camera.distance_m;
      camera.pan(static_cast<float>(-input.cursor_dx) * k, static_cast<float>(input.cursor_dy) * k);
    }
    if (input.scroll_y != 0.0) camera.zoom(static_cast<float>(std::pow(0.9, input.scroll_y)));
    bool yaw_reset_key = false;
    view::ArmViewOptions& scene_options = viewer.sceneOptions();
    for (const gfx::KeyPress& key : input.keys) {
      applyTextSizeKey(key, states.layout);
      if (key.ctrl) continue;
      switch (key.key) {
        case gfx::Key::kEscape: window.requestClose(); break;
        case gfx::Key::k1: camera.applyPreset(gfx::CameraPreset::kFront, viewer.rightArm()); break;
        case gfx::Key::k2: camera.applyPreset(gfx::CameraPreset::kSide, viewer.rightArm()); break;
        case gfx::Key::k3: camera.applyPreset(gfx::CameraPreset::kTop, viewer.rightArm()); break;
        case gfx::Key::k4: camera.applyPreset(gfx::CameraPreset::kThreeQuarter, viewer.rightArm()); break;
        case gfx::Key::kT: scene_options.trails = !scene_options.trails; break;
        case gfx::Key::kG: scene_options.sensor_gizmo = !scene_options.sensor_gizmo; break;
        case gfx::Key::kH: scene_options.heading_fan = !scene_options.heading_fan; break;
        case gfx::Key::kP: viewer.togglePanels(); break;
        case gfx::Key::kY: yaw_reset_key = true; break;
        default: break;
      }
    }
    if (const std::string error = viewer.reloadShadersIfChanged(); error != shader_error) {
      shader_error = error;
      if (!error.empty()) std::fprintf(stderr, "viewer: shader reload failed, keeping the previous shaders:\n%s\n", error.c_str());
    }
    FrameSurface surface;
    window.framebufferSize(surface.width_px, surface.height_px);
    if (surface.width_px <= 0 || surface.height_px <= 0) {  // minimised
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      continue;
    }
    surface.ui_width = surface.width_px;
    surface.ui_height = surface.height_px;
    window.windowSize(surface.ui_width, surface.ui_height);
    if (!session.connected()) {  // disconnected from the device panel: the last pose stays
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ui::PanelEdits edits = viewer.draw(surface, frame_start);
    if (yaw_reset_key) edits.device.yaw_reset = true;  // as the Device tab's button
    // A target reached since the last frame chimes once, with its "Well done!".
    const auto touch_t_s = viewer.views().exercise.progress.last_touch_t_s;
    if (touch_t_s && touch_t_s != last_touch_t_s) sound.play();
    last_touch_t_s = touch_t_s;
    // present
    const auto age_ms = viewer.sampleAgeMs();  // at submission
    window.swapBuffers();
    stats.add(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count(), age_ms);
    session.apply(edits);  // between frames
  }
  if (session.connected()) session.pipeline().stop();
  return stats.finish();
}

}  // namespace armtracker::cli
