#pragma once
// Skin weights from the bones' own distance fields: each joint's weight falls off smoothly
// with how much farther the vertex is from that joint's primitives than from the nearest
// joint's, (1 − t)³ with t = (d_joint − d_nearest) / falloff_joint, zero beyond. So
// a vertex deep in one segment follows that bone alone, and one near a joint blends the two
// segments that meet there, with weights that vary continuously over the surface.
#include <array>
#include <vector>

namespace armtracker::model {

struct VertexInfluences {
  std::array<int, 4> joint{0, 0, 0, 0};  // indices into the joint list; unused slots 0
  std::array<float, 4> weight{1.0f, 0.0f, 0.0f, 0.0f};  // descending, sum 1, unused slots 0
};

// joint_distance_m: per joint, the distance from the vertex to its nearest primitive (m);
// falloff_m: per joint, how far its weight reaches beyond the nearest joint's surface (m, > 0;
// wider blends spread a bend over more skin). At most four joints: the fifth-largest raw weight is subtracted from the
// four largest before normalising, so dropping it does not make the weights jump.
VertexInfluences skinInfluences(const std::vector<double>& joint_distance_m, const std::vector<double>& falloff_m);

}  // namespace armtracker::model
