#include "armtracker/gfx/shadow_footprint.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace armtracker::gfx {
namespace {

float cross(glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Andrew's monotone chain; counter-clockwise in (x, z) as plotted with z up.
std::vector<glm::vec2> convexHull(std::vector<glm::vec2> points) {
  std::sort(points.begin(), points.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  std::vector<glm::vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const glm::vec2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0f) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0f) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Sutherland-Hodgman against one half-plane a . p <= b of the xz plane.
std::vector<glm::vec2> clipAgainst(const std::vector<glm::vec2>& polygon, glm::vec2 a, float b) {
  std::vector<glm::vec2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
    const float dp = glm::dot(a, p) - b, dq = glm::dot(a, q) - b;
    if (dp <= 0.0f) out.push_back(p);
    if ((dp < 0.0f && dq > 0.0f) || (dp > 0.0f && dq < 0.0f)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

// Counter-clockwise seen from above (+y looking down, x right) is clockwise in (x, z) plotted
// with z up, so the polygon is reversed on the way out.
std::vector<glm::vec3> onFloor(const std::vector<glm::vec2>& polygon_xz, float floor_height_m) {
  std::vector<glm::vec3> out;
  out.reserve(polygon_xz.size());
  for (auto p = polygon_xz.rbegin(); p != polygon_xz.rend(); ++p) out.emplace_back(p->x, floor_height_m, p->y);
  return out;
}

}  // namespace

std::vector<glm::vec3> shadowFootprintOnFloor(const glm::mat4& world_from_light_view, std::span<const glm::vec2> casters_light_xy,
                                              float floor_height_m, glm::vec2 floor_min_xz, glm::vec2 floor_max_xz) {
  const std::vector<glm::vec2> square = {floor_min_xz, {floor_max_xz.x, floor_min_xz.y}, floor_max_xz,
                                         {floor_min_xz.x, floor_max_xz.y}};
  const glm::vec3 along = glm::vec3(world_from_light_view * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
  // Within ~3 degrees of grazing, shadows run off far beyond any floor drawn.
  if (std::abs(along.y) < 0.05f * glm::length(along)) return onFloor(square, floor_height_m);
  std::vector<glm::vec2> shadow;
  shadow.reserve(casters_light_xy.size());
  for (const glm::vec2& c : casters_light_xy) {
    const glm::vec3 a(world_from_light_view * glm::vec4(c, 0.0f, 1.0f));
    const glm::vec3 hit = a + along * ((floor_height_m - a.y) / along.y);
    shadow.emplace_back(hit.x, hit.z);
  }
  std::vector<glm::vec2> polygon = convexHull(shadow);
  if (polygon.size() < 3) return {};
  polygon = clipAgainst(polygon, {-1.0f, 0.0f}, -floor_min_xz.x);
  polygon = clipAgainst(polygon, {1.0f, 0.0f}, floor_max_xz.x);
  polygon = clipAgainst(polygon, {0.0f, -1.0f}, -floor_min_xz.y);
  polygon = clipAgainst(polygon, {0.0f, 1.0f}, floor_max_xz.y);
  if (polygon.size() < 3) return {};
  return onFloor(polygon, floor_height_m);
}

}  // namespace armtracker::gfx
