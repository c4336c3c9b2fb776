// The shadow map's box (Renderer::keyLight) is fitted to what casts shadows: a
// rigid mesh whose node sits at its foot must still shadow the floor with all of its height.
// The floor's unshadowed part is a cached background: it must follow every change of camera,
// lights and target, frame for frame the same as a renderer drawing it afresh, and the
// renderer's partial resolve over it must give every pixel a full resolve gives.
#include <doctest/doctest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "armtracker/assets/model.hpp"
#include "armtracker/gfx/gpu_model.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "gl_fixture.hpp"

using namespace armtracker;

namespace {

// A rigid 0.2 x 1.8 x 0.2 m pillar standing on the origin; its only node is at its foot.
assets::Model pillarModel() {
  assets::Model model;
  model.name = "pillar";
  model.nodes.resize(1);
  model.nodes[0].name = "pillar";
  model.nodes[0].mesh = 0;
  model.scene_roots = {0};
  model.materials.emplace_back();
  assets::Primitive p;
  p.material = 0;
  const glm::vec3 lo(-0.1f, 0.0f, -0.1f), hi(0.1f, 1.8f, 0.1f);
  // Six faces, four vertices each, wound counter-clockwise seen from outside.
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      const glm::vec3 unit = n + c.x * u + c.y * v;  // a corner of the [-1, 1]^3 cube
      p.positions.push_back(lo + (unit * 0.5f + 0.5f) * (hi - lo));
      p.normals.push_back(n);
    }
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  model.meshes.push_back({"pillar", {p}});
  return model;
}

float meanLuminance(const gfx::Image8& image, glm::ivec2 centre, int radius) {
  float sum = 0.0f;
  int n = 0;
  for (int y = centre.y - radius; y <= centre.y + radius; ++y) {
    for (int x = centre.x - radius; x <= centre.x + radius; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const std::uint8_t* px = image.pixel(x, y);
      sum += 0.2126f * px[0] + 0.7152f * px[1] + 0.0722f * px[2];
      ++n;
    }
  }
  return n > 0 ? sum / static_cast<float>(n) : 0.0f;
}

// The pillar on its node at the origin, seen from above at `pitch_rad`.
gfx::FrameScene pillarScene(const assets::Model& model, const gfx::GpuModel& gpu, float pitch_rad) {
  gfx::FrameScene scene;
  scene.model = &model;
  scene.gpu_model = &gpu;
  scene.node_globals = {glm::mat4(1.0f)};
  scene.camera.target_world = {-0.3f, 0.4f, -0.4f};
  scene.camera.pitch_rad = pitch_rad;
  scene.camera.distance_m = 4.5f;
  return scene;
}

}  // namespace

TEST_CASE("a rigid mesh shadows the floor with all its height, not only near its node") {
  test::GlFixture gl;
  gfx::Renderer renderer;
  const assets::Model model = pillarModel();
  const gfx::GpuModel gpu(model);
  const gfx::FrameScene scene = pillarScene(model, gpu, 0.8f);
  const int width = 320, height = 240;
  gfx::RenderTarget target(width, height, 4);
  renderer.draw(scene, target);
  target.resolve();
  const gfx::Image8 image = target.readPixels();
  const glm::mat4 clip_from_world = scene.camera.clipFromWorld(static_cast<float>(width) / static_cast<float>(height));
  const auto project = [&](glm::vec3 world) {
    const glm::vec4 clip = clip_from_world * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::ivec2(static_cast<int>((ndc.x * 0.5f + 0.5f) * width), static_cast<int>((0.5f - ndc.y * 0.5f) * height));
  };
  // Where the key light puts the shadow of the pillar's point at 1.5 m (1.2 m beyond any
  // margin around its node), and the floor as far from the pillar on the other side.
  const glm::vec3 key = scene.lights.key_direction;
  const glm::vec3 shadow = glm::vec3(0.0f, 1.5f, 0.0f) - key * (1.5f / key.y);
  const glm::vec3 lit(-shadow.x, 0.0f, shadow.z);
  const float in_shadow = meanLuminance(image, project(shadow), 2), beside = meanLuminance(image, project(lit), 2);
  MESSAGE("floor luminance in the pillar's far shadow " << in_shadow << ", beside it " << beside << " (of 255)");
  CHECK(in_shadow < 0.7f * beside);
}

TEST_CASE("the cached floor background follows camera, lights and target: the same frames as a fresh renderer, fully resolved") {
  test::GlFixture gl;
  const assets::Model model = pillarModel();
  const gfx::GpuModel gpu(model);
  gfx::FrameScene scene = pillarScene(model, gpu, 0.6f);
  gfx::Renderer cached;
  // The cached renderer resolves its own way (only what changed, over the background); the
  // fresh one resolves every pixel.
  const auto frame = [&](gfx::Renderer& renderer, const gfx::RenderTarget& target, bool partial) {
    renderer.draw(scene, target);
    if (partial) renderer.resolve(target); else target.resolve();
    return target.readPixels().rgba;
  };
  gfx::RenderTarget small(160, 120, 4), large(200, 150, 4);
  std::vector<std::uint8_t> previous;
  const auto check = [&](const char* change, const gfx::RenderTarget& target) {
    INFO(change);
    // The frame after a change redraws the background (and resolves whole); the next one,
    // unchanged, resolves only its rectangle over the background resolved once.
    const auto image = frame(cached, target, true);
    CHECK(image == frame(cached, target, true));
    gfx::Renderer fresh;
    CHECK(image == frame(fresh, target, false));
    CHECK(image != previous);  // the change is visible, so a stale background would show
    previous = image;
  };
  check("first frame", small);
  scene.camera.yaw_rad += 0.3f;
  check("camera orbits", small);
  scene.camera.target_world.x += 0.2f;
  check("camera pans", small);
  scene.lights.key_direction = glm::normalize(glm::vec3(-0.4f, 0.8f, 0.45f));
  check("key light moves", small);
  scene.lights.background = {0.2f, 0.05f, 0.05f};
  check("background colour", small);
  check("another target size", large);
  scene.node_globals = {glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, 0.0f, 0.0f))};
  check("only the caster moves: its shadow moves with it", large);
  scene.camera.pitch_rad = -0.3f;  // below the floor: drawn last, depth-tested, no cache
  check("camera below the floor", large);
  scene.camera.pitch_rad = 0.6f;
  check("and back above", large);
}
