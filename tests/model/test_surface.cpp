// The figure's surface and skin: a closed, consistently oriented 2-manifold of the topology of
// a sphere with outward normals, within the triangle budget; weights as glTF wants them and
// from nearby bones only.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "armtracker/model/skeleton.hpp"
#include "model/mesh_checks.hpp"

using namespace armtracker;

namespace {

void checkClosedOutwardSurface(const assets::Model& m, const std::string& label, double min_volume_m3, double max_volume_m3) {
  const auto mesh = test::weld(m);
  INFO(label << ": vertices " << mesh.positions.size() << ", triangles " << mesh.triangles.size());
  CHECK(mesh.triangles.size() <= 40000);
  CHECK(mesh.triangles.size() >= 10000);  // fewer could not resolve hands and face
  // No vertex is duplicated with other attributes (no seam in shading or deformation).
  CHECK(mesh.attribute_mismatches == 0);

  // Every directed edge once, and its reverse once: each edge shared by exactly two triangles
  // that traverse it in opposite directions (consistent orientation).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  int degenerate = 0;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++degenerate;
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  }
  CHECK(degenerate == 0);
  int repeated = 0, unpaired = 0;
  for (const auto& [edge, count] : directed) {
    if (count != 1) ++repeated;
    if (directed.count({edge.second, edge.first}) == 0) ++unpaired;
  }
  CHECK(repeated == 0);
  CHECK(unpaired == 0);
  // Euler characteristic V − E + F = 2: one closed surface without handles (and, with the
  // edge checks above, no pinched vertex: each would lower V by one).
  const long long V = static_cast<long long>(mesh.positions.size());
  const long long E = static_cast<long long>(directed.size() / 2);
  const long long F = static_cast<long long>(mesh.triangles.size());
  CHECK(V - E + F == 2);

  // Outward: positive enclosed volume, near a person's (~0.07 m³ for 70 kg at ~1 kg/L; the
  // stylised figure is leaner), and every vertex normal on the front side of its faces.
  std::vector<std::size_t> all(mesh.triangles.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const double volume_m3 = test::coneVolume(mesh.positions, mesh.triangles, all, glm::dvec3(0.0, 1.0, 0.0));
  std::printf("%s: %zu vertices, %zu triangles, volume %.4f m^3\n", label.c_str(), mesh.positions.size(), mesh.triangles.size(),
              volume_m3);
  CHECK(volume_m3 > min_volume_m3);
  CHECK(volume_m3 < max_volume_m3);
  int backwards = 0;
  double smallest_area_m2 = 1.0;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 n = test::faceCross(mesh.positions, t);
    smallest_area_m2 = std::min(smallest_area_m2, 0.5 * glm::length(n));
    for (std::uint32_t v : t) backwards += glm::dot(n, glm::dvec3(mesh.normals[v])) <= 0.0;
  }
  CHECK(backwards == 0);
  // No sliver so thin that its normal is noise (1e-8 m² = a 0.1 mm x 0.2 mm triangle).
  CHECK(smallest_area_m2 > 1e-8);
  int not_unit = 0;
  for (const auto& n : mesh.normals) not_unit += std::abs(glm::length(n) - 1.0f) > 1e-6f;  // float normalize: ~1 ulp
  CHECK(not_unit == 0);
}

}  // namespace

TEST_CASE("surface: closed 2-manifold, consistently oriented, genus 0, outward, <= 40k triangles") {
  // A person's volume is ~0.07 m³ at 70 kg and ~1 kg/L; the stylised figure is leaner.
  checkClosedOutwardSurface(test::shippedModel(), "human.glb", 0.04, 0.10);
}

TEST_CASE("surface: the same holds across heights, builds and measured arms") {
  // Volume scales with H³ and girth²: bounds from the default's 0.064 m³, ±40%.
  struct Variant {
    double height_m;
    model::Build build;
    double upper_arm_m, forearm_m;
  };
  for (const Variant& v : {Variant{1.50, model::Build::kSlim, 0.26, 0.21}, Variant{2.00, model::Build::kBroad, 0.40, 0.30},
                           Variant{1.62, model::Build::kAverage, 0.30, 0.25}}) {
    model::HumanParams p;
    p.height_m = v.height_m;
    p.build = v.build;
    p.upper_arm_m = v.upper_arm_m;
    p.forearm_m = v.forearm_m;
    const double girth = v.build == model::Build::kSlim ? 0.88 : v.build == model::Build::kBroad ? 1.15 : 1.0;
    const double expected_m3 = 0.0637 * std::pow(v.height_m / 1.75, 3.0) * girth * girth;
    checkClosedOutwardSurface(model::makeHumanModel(p), model::makeModelCommand(p), 0.6 * expected_m3,
                              1.4 * expected_m3);
  }
}

TEST_CASE("surface: the figure spans the body's height and stands on y = 0") {
  const auto& m = test::shippedModel();
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const auto& prim : m.meshes[0].primitives) {
    for (const auto& p : prim.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  // Within one grid step (13 mm): where the polygoniser puts the soles and the crown.
  CHECK(std::abs(lo.y) < 0.013f);
  CHECK(std::abs(hi.y - 1.75f) < 0.013f);
  // Arms out to the fingertips: shoulder 0.11 H + l_u + l_f + hand 0.108 H = 0.931 m a side.
  CHECK(std::abs(lo.x + 0.931f) < 0.013f);
  CHECK(std::abs(hi.x - 0.931f) < 0.013f);
}

TEST_CASE("skin weights: at most 4, normalised, descending, from nearby bones only") {
  const auto& m = test::shippedModel();
  const auto mesh = test::weld(m);
  const auto global = m.globalTransforms(m.restPose());
  const auto& skin = m.skins[0];
  // Steps between two joints in the hierarchy (skin joint indices).
  auto depthChain = [&](int joint) {
    std::vector<int> chain;
    for (int node = skin.joints[joint]; node >= 0; node = m.nodes[node].parent) chain.push_back(node);
    return chain;
  };
  auto treeSteps = [&](int a, int b) {
    const auto ca = depthChain(a), cb = depthChain(b);
    for (std::size_t i = 0; i < ca.size(); ++i) {
      for (std::size_t k = 0; k < cb.size(); ++k)
        if (ca[i] == cb[k]) return static_cast<int>(i + k);
    }
    return 1000;
  };
  // Each joint's bone as a segment: the joint to its first child; a leaf (head, hands, toes)
  // continues its parent's direction for 0.6 x its parent's length.
  std::vector<std::pair<glm::vec3, glm::vec3>> bone(skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const auto& node = m.nodes[skin.joints[j]];
    const glm::vec3 a(global[skin.joints[j]][3]);
    const glm::vec3 b = node.children.empty() ? a + 0.6f * node.local.translation
                                              : glm::vec3(global[node.children.front()][3]);
    bone[j] = {a, b};
  }
  auto distanceTo = [&](std::size_t j, glm::vec3 p) {
    const glm::vec3 a = bone[j].first, ab = bone[j].second - a;
    const float t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::distance(p, a + t * ab);
  };
  int far_influences = 0, unrelated_influences = 0, bad_sums = 0, bad_order = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec4 w = mesh.weights[v];
    const float sum = w.x + w.y + w.z + w.w;
    // Four float roundings: within 4 ulp of 1 (glTF's validator allows more).
    bad_sums += std::abs(sum - 1.0f) > 5e-7f;
    bad_order += !(w.x >= w.y && w.y >= w.z && w.z >= w.w && w.w >= 0.0f);
    for (int k = 0; k < 4; ++k) {
      if (w[k] == 0.0f) continue;
      const int joint = mesh.joints[v][k];
      // Nearby in space: the bone within 0.2 H (35 cm; the widest reach is the upper chest,
      // a midline bone whose flesh spans the shoulders, onto the deltoid) ...
      far_influences += distanceTo(joint, mesh.positions[v]) > 0.2f * 1.75f;
      // ... and in the skeleton: at most three steps from the strongest influence (the chest
      // and neck on the shoulder), never the chest on the hand (4), another limb (>= 4) or the
      // forearm on the shoulder.
      unrelated_influences += treeSteps(joint, mesh.joints[v][0]) > 3;
    }
  }
  CHECK(bad_sums == 0);
  CHECK(bad_order == 0);
  CHECK(far_influences == 0);
  CHECK(unrelated_influences == 0);
}

TEST_CASE("skin weights: mid-segment follows its bone, the elbow blends its two bones") {
  const auto& m = test::shippedModel();
  const auto mesh = test::weld(m);
  const auto global = m.globalTransforms(m.restPose());
  const glm::vec3 elbow(global[*m.findNode("rightLowerArm")][3]);
  const glm::vec3 shoulder(global[*m.findNode("rightUpperArm")][3]);
  const int upper = static_cast<int>(model::Joint::kRightUpperArm), lower = static_cast<int>(model::Joint::kRightLowerArm);
  auto weightOf = [&](std::size_t v, int joint) {
    float w = 0.0f;
    for (int k = 0; k < 4; ++k) w += mesh.joints[v][k] == joint ? mesh.weights[v][k] : 0.0f;
    return w;
  };
  int mid_upper = 0, mid_upper_rigid = 0, at_elbow = 0, at_elbow_blended = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 p = mesh.positions[v];
    if (std::abs(p.y - elbow.y) > 0.08f || std::abs(p.z) > 0.08f) continue;
    const float x_mid = 0.5f * (shoulder.x + elbow.x);
    if (std::abs(p.x - x_mid) < 0.02f) {
      ++mid_upper;
      mid_upper_rigid += weightOf(v, upper) > 0.95f;  // the wide shoulder blends reach a little
    }
    if (std::abs(p.x - elbow.x) < 0.005f) {
      ++at_elbow;
      const float wu = weightOf(v, upper), wl = weightOf(v, lower);
      at_elbow_blended += wu > 0.2f && wl > 0.2f && wu + wl > 0.999f;
    }
  }
  REQUIRE(mid_upper > 10);
  REQUIRE(at_elbow > 10);
  CHECK(mid_upper_rigid == mid_upper);
  CHECK(at_elbow_blended == at_elbow);
}
