#pragma once
// Where on the floor the key light's shadow can fall. The shadow map is orthographic, so every
// caster's shadow lies along the light from the caster: the casters' extent across the light
// (points in the light's view, each already grown by its flesh margin), carried down the light
// to the floor plane and wrapped in their convex hull, then clipped to the square of floor
// that is drawn. Everywhere else on the floor the map holds no caster and the floor is
// unshadowed, which lets the renderer keep that part in a cached background and shade only
// this polygon each frame.
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace armtracker::gfx {

// world_from_light_view: the light's view (its -z along the light, orthographic);
// casters_light_xy: x, y in that view. The result is a convex polygon on y = floor_height_m,
// corners counter-clockwise seen from above, inside [floor_min_xz, floor_max_xz]; empty where
// no shadow reaches the square. A light that grazes the floor (shadows too long to bound) gives
// the whole square, so no shadow is ever left out.
std::vector<glm::vec3> shadowFootprintOnFloor(const glm::mat4& world_from_light_view, std::span<const glm::vec2> casters_light_xy,
                                              float floor_height_m, glm::vec2 floor_min_xz, glm::vec2 floor_max_xz);

}  // namespace armtracker::gfx
