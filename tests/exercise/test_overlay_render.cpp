// The exercise overlay drawn by the real renderer on headless EGL (Mesa): a target marker
// covers the pixels around its projected centre, and the path ribbon is drawn.
#include <doctest/doctest.h>

#include <cmath>

#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "engine/gl_fixture.hpp"
#include "exercise_overlay.hpp"

namespace ex = armtracker::exercise;
namespace gfx = armtracker::gfx;

TEST_CASE("overlay: markers and the exercise path are rendered where they are") {
  armtracker::test::GlFixture gl;
  gfx::Renderer renderer;
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kPathFollowing;
  ex::ExerciseSession session(config);
  ex::ExerciseOverlay overlay = session.overlay();
  REQUIRE(overlay.path_G_m.size() == 512);
  overlay.markers.push_back({Eigen::Vector3d(0.0, 0.3, 0.0), 0.05, Eigen::Vector4f(1.0f, 0.0f, 0.0f, 1.0f)});

  gfx::FrameScene scene;  // no model: floor, overlay and nothing else
  const glm::vec3 shoulder(0.0f, 1.4f, 0.0f);
  armtracker::cli::addExerciseOverlay(overlay, shoulder, scene);
  REQUIRE(scene.markers.size() == 1);
  REQUIRE(scene.trails.size() == 1);
  const glm::vec3 marker_world = scene.markers[0].position_world;
  // G's y (forward) is the model's +Z (tracker_frame.hpp).
  CHECK(marker_world.z == doctest::Approx(0.3f));
  scene.camera.target_world = marker_world;
  scene.camera.yaw_rad = 0.0f;
  scene.camera.pitch_rad = 0.0f;
  scene.camera.distance_m = 1.0f;
  const int w = 200, h = 150;
  gfx::RenderTarget target(w, h, 1);
  renderer.draw(scene, target);
  target.resolve();
  const gfx::Image8 image = target.readPixels();
  // The camera looks at the marker: its centre and a point 0.6 radii away are red.
  const auto red = [&](int x, int y) {
    const auto* p = image.pixel(x, y);
    return p[0] > 200 && p[1] < 60 && p[2] < 60;
  };
  CHECK(red(w / 2, h / 2));
  // 0.6 r at 1 m with a 0.70 rad vertical field of view: 0.03 / (2 tan 0.35) · 150 px ≈ 6 px.
  CHECK(red(w / 2 + 6, h / 2));
  CHECK_FALSE(red(w / 2 + 20, h / 2));
  // The blue path ribbon shows somewhere in the frame.
  int blue = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto* p = image.pixel(x, y);
      blue += (p[2] > 150 && p[2] > p[0] + 60) ? 1 : 0;
    }
  }
  CHECK(blue > 50);
}
