// The partial resolve's bounds (engine/gfx/frame_bounds.hpp), without GL: whatever the pose,
// every vertex skinned by the CPU reference (assets/skinning) lies in the hull of the joint
// boxes' carried corners; and the pixel rectangle of projected points.
#include <doctest/doctest.h>

#include <filesystem>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/assets/skinning.hpp"
#include "armtracker/gfx/frame_bounds.hpp"
#include "tube_model.hpp"

using namespace armtracker;

namespace {

// Every joint of every skin turned at random (fixed seed): far wilder than any arm pose. A
// point in the hull of the corners projects, on any direction, between the corners' extremes;
// checked on 64 random directions. Returns the number of vertex poses checked.
std::size_t checkSkinnedVerticesInsideBounds(const assets::Model& model, int poses) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<glm::vec3> directions;
  for (int i = 0; i < 64; ++i) directions.push_back(glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f));
  std::size_t checked = 0;
  int outside = 0, unbounded = 0;
  for (int p = 0; p < poses; ++p) {
    auto pose = model.restPose();
    for (const auto& skin : model.skins) {
      for (int joint : skin.joints) {
        pose[joint].rotation = glm::normalize(glm::quat(1.5f + unit(rng), unit(rng), unit(rng), unit(rng)));
      }
    }
    const auto globals = model.globalTransforms(pose);
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      const auto& node = model.nodes[n];
      if (node.mesh < 0 || node.skin < 0) continue;
      const auto joints = assets::jointMatrices(model, node.skin, globals);
      for (const auto& primitive : model.meshes[node.mesh].primitives) {
        if (primitive.joints0.empty()) continue;
        const gfx::SkinBounds bounds = gfx::skinBounds(primitive);
        std::vector<glm::vec3> corners;
        if (!gfx::addSkinnedCorners(bounds, glm::mat4(1.0f), joints, joints.size(), corners)) {
          ++unbounded;
          continue;
        }
        const auto skinned = assets::skinPrimitive(primitive, joints);
        for (const glm::vec3& d : directions) {
          float lo = INFINITY, hi = -INFINITY;
          for (const glm::vec3& c : corners) {
            lo = std::min(lo, glm::dot(c, d));
            hi = std::max(hi, glm::dot(c, d));
          }
          for (const glm::vec3& v : skinned.positions) outside += glm::dot(v, d) < lo - 1e-5f || glm::dot(v, d) > hi + 1e-5f;
        }
        checked += skinned.positions.size();
      }
    }
  }
  CHECK(unbounded == 0);
  CHECK(outside == 0);
  return checked;
}

}  // namespace

TEST_CASE("frame bounds: skinned vertices stay inside their joints' carried boxes in any pose") {
  CHECK(checkSkinnedVerticesInsideBounds(test::makeTubeModel(), 20) > 0);
  const std::filesystem::path human = std::filesystem::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "human.glb";
  CHECK(checkSkinnedVerticesInsideBounds(assets::loadGltf(human), 5) > 0);
  for (const char* name : {"CesiumMan/CesiumMan.gltf", "RiggedFigure/RiggedFigure.gltf"}) {
    const std::filesystem::path file = std::filesystem::path(ARMTRACKER_SHARED_DIR) / "data" / "models" / name;
    if (!std::filesystem::exists(file)) {
      MESSAGE("skipped: " << file << " is absent (the shared data is not on this machine)");
      continue;
    }
    CHECK(checkSkinnedVerticesInsideBounds(assets::loadGltf(file), 5) > 0);
  }
}

TEST_CASE("frame bounds: weights that are not a convex combination give no bound") {
  assets::Primitive p;
  p.positions = {{0, 0, 0}, {1, 0, 0}};
  p.joints0 = {{0, 1, 0, 0}, {0, 1, 0, 0}};
  p.weights0 = {{0.5f, 0.5f, 0, 0}, {1.2f, -0.2f, 0, 0}};
  CHECK_FALSE(gfx::skinBounds(p).convex);
  p.weights0[1] = {0.7f, 0.2f, 0, 0};  // sums to 0.9
  CHECK_FALSE(gfx::skinBounds(p).convex);
  p.weights0[1] = {0.75f, 0.25f, 0, 0};
  const gfx::SkinBounds bounds = gfx::skinBounds(p);
  CHECK(bounds.convex);
  CHECK(bounds.joint_boxes.size() == 2);
  std::vector<glm::vec3> corners;
  // A box naming a joint past the frame's matrices has no bound.
  CHECK_FALSE(gfx::addSkinnedCorners(bounds, glm::mat4(1.0f), {glm::mat4(1.0f)}, 128, corners));
  CHECK(gfx::addSkinnedCorners(bounds, glm::mat4(1.0f), {glm::mat4(1.0f), glm::mat4(1.0f)}, 128, corners));
  CHECK(corners.size() == 16);
}

TEST_CASE("frame bounds: the screen rectangle holds the projected points, none behind the camera") {
  const glm::mat4 clip_from_world =
      glm::perspective(0.8f, 2.0f, 0.1f, 50.0f) * glm::lookAt(glm::vec3(0, 1, 5), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
  const int width = 400, height = 200;
  CHECK(gfx::screenRegion({}, clip_from_world, width, height)->x1 == 0);
  const std::vector<glm::vec3> points = {{-0.5f, 0.5f, 0}, {0.3f, 1.4f, -1}, {0.1f, 1.0f, 1}};
  const auto rect = gfx::screenRegion(points, clip_from_world, width, height);
  REQUIRE(rect.has_value());
  for (const glm::vec3& p : points) {
    const glm::vec4 clip = clip_from_world * glm::vec4(p, 1.0f);
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * width, y = (clip.y / clip.w * 0.5f + 0.5f) * height;
    CHECK(x >= static_cast<float>(rect->x0) + 2.0f);  // with its margin of pixels
    CHECK(x <= static_cast<float>(rect->x1) - 2.0f);
    CHECK(y >= static_cast<float>(rect->y0) + 2.0f);
    CHECK(y <= static_cast<float>(rect->y1) - 2.0f);
  }
  CHECK(rect->x1 - rect->x0 < width / 2);  // not the whole frame
  // Off the frame: clamped to it.
  const auto clamped = gfx::screenRegion({{-40.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}, clip_from_world, width, height);
  REQUIRE(clamped.has_value());
  CHECK(clamped->x0 == 0);
  CHECK(clamped->x1 <= width);
  // A point behind the camera: no rectangle can be trusted.
  CHECK_FALSE(gfx::screenRegion({{0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 8.0f}}, clip_from_world, width, height).has_value());
}
