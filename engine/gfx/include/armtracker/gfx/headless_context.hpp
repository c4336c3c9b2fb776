#pragma once
// A headless OpenGL 3.3 core context through EGL, with no display server at all: the EGL
// device platform first (how NVIDIA drivers offer headless GL; Mesa lists a software
// device), then Mesa's surfaceless platform. No default framebuffer: render into a Target.
#include <string>

namespace armtracker::gfx {

class HeadlessContext {
 public:
  HeadlessContext();  // throws GfxError saying which platforms were tried and why they failed
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // "EGL device (…)" or "EGL surfaceless"; and GL_RENDERER / GL_VERSION, for logs.
  const std::string& platform() const { return platform_; }
  std::string renderer() const;
  // A frame with no swap: submit() hands the queued commands to the driver (the moment a
  // window's swap would), finish() waits until they have run (a frame's time ends there).
  void submit() const;
  void finish() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
};

}  // namespace armtracker::gfx
