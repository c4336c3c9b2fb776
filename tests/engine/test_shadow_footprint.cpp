// The floor's shadow footprint (engine/gfx/shadow_footprint.hpp), the only part of the floor
// the renderer shades per frame: it must hold every point where a caster's shadow can fall,
// stay inside the floor's square, and be a convex polygon the right way round. No GL.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "armtracker/gfx/shadow_footprint.hpp"

using namespace armtracker;

namespace {

// Inside or on a convex polygon given counter-clockwise seen from above (y up).
bool inside(const std::vector<glm::vec3>& polygon, glm::vec3 p, float tolerance_m) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec3 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    // Seen from above, counter-clockwise: the inside is on the left of a -> b, where
    // cross((b - a), (p - a)).y > 0.
    const float side = glm::cross(b - a, p - a).y / std::max(glm::length(b - a), 1e-9f);
    if (side < -tolerance_m) return false;
  }
  return true;
}

glm::mat4 worldFromLight(glm::vec3 towards_light, glm::vec3 centre) {
  const glm::vec3 up = std::abs(towards_light.y) > 0.95f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::inverse(glm::lookAt(centre + 4.0f * towards_light, centre, up));
}

}  // namespace

TEST_CASE("shadow footprint: a light from straight above casts the casters' own outline") {
  const glm::mat4 world_from_light = worldFromLight({0, 1, 0}, {0, 1, 0});
  const std::vector<glm::vec2> casters = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}, {0.1f, 0.2f}};
  const auto polygon = gfx::shadowFootprintOnFloor(world_from_light, casters, 0.0f, {-6, -6}, {6, 6});
  REQUIRE(polygon.size() == 4);  // the interior point is not a corner
  float twice_area = 0.0f;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    CHECK(polygon[i].y == 0.0f);
    CHECK(std::abs(polygon[i].x) == doctest::Approx(0.5f));
    CHECK(std::abs(polygon[i].z) == doctest::Approx(0.5f));
    twice_area += glm::cross(polygon[i], polygon[(i + 1) % polygon.size()]).y;
  }
  CHECK(twice_area == doctest::Approx(2.0f));  // 1 m², counter-clockwise from above
}

TEST_CASE("shadow footprint: an oblique light's shadows all land inside, clipped to the floor") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const glm::vec3 towards_light = glm::normalize(glm::vec3(0.45f, 0.85f, 0.55f));
  const glm::vec3 centre(0.3f, 1.0f, -0.2f);
  const glm::mat4 world_from_light = worldFromLight(towards_light, centre);
  std::vector<glm::vec2> casters;
  for (int i = 0; i < 40; ++i) casters.emplace_back(0.8f * unit(rng), 0.9f * unit(rng));
  const float floor_y = 0.05f;
  for (const float half_side : {6.0f, 0.6f}) {  // the whole footprint, and one cut by the square
    const glm::vec2 lo(centre.x - half_side, centre.z - half_side), hi(centre.x + half_side, centre.z + half_side);
    const auto polygon = gfx::shadowFootprintOnFloor(world_from_light, casters, floor_y, lo, hi);
    REQUIRE(polygon.size() >= 3);
    for (const glm::vec3& p : polygon) {
      CHECK(p.y == floor_y);
      CHECK(p.x >= lo.x - 1e-5f);
      CHECK(p.x <= hi.x + 1e-5f);
      CHECK(p.z >= lo.y - 1e-5f);
      CHECK(p.z <= hi.y + 1e-5f);
    }
    // Any point of any caster, at any depth along the light, throws its shadow inside (where
    // it falls on the square at all): here convex mixes of the casters at random depths.
    const glm::vec3 along = glm::vec3(world_from_light * glm::vec4(0, 0, -1, 0));
    int outside = 0, on_square = 0;
    for (int i = 0; i < 2000; ++i) {
      const glm::vec2 a = casters[rng() % casters.size()], b = casters[rng() % casters.size()];
      const float t = 0.5f + 0.5f * unit(rng);
      const glm::vec3 caster(world_from_light * glm::vec4(a + t * (b - a), -4.0f + 2.0f * unit(rng), 1.0f));
      const glm::vec3 shadow = caster + along * ((floor_y - caster.y) / along.y);
      if (shadow.x < lo.x || shadow.x > hi.x || shadow.z < lo.y || shadow.z > hi.y) continue;
      ++on_square;
      outside += !inside(polygon, shadow, 1e-4f);
    }
    CHECK(on_square > 100);
    CHECK(outside == 0);
  }
}

TEST_CASE("shadow footprint: shadows off the square give nothing, a grazing light gives the whole square") {
  const glm::mat4 overhead = worldFromLight({0, 1, 0}, {20, 1, 0});
  const std::vector<glm::vec2> casters = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
  CHECK(gfx::shadowFootprintOnFloor(overhead, casters, 0.0f, {-6, -6}, {6, 6}).empty());
  const glm::mat4 grazing = worldFromLight(glm::normalize(glm::vec3(1.0f, 0.02f, 0.0f)), {0, 1, 0});
  const auto polygon = gfx::shadowFootprintOnFloor(grazing, casters, 0.0f, {-6, -6}, {6, 6});
  REQUIRE(polygon.size() == 4);
  for (const glm::vec3& p : polygon) CHECK(std::abs(p.x) + std::abs(p.z) == doctest::Approx(12.0f));
}
