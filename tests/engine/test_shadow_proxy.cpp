// The shadow pass's proxy triangles (gfx/shadow_proxy): vertex clustering keeps the mesh's
// own vertices, drops collapsed and repeated triangles, keeps the winding (the shadow pass
// draws back faces) and the enclosed volume (the shape that casts the shadow).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/gfx/shadow_proxy.hpp"

using namespace armtracker;

namespace {

// Signed volume by the divergence theorem: positive for a closed mesh wound outward (CCW).
double signedVolume(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& idx) {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    v += glm::dot(glm::dvec3(p[idx[t]]), glm::cross(glm::dvec3(p[idx[t + 1]]), glm::dvec3(p[idx[t + 2]]))) / 6.0;
  }
  return v;
}

// A UV sphere of radius r, wound outward: `rings` latitude bands, `segments` around.
void uvSphere(float r, int rings, int segments, std::vector<glm::vec3>& p, std::vector<std::uint32_t>& idx) {
  for (int i = 0; i <= rings; ++i) {
    const float theta = 3.14159265f * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j < segments; ++j) {
      const float phi = 6.2831853f * static_cast<float>(j) / static_cast<float>(segments);
      p.emplace_back(r * std::sin(theta) * std::cos(phi), r * std::cos(theta), r * std::sin(theta) * std::sin(phi));
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      idx.insert(idx.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      idx.insert(idx.end(), {at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
}

void checkInvariants(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& proxy, float cell_m) {
  REQUIRE(proxy.size() % 3 == 0);
  std::set<std::array<std::uint32_t, 3>> triangles;
  std::map<std::array<long, 3>, std::uint32_t> corner_of_cell;
  for (std::size_t t = 0; t < proxy.size(); t += 3) {
    const std::uint32_t a = proxy[t], b = proxy[t + 1], c = proxy[t + 2];
    REQUIRE((a < p.size() && b < p.size() && c < p.size()));
    CHECK((a != b && b != c && a != c));
    std::array<std::uint32_t, 3> key = {a, b, c};
    while (key[0] > key[1] || key[0] > key[2]) key = {key[1], key[2], key[0]};  // rotate smallest first
    CHECK(triangles.insert(key).second);
    for (const std::uint32_t v : {a, b, c}) {
      // One corner per cell: every triangle that touches a cell uses the same vertex there.
      const std::array<long, 3> cell = {std::lround(std::floor(p[v].x / cell_m)), std::lround(std::floor(p[v].y / cell_m)),
                                        std::lround(std::floor(p[v].z / cell_m))};
      CHECK(corner_of_cell.try_emplace(cell, v).first->second == v);
    }
  }
}

}  // namespace

TEST_CASE("shadow proxy of a fine sphere: a quarter of the triangles, the same volume and winding") {
  std::vector<glm::vec3> p;
  std::vector<std::uint32_t> idx;
  uvSphere(0.5f, 96, 192, p, idx);  // rows 1.6 cm apart
  CHECK(gfx::shadowProxyCell_m(p) == doctest::Approx(std::sqrt(3.0) / 100.0).epsilon(1e-3));  // the 1 m cube's diagonal / 100
  const float cell = 0.04f;
  const auto proxy = gfx::shadowProxyIndices(p, idx, cell);
  checkInvariants(p, proxy, cell);
  const double full = signedVolume(p, idx), coarse = signedVolume(p, proxy);
  MESSAGE("sphere: " << idx.size() / 3 << " -> " << proxy.size() / 3 << " triangles, volume " << full << " -> " << coarse << " m^3");
  CHECK(proxy.size() * 4 < idx.size());
  CHECK(coarse > 0.0);  // still wound outward
  CHECK(coarse == doctest::Approx(full).epsilon(0.03));
}

TEST_CASE("shadow proxy: collapsed, repeated and out-of-range triangles are dropped") {
  const std::vector<glm::vec3> p = {{0.0f, 0.0f, 0.0f}, {0.001f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
  // (0,1,2) collapses (0 and 1 share a cell); (1,2,3) becomes (0,2,3), which repeats (0,2,3)
  // up to rotation; (3,0,2) is that triangle again; index 9 does not exist.
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3, 1, 2, 3, 3, 0, 2, 0, 2, 9};
  const auto proxy = gfx::shadowProxyIndices(p, idx, 0.01f);
  CHECK(proxy == std::vector<std::uint32_t>{0, 2, 3});
  // The reverse winding is a different triangle (the other side of a thin sheet).
  CHECK(gfx::shadowProxyIndices(p, std::vector<std::uint32_t>{0, 2, 3, 0, 3, 2}, 0.01f).size() == 6);
}

TEST_CASE("shadow proxy of the shipped human: far fewer triangles, the volume kept") {
  const std::filesystem::path file = std::filesystem::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "human.glb";
  const assets::Model model = assets::loadGltf(file);
  std::size_t full_triangles = 0, proxy_triangles = 0;
  for (const auto& mesh : model.meshes) {
    for (const auto& primitive : mesh.primitives) {
      const float cell = gfx::shadowProxyCell_m(primitive.positions);
      const auto proxy = gfx::shadowProxyIndices(primitive.positions, primitive.indices, cell);
      checkInvariants(primitive.positions, proxy, cell);
      const double full = signedVolume(primitive.positions, primitive.indices);
      const double coarse = signedVolume(primitive.positions, proxy);
      CHECK(coarse == doctest::Approx(full).epsilon(0.05));
      full_triangles += primitive.indices.size() / 3;
      proxy_triangles += proxy.size() / 3;
    }
  }
  MESSAGE("human.glb: " << full_triangles << " -> " << proxy_triangles << " shadow triangles");
  CHECK(proxy_triangles * 2 < full_triangles);
}
