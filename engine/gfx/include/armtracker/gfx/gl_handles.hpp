#pragma once
// OpenGL objects owned by move-only handles that delete them in their destructor, so a class
// holding them frees what it made even when its constructor throws halfway (a framebuffer
// found incomplete, a shader that does not compile). The context that made an object must be
// current when its handle is destroyed, as for every GL call.
#include <utility>

#include "armtracker/gfx/gl.hpp"

namespace armtracker::gfx {

template <class Kind>
class GlHandle {
 public:
  GlHandle() = default;  // owns nothing (name 0)
  explicit GlHandle(GLuint adopted) : id_(adopted) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;

  // A new object's name (glGen*), for the kinds that have one.
  static GlHandle generate() { return GlHandle(Kind::generate()); }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Kind::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace gl_kind {
struct Buffer {
  static GLuint generate() { GLuint id = 0; glGenBuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArray {
  static GLuint generate() { GLuint id = 0; glGenVertexArrays(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct Texture {
  static GLuint generate() { GLuint id = 0; glGenTextures(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct Renderbuffer {
  static GLuint generate() { GLuint id = 0; glGenRenderbuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct Framebuffer {
  static GLuint generate() { GLuint id = 0; glGenFramebuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
// Programs and shaders are made by glCreateProgram / glCreateShader(stage) and adopted.
struct Program {
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct Shader {
  static void destroy(GLuint id) { glDeleteShader(id); }
};
}  // namespace gl_kind

using GlBuffer = GlHandle<gl_kind::Buffer>;
using GlVertexArray = GlHandle<gl_kind::VertexArray>;
using GlTexture = GlHandle<gl_kind::Texture>;
using GlRenderbuffer = GlHandle<gl_kind::Renderbuffer>;
using GlFramebuffer = GlHandle<gl_kind::Framebuffer>;
using GlProgram = GlHandle<gl_kind::Program>;
using GlShader = GlHandle<gl_kind::Shader>;

}  // namespace armtracker::gfx
