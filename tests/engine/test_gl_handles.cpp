// GL objects behind handles (gl_handles.hpp): a handle deletes its object, a moved one hands it
// on, and a Renderer whose constructor throws after making its buffers, vertex arrays,
// textures and framebuffers leaves none of them alive.
#include <doctest/doctest.h>

#include <filesystem>

#include "armtracker/gfx/gl_handles.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "gl_fixture.hpp"

using namespace armtracker::gfx;

namespace {

// The objects of each kind alive in the context, counted by name: every name from 1 to well
// past the newest one the driver handed out.
struct LiveObjects {
  int buffers = 0, vertex_arrays = 0, textures = 0, renderbuffers = 0, framebuffers = 0;
  bool operator==(const LiveObjects&) const = default;
};

// One past the last name to look at: well past the newest name the driver hands out now.
template <class Handle>
GLuint nameBound() {
  return Handle::generate().id() + 256;
}

template <class Handle>
int count(GLboolean (*is_object)(GLuint)) {
  const GLuint bound = nameBound<Handle>();
  int live = 0;
  for (GLuint n = 1; n < bound; ++n) live += is_object(n) ? 1 : 0;
  return live;
}

LiveObjects liveObjects() {
  return {count<GlBuffer>(glIsBuffer), count<GlVertexArray>(glIsVertexArray), count<GlTexture>(glIsTexture),
          count<GlRenderbuffer>(glIsRenderbuffer), count<GlFramebuffer>(glIsFramebuffer)};
}

}  // namespace

TEST_CASE("a GL handle deletes its object once, and a moved handle hands it on") {
  armtracker::test::GlFixture gl;
  GlBuffer buffer = GlBuffer::generate();
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());  // a name becomes an object when first bound
  const GLuint name = buffer.id();
  REQUIRE(glIsBuffer(name));
  GlBuffer owner = std::move(buffer);
  CHECK(owner.id() == name);
  CHECK(buffer.id() == 0);  // a moved-from handle is empty, as stated
  buffer.reset();           // owns nothing: deletes nothing
  CHECK(glIsBuffer(name));
  owner = GlBuffer();
  CHECK_FALSE(glIsBuffer(name));
}

TEST_CASE("a Renderer that fails to load its shaders frees the GL objects it had made") {
  armtracker::test::GlFixture gl;
  const LiveObjects before = liveObjects();
  {
    const Renderer renderer;  // the count sees what a renderer makes
    const LiveObjects with_renderer = liveObjects();
    CHECK(with_renderer.buffers > before.buffers);
    CHECK(with_renderer.vertex_arrays > before.vertex_arrays);
    CHECK(with_renderer.textures > before.textures);
    CHECK(with_renderer.framebuffers > before.framebuffers);
  }
  CHECK(liveObjects() == before);
  // No shaders there: the programs, loaded after the renderer's buffers, vertex arrays, shadow
  // map and its framebuffer, fail to load.
  const auto empty_dir = std::filesystem::temp_directory_path() / "armtracker_no_shaders";
  std::filesystem::create_directories(empty_dir);
  CHECK_THROWS_AS(Renderer{empty_dir}, GfxError);
  CHECK(liveObjects() == before);
}
