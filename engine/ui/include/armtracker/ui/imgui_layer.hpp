#pragma once
// Dear ImGui on the current OpenGL context, for the window (GLFW input + OpenGL 3 renderer
// backends) and for the headless EGL path (the renderer backend only, the display size set by
// hand and no input, so a frame's pixels depend only on what was drawn: screenshot tests).
// One layer per context; it owns ImGui's context. Never writes imgui.ini.
//
// Text is DejaVu Sans (Debian's fonts-dejavu-core, found when the project is configured) at
// 15 px times the text scale, rasterised at that size so it stays sharp; the spacing scales
// with it. Without the font file, ImGui's built-in font at 13 px times the scale (said once on
// stderr).
#include <imgui.h>

namespace armtracker::gfx {
class Window;
}

namespace armtracker::ui {

// A second DejaVu Sans, rasterised at kDisplayFontPx whatever the text scale, for large text
// (the patient's view): drawn at or below that size it stays sharp. nullptr without the font
// file (then the UI font is scaled up instead).
inline constexpr float kDisplayFontPx = 72.0f;
ImFont* displayFont();

class ImGuiLayer {
 public:
  ImGuiLayer();                             // headless
  explicit ImGuiLayer(const gfx::Window& window);  // a window: input through GLFW's callbacks
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // The text scale of the frames that follow (PanelLayout::text_scale); the fonts are remade
  // at the next beginFrame() when it changed.
  void setTextScale(float scale) { wanted_scale_ = scale; }
  // Starts a frame of this size in pixels; dt_s is the time since the previous one (headless:
  // a fixed step keeps animations deterministic).
  void beginFrame(int width, int height, double dt_s);
  // Renders the frame into the framebuffer that is bound now, with GL_FRAMEBUFFER_SRGB off
  // (ImGui's colours are sRGB already; the previous setting is restored).
  void endFrame();
  // Whether ImGui wants the mouse / keyboard this frame (the viewer then leaves the camera alone).
  bool wantsMouse() const;
  bool wantsKeyboard() const;

 private:
  void applyTextScale();

  bool window_ = false;
  ImGuiStyle base_style_;      // the unscaled style, scaled afresh at each text scale
  float wanted_scale_ = 1.0f;
  float applied_scale_ = 0.0f;  // 0: no fonts made yet
};

}  // namespace armtracker::ui
