#pragma once
// A desktop window with an OpenGL 3.3 core context (GLFW; under X11, so Xvfb works too).
// Input is collected into a plain struct per frame so the frame loop, not callbacks, decides
// what it means (orbit, pan, zoom, presets); keys arrive as this project's Key, so GLFW's codes
// stay in here.
#include <string>
#include <vector>

struct GLFWwindow;

namespace armtracker::gfx {

// The keys the viewer acts on (docs/viewer.md, "The window"); any other is kOther.
enum class Key {
  kOther,
  kEscape,
  k0, k1, k2, k3, k4,
  kG, kH, kP, kT, kY,
  kEqual, kMinus,                           // the main keyboard's = (+ with Shift) and -
  kKeypad0, kKeypadAdd, kKeypadSubtract,
};

struct KeyPress {
  Key key = Key::kOther;
  bool ctrl = false;  // with Control held
};

struct WindowInput {
  double cursor_dx = 0.0, cursor_dy = 0.0;  // pixels since the previous frame
  double scroll_y = 0.0;                    // wheel steps since the previous frame
  bool left_drag = false, right_drag = false, middle_drag = false;
  std::vector<KeyPress> keys;  // pressed since the previous frame, in order (a slow frame loses none)
};

class Window {
 public:
  // Throws GfxError when there is no display or no 3.3 core context (the message says which).
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool shouldClose() const;
  void requestClose();
  // Polls events and returns what happened since the previous call.
  WindowInput poll();
  void swapBuffers();
  void framebufferSize(int& width, int& height) const;
  // In window coordinates (what ImGui lays out in), which differ from pixels on a HiDPI screen.
  void windowSize(int& width, int& height) const;
  GLFWwindow* handle() const { return window_; }  // for ImGui's GLFW backend (ui::ImGuiLayer)
  // Whether a window can be opened at all (a display is reachable), without opening one.
  static bool displayAvailable();

 private:
  GLFWwindow* window_ = nullptr;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool have_cursor_ = false;
};

}  // namespace armtracker::gfx
