#include "armtracker/gfx/frame_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace armtracker::gfx {

SkinBounds skinBounds(const assets::Primitive& primitive) {
  SkinBounds bounds;
  std::vector<int> box_of_joint;  // joint -> index into joint_boxes, -1 none yet
  for (std::size_t i = 0; i < primitive.positions.size(); ++i) {
    const glm::vec4 w = i < primitive.weights0.size() ? primitive.weights0[i] : glm::vec4(1, 0, 0, 0);
    const glm::u16vec4 j = i < primitive.joints0.size() ? primitive.joints0[i] : glm::u16vec4(0);
    const glm::vec3& p = primitive.positions[i];
    if (std::abs(w.x + w.y + w.z + w.w - 1.0f) > 1e-3f) bounds.convex = false;
    for (int k = 0; k < 4; ++k) {
      if (w[k] < 0.0f) bounds.convex = false;
      if (w[k] <= 0.0f) continue;
      const int joint = j[k];
      if (static_cast<std::size_t>(joint) >= box_of_joint.size()) box_of_joint.resize(joint + 1, -1);
      if (box_of_joint[joint] < 0) {
        box_of_joint[joint] = static_cast<int>(bounds.joint_boxes.size());
        bounds.joint_boxes.push_back({joint, p, p});
      }
      JointBox& box = bounds.joint_boxes[box_of_joint[joint]];
      box.min = glm::min(box.min, p);
      box.max = glm::max(box.max, p);
    }
  }
  return bounds;
}

void addBoxCorners(const glm::mat4& world_from_box, const glm::vec3& lo, const glm::vec3& hi, std::vector<glm::vec3>& points_world) {
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    points_world.emplace_back(world_from_box * glm::vec4(p, 1.0f));
  }
}

bool addSkinnedCorners(const SkinBounds& bounds, const glm::mat4& world_from_model, const std::vector<glm::mat4>& joint_matrices,
                       std::size_t joint_count, std::vector<glm::vec3>& points_world) {
  if (!bounds.convex) return false;
  const std::size_t usable = std::min(joint_count, joint_matrices.size());
  for (const JointBox& box : bounds.joint_boxes) {
    if (static_cast<std::size_t>(box.joint) >= usable) return false;
  }
  for (const JointBox& box : bounds.joint_boxes) {
    addBoxCorners(world_from_model * joint_matrices[box.joint], box.min, box.max, points_world);
  }
  return true;
}

std::optional<PixelRect> screenRegion(const std::vector<glm::vec3>& points_world, const glm::mat4& clip_from_world, int width,
                                      int height) {
  if (points_world.empty()) return PixelRect{};
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : points_world) {
    const glm::vec4 clip = clip_from_world * glm::vec4(p, 1.0f);
    if (!(clip.w > 1e-5f)) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  if (!std::isfinite(lo.x) || !std::isfinite(lo.y) || !std::isfinite(hi.x) || !std::isfinite(hi.y)) return std::nullopt;
  const auto pixel = [](float ndc, int size, float margin) {
    const float px = (ndc * 0.5f + 0.5f) * static_cast<float>(size) + margin;
    return static_cast<int>(std::clamp(px, 0.0f, static_cast<float>(size)));
  };
  return PixelRect{pixel(lo.x, width, -3.0f), pixel(lo.y, height, -3.0f), pixel(hi.x, width, 3.0f), pixel(hi.y, height, 3.0f)};
}

}  // namespace armtracker::gfx
