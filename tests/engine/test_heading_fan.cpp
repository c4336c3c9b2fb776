// The heading fan (view/arm_view.hpp): the elbow turned about the vertical by ±2σ, drawn faint
// over the figure. Headless EGL, seen from above where the fan lies flat: it changes the pixels
// at the elbow and nowhere far from it, a wider std gives a wider fan, and no std draws none.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "armtracker/conventions.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/view/arm_view.hpp"
#include "gl_fixture.hpp"

using namespace armtracker;

namespace {

constexpr int kWidth = 640, kHeight = 360;

struct FanScene {
  test::GlFixture gl;
  gfx::Renderer renderer;
  view::ArmView arm_view{view::defaultModelPath(), ArmGeometry{}};
  gfx::OrbitCamera camera = [this] {
    auto c = arm_view.defaultCamera();
    c.applyPreset(gfx::CameraPreset::kTop, true);
    return c;
  }();

  gfx::Image8 render(double heading_std_rad, bool fan) {
    view::ArmPoseSample now;  // the T-pose: the upper arm level, so the fan is widest
    now.heading_std_rad = heading_std_rad;
    view::ArmViewOptions options;
    options.trails = false;
    options.sensor_gizmo = false;
    options.heading_fan = fan;
    gfx::RenderTarget target(kWidth, kHeight, 4);
    renderer.draw(arm_view.scene(now, {}, camera, options), target);
    renderer.resolve(target);
    return target.readPixels();
  }

  glm::ivec2 elbowPixel() const {
    const glm::vec4 clip = camera.clipFromWorld(static_cast<float>(kWidth) / kHeight) *
                           glm::vec4(arm_view.elbowWorld(view::ArmPoseSample{}), 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>(std::lround((ndc.x * 0.5f + 0.5f) * kWidth)),
            static_cast<int>(std::lround((0.5f - ndc.y * 0.5f) * kHeight))};
  }
};

struct Changed {
  int near_elbow = 0;   // within kNear px of the elbow's pixel
  int elsewhere = 0;    // farther than the fan can reach
};

// Pixels that differ from `off` by more than rounding (any channel by > 2 of 255).
Changed changedPixels(const gfx::Image8& off, const gfx::Image8& on, glm::ivec2 elbow, int near_px, int reach_px) {
  Changed c;
  for (int y = 0; y < off.height; ++y) {
    for (int x = 0; x < off.width; ++x) {
      const std::uint8_t *a = off.pixel(x, y), *b = on.pixel(x, y);
      const bool differs = std::abs(a[0] - b[0]) > 2 || std::abs(a[1] - b[1]) > 2 || std::abs(a[2] - b[2]) > 2;
      if (!differs) continue;
      const int d = std::max(std::abs(x - elbow.x), std::abs(y - elbow.y));
      if (d <= near_px) ++c.near_elbow;
      if (d > reach_px) ++c.elsewhere;
    }
  }
  return c;
}

}  // namespace

TEST_CASE("heading fan: on differs from off at the elbow, wider for a larger std, absent without a std") {
  FanScene scene;
  const gfx::Image8 off = scene.render(3.0 * kRadPerDeg, false);
  const gfx::Image8 narrow = scene.render(3.0 * kRadPerDeg, true);
  const gfx::Image8 wide = scene.render(9.0 * kRadPerDeg, true);
  const gfx::Image8 unknown = scene.render(std::numeric_limits<double>::quiet_NaN(), true);
  const glm::ivec2 elbow = scene.elbowPixel();
  // The fan's apex is the shoulder, so it reaches from there to the elbow's arc: the upper arm's
  // length on screen (about 70 px here) bounds it; the arc's ends lie within 20 px of the elbow.
  const glm::ivec2 shoulder = [&] {
    const glm::vec4 clip = scene.camera.clipFromWorld(static_cast<float>(kWidth) / kHeight) *
                           glm::vec4(scene.arm_view.shoulderWorld(), 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::ivec2(static_cast<int>(std::lround((ndc.x * 0.5f + 0.5f) * kWidth)),
                      static_cast<int>(std::lround((0.5f - ndc.y * 0.5f) * kHeight)));
  }();
  const int arm_px = std::max(std::abs(elbow.x - shoulder.x), std::abs(elbow.y - shoulder.y));
  REQUIRE(arm_px > 30);  // the view shows the arm large enough to measure
  const int reach_px = arm_px + 12;  // the arc past the elbow at ±18°, plus the edge's width
  const Changed n = changedPixels(off, narrow, elbow, 20, reach_px);
  const Changed w = changedPixels(off, wide, elbow, 20, reach_px);
  const Changed none = changedPixels(off, unknown, elbow, 20, reach_px);
  MESSAGE("upper arm " << arm_px << " px; changed near the elbow: +-6 deg " << n.near_elbow << ", +-18 deg " << w.near_elbow);
  CHECK(n.near_elbow > 20);
  // ±18° is three times ±6°: the fan's footprint near the elbow grows with it (the arc's width
  // there triples; at least doubled leaves room for the arm that already covers its middle).
  CHECK(w.near_elbow > 2 * n.near_elbow);
  CHECK(n.elsewhere == 0);
  CHECK(w.elsewhere == 0);
  CHECK(none.near_elbow == 0);
  CHECK(none.elsewhere == 0);
}
