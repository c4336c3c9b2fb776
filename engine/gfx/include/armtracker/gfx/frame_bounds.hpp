#pragma once
// What part of the screen a frame can touch, for the renderer's partial MSAA resolve: points
// whose convex hull holds everything drawn, and the pixel rectangle of their projection.
//
// A skinned vertex is Σ w_j M_j p with weights w_j >= 0 summing to 1: a convex combination of
// M_j p, each of which lies in joint j's box of the vertices it moves (mesh space), carried by
// M_j. So the hull of every joint's carried box holds the posed mesh, whatever the pose.
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "armtracker/assets/model.hpp"
#include "armtracker/gfx/render_target.hpp"

namespace armtracker::gfx {

struct JointBox {
  int joint = 0;  // index into the skin's joint list
  glm::vec3 min{0.0f}, max{0.0f};
};

struct SkinBounds {
  std::vector<JointBox> joint_boxes;  // one per joint that moves any vertex
  bool convex = true;  // false where a weight is negative or a vertex's sum is off 1 by > 1e-3
};

// As mesh.vert reads the attributes: a vertex without WEIGHTS_0 follows joint 0 alone.
SkinBounds skinBounds(const assets::Primitive& primitive);

// Appends the 8 corners of each joint box carried by world_from_model * joint_matrices[joint];
// false, appending nothing, where the bounds are not convex or a box names a joint at or past
// joint_count (joint_matrices beyond it are whatever the shader's block held).
bool addSkinnedCorners(const SkinBounds& bounds, const glm::mat4& world_from_model, const std::vector<glm::mat4>& joint_matrices,
                       std::size_t joint_count, std::vector<glm::vec3>& points_world);

// The 8 corners of a box carried by world_from_box.
void addBoxCorners(const glm::mat4& world_from_box, const glm::vec3& lo, const glm::vec3& hi, std::vector<glm::vec3>& points_world);

// The pixel rectangle that holds the projections of `points_world`, three pixels wider all
// round (MSAA edge coverage, rounding), clamped to the target; empty for no points. None when
// a point is at or behind the camera's plane, where a triangle's projection is no longer
// inside its corners' projections.
std::optional<PixelRect> screenRegion(const std::vector<glm::vec3>& points_world, const glm::mat4& clip_from_world, int width,
                                      int height);

}  // namespace armtracker::gfx
