#include "armtracker/gfx/headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

#include "armtracker/gfx/gl.hpp"

namespace armtracker::gfx {
namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(code);
  }
}

// A core 3.3 context on an initialised display, made current with no surface; nullptr and a
// reason on failure.
EGLContext makeCoreContext(EGLDisplay display, std::string& why) {
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  const std::string ext = extensions ? extensions : "";
  if (ext.find("EGL_KHR_no_config_context") == std::string::npos ||
      ext.find("EGL_KHR_surfaceless_context") == std::string::npos) {
    why = "display lacks EGL_KHR_no_config_context / EGL_KHR_surfaceless_context";
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    why = "eglCreateContext(3.3 core): " + eglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    why = "eglMakeCurrent: " + eglErrorName(eglGetError());
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  return context;
}

}  // namespace

HeadlessContext::HeadlessContext() {
  std::string failures;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string client_ext = client ? client : "";
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) throw GfxError("EGL: eglGetPlatformDisplayEXT is not available");

  auto try_display = [&](EGLDisplay display, const std::string& name) {
    if (display == EGL_NO_DISPLAY) {
      failures += "\n  " + name + ": no display (" + eglErrorName(eglGetError()) + ")";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      failures += "\n  " + name + ": eglInitialize: " + eglErrorName(eglGetError());
      return false;
    }
    std::string why;
    EGLContext context = makeCoreContext(display, why);
    if (context == EGL_NO_CONTEXT) {
      failures += "\n  " + name + ": " + why;
      eglTerminate(display);
      return false;
    }
    display_ = display;
    context_ = context;
    platform_ = name;
    return true;
  };

  // 1. The device platform: each device in turn.
  if (client_ext.find("EGL_EXT_platform_device") != std::string::npos) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    if (query_devices && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
        if (try_display(display, "EGL device " + std::to_string(i))) return;
      }
    } else {
      failures += "\n  EGL device platform: no devices";
    }
  } else {
    failures += "\n  EGL device platform: EGL_EXT_platform_device not offered";
  }
  // 2. Mesa's surfaceless platform.
  if (client_ext.find("EGL_MESA_platform_surfaceless") != std::string::npos) {
    EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (try_display(display, "EGL surfaceless")) return;
  } else {
    failures += "\n  EGL surfaceless: EGL_MESA_platform_surfaceless not offered";
  }
  throw GfxError("no headless OpenGL 3.3 core context; tried:" + failures);
}

HeadlessContext::~HeadlessContext() {
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

std::string HeadlessContext::renderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

void HeadlessContext::submit() const { glFlush(); }
void HeadlessContext::finish() const { glFinish(); }

}  // namespace armtracker::gfx
