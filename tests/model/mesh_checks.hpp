#pragma once
// Helpers for the model tests: the generated figure as one welded triangle mesh (a model's
// primitives may share border vertices by position), and a reference linear blend skinning.
#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "armtracker/assets/model.hpp"
#include "armtracker/model/human_model.hpp"

namespace armtracker::test {

struct WeldedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  int attribute_mismatches = 0;  // duplicated border vertices whose attributes differ
};

// Joins every primitive of mesh 0 into one mesh, merging vertices with bit-identical positions.
inline WeldedMesh weld(const assets::Model& model) {
  WeldedMesh out;
  std::map<std::tuple<float, float, float>, std::uint32_t> by_position;
  for (const auto& prim : model.meshes.at(0).primitives) {
    std::vector<std::uint32_t> remap(prim.positions.size());
    for (std::size_t v = 0; v < prim.positions.size(); ++v) {
      const glm::vec3 p = prim.positions[v];
      const auto [it, fresh] =
          by_position.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(out.positions.size()));
      if (fresh) {
        out.positions.push_back(p);
        out.normals.push_back(prim.normals[v]);
        out.joints.push_back(prim.joints0[v]);
        out.weights.push_back(prim.weights0[v]);
      } else if (out.normals[it->second] != prim.normals[v] || out.joints[it->second] != prim.joints0[v] ||
                 out.weights[it->second] != prim.weights0[v]) {
        ++out.attribute_mismatches;
      }
      remap[v] = it->second;
    }
    for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
      out.triangles.push_back({remap[prim.indices[i]], remap[prim.indices[i + 1]], remap[prim.indices[i + 2]]});
    }
  }
  return out;
}

// Per joint of skin 0: model_from_joint(pose) * joint_from_model(bind).
inline std::vector<glm::mat4> skinMatrices(const assets::Model& model, const std::vector<assets::Transform>& pose) {
  const auto global = model.globalTransforms(pose);
  const auto& skin = model.skins.at(0);
  std::vector<glm::mat4> m;
  for (std::size_t j = 0; j < skin.joints.size(); ++j) m.push_back(global[skin.joints[j]] * skin.inverse_bind_matrices[j]);
  return m;
}

inline glm::mat4 blend(const WeldedMesh& mesh, std::size_t v, const std::vector<glm::mat4>& skin) {
  glm::mat4 m(0.0f);
  for (int k = 0; k < 4; ++k) m += mesh.weights[v][k] * skin[mesh.joints[v][k]];
  return m;
}

// Linear blend skinning (glTF §3.7.3.3): each vertex by its weighted joint matrices.
inline std::vector<glm::vec3> skinPositions(const WeldedMesh& mesh, const std::vector<glm::mat4>& skin) {
  std::vector<glm::vec3> out(mesh.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = glm::vec3(blend(mesh, v, skin) * glm::vec4(mesh.positions[v], 1.0f));
  return out;
}

inline glm::dvec3 faceCross(const std::vector<glm::vec3>& p, const std::array<std::uint32_t, 3>& t) {
  const glm::dvec3 a(p[t[0]]), b(p[t[1]]), c(p[t[2]]);
  return glm::cross(b - a, c - a);  // |.| = 2 x area, direction = the face's front
}

// Volume of the cone from `apex` over the triangles (divergence theorem); for a closed,
// outward-facing mesh and any apex, its volume.
inline double coneVolume(const std::vector<glm::vec3>& p, const std::vector<std::array<std::uint32_t, 3>>& tris,
                         const std::vector<std::size_t>& which, const glm::dvec3& apex) {
  double v = 0.0;
  for (std::size_t i : which) {
    const auto& t = tris[i];
    v += glm::dot(glm::dvec3(p[t[0]]) - apex, glm::cross(glm::dvec3(p[t[1]]) - apex, glm::dvec3(p[t[2]]) - apex)) / 6.0;
  }
  return v;
}

// The shipped default: what assets/models/human.glb holds (assets/models/README.md).
inline model::HumanParams shippedParams() {
  model::HumanParams p;
  p.height_m = 1.75;
  p.upper_arm_m = 0.30;
  p.forearm_m = 0.25;
  return p;
}

// Built once per test process: generation takes about half a second.
inline const assets::Model& shippedModel() {
  static const assets::Model model = model::makeHumanModel(shippedParams());
  return model;
}

}  // namespace armtracker::test
