#include "armtracker/gfx/shadow_proxy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

namespace armtracker::gfx {
namespace {

std::uint64_t cellKey(const glm::vec3& p, float cell_m) {
  // 21 bits per axis: ±1M cells, kilometres at centimetre cells.
  auto axis = [&](float v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell_m)) & 0x1fffff); };
  return axis(p.x) | axis(p.y) << 21 | axis(p.z) << 42;
}

// A triangle up to rotation (the same winding): its smallest corner first.
std::array<std::uint32_t, 3> canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

struct TriangleHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
    return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(t[0]) << 32 | t[1]) ^ (static_cast<std::uint64_t>(t[2]) << 16));
  }
};

}  // namespace

std::vector<std::uint32_t> shadowProxyIndices(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                                              float cell_m) {
  std::unordered_map<std::uint64_t, std::uint32_t> first_in_cell;
  std::vector<std::uint32_t> representative(positions.size());
  for (const std::uint32_t i : indices) {
    if (i >= positions.size()) continue;
    representative[i] = first_in_cell.try_emplace(cellKey(positions[i], cell_m), i).first->second;
  }
  std::vector<std::uint32_t> out;
  std::unordered_set<std::array<std::uint32_t, 3>, TriangleHash> seen;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() || indices[t + 2] >= positions.size()) continue;
    const std::uint32_t a = representative[indices[t]], b = representative[indices[t + 1]], c = representative[indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    if (!seen.insert(canonical(a, b, c)).second) continue;
    out.insert(out.end(), {a, b, c});
  }
  return out;
}

float shadowProxyCell_m(std::span<const glm::vec3> positions) {
  if (positions.empty()) return 1.0f;
  glm::vec3 lo = positions.front(), hi = positions.front();
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float diagonal = glm::length(hi - lo);
  return diagonal > 0.0f ? diagonal / 100.0f : 1.0f;
}

}  // namespace armtracker::gfx
