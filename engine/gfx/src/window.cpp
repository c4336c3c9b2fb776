#include "armtracker/gfx/window.hpp"

#include <cstdlib>

#include "armtracker/gfx/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace armtracker::gfx {
namespace {

std::string glfwLastError() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  return code == GLFW_NO_ERROR ? "no GLFW error reported" : (description ? description : "GLFW error " + std::to_string(code));
}

Key fromGlfw(int key) {
  switch (key) {
    case GLFW_KEY_ESCAPE: return Key::kEscape;
    case GLFW_KEY_0: return Key::k0;
    case GLFW_KEY_1: return Key::k1;
    case GLFW_KEY_2: return Key::k2;
    case GLFW_KEY_3: return Key::k3;
    case GLFW_KEY_4: return Key::k4;
    case GLFW_KEY_G: return Key::kG;
    case GLFW_KEY_H: return Key::kH;
    case GLFW_KEY_P: return Key::kP;
    case GLFW_KEY_T: return Key::kT;
    case GLFW_KEY_Y: return Key::kY;
    case GLFW_KEY_EQUAL: return Key::kEqual;
    case GLFW_KEY_MINUS: return Key::kMinus;
    case GLFW_KEY_KP_0: return Key::kKeypad0;
    case GLFW_KEY_KP_ADD: return Key::kKeypadAdd;
    case GLFW_KEY_KP_SUBTRACT: return Key::kKeypadSubtract;
    default: return Key::kOther;
  }
}

struct ScrollAccumulator {
  double y = 0.0;
  std::vector<KeyPress> keys;
};

}  // namespace

bool Window::displayAvailable() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (display && *display) || (wayland && *wayland);
}

Window::Window(int width, int height, const std::string& title) {
  if (!glfwInit()) throw GfxError("window: glfwInit failed (" + glfwLastError() + "); is a display (DISPLAY) reachable?");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = glfwLastError();
    glfwTerminate();
    throw GfxError("window: no OpenGL 3.3 core window " + std::to_string(width) + "x" + std::to_string(height) + ": " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  auto* accumulator = new ScrollAccumulator();
  glfwSetWindowUserPointer(window_, accumulator);
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    static_cast<ScrollAccumulator*>(glfwGetWindowUserPointer(w))->y += dy;
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    static_cast<ScrollAccumulator*>(glfwGetWindowUserPointer(w))->keys.push_back({fromGlfw(key), (mods & GLFW_MOD_CONTROL) != 0});
  });
}

Window::~Window() {
  delete static_cast<ScrollAccumulator*>(glfwGetWindowUserPointer(window_));
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void Window::windowSize(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }

WindowInput Window::poll() {
  auto* accumulator = static_cast<ScrollAccumulator*>(glfwGetWindowUserPointer(window_));
  accumulator->y = 0.0;
  accumulator->keys.clear();
  glfwPollEvents();
  WindowInput input;
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  if (have_cursor_) {
    input.cursor_dx = x - last_x_;
    input.cursor_dy = y - last_y_;
  }
  last_x_ = x;
  last_y_ = y;
  have_cursor_ = true;
  input.left_drag = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  input.right_drag = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  input.middle_drag = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  input.scroll_y = accumulator->y;
  input.keys = accumulator->keys;
  return input;
}

}  // namespace armtracker::gfx
