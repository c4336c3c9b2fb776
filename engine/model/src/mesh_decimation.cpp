#include "armtracker/model/mesh_decimation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <stdexcept>
#include <string>

namespace armtracker::model {
namespace {

// The plane quadric of Garland & Heckbert: for the plane n.x + d = 0 (|n| = 1), the squared
// distance of x is [x 1] K [x 1]^T with K = [n d]^T [n d]; a symmetric 4x4, 10 numbers.
struct Quadric {
  std::array<double, 10> q{};  // aa ab ac ad bb bc bd cc cd dd

  static Quadric plane(const glm::dvec3& n, double d) {
    return {{n.x * n.x, n.x * n.y, n.x * n.z, n.x * d, n.y * n.y, n.y * n.z, n.y * d, n.z * n.z, n.z * d, d * d}};
  }
  Quadric& operator+=(const Quadric& o) {
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += o.q[i];
    return *this;
  }
  double at(const glm::dvec3& p) const {
    const double x = p.x, y = p.y, z = p.z;
    return q[0] * x * x + 2.0 * q[1] * x * y + 2.0 * q[2] * x * z + 2.0 * q[3] * x + q[4] * y * y + 2.0 * q[5] * y * z +
           2.0 * q[6] * y + q[7] * z * z + 2.0 * q[8] * z + q[9];
  }
};

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

struct Candidate {
  double cost;
  std::uint32_t from, to;
  std::uint32_t from_version, to_version;
  // The heap's order: cheapest first, then by vertex index, so ties never depend on the heap.
  bool operator>(const Candidate& o) const {
    if (cost != o.cost) return cost > o.cost;
    if (from != o.from) return from > o.from;
    return to > o.to;
  }
};

class Decimator {
 public:
  Decimator(const TriangleMesh& mesh, const DecimationParams& params)
      : positions_(mesh.positions_m), triangles_(mesh.triangles), params_(params) {
    const std::size_t n = positions_.size();
    triangle_alive_.assign(triangles_.size(), true);
    vertex_alive_.assign(n, true);
    version_.assign(n, 0);
    vertex_triangles_.resize(n);
    quadrics_.resize(n);
    for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
      const auto& tri = triangles_[t];
      for (std::uint32_t v : tri) {
        if (v >= n) throw std::invalid_argument("decimate: triangle " + std::to_string(t) + " names vertex " + std::to_string(v));
        vertex_triangles_[v].push_back(t);
      }
      const glm::dvec3 normal = glm::cross(positions_[tri[1]] - positions_[tri[0]], positions_[tri[2]] - positions_[tri[0]]);
      const double length = glm::length(normal);
      if (length <= 0.0) continue;  // a degenerate face has no plane to keep
      const glm::dvec3 unit = normal / length;
      const Quadric k = Quadric::plane(unit, -glm::dot(unit, positions_[tri[0]]));
      for (std::uint32_t v : tri) quadrics_[v] += k;
    }
    for (std::uint32_t u = 0; u < n; ++u) {
      for (std::uint32_t w : neighbours(u)) push(u, w);
    }
  }

  DecimatedMesh run() {
    const double max_cost = params_.max_error_m * params_.max_error_m;
    while (!heap_.empty()) {
      const Candidate c = heap_.top();
      heap_.pop();
      if (c.cost > max_cost) break;
      if (version_[c.from] != c.from_version || version_[c.to] != c.to_version) continue;  // stale
      if (!vertex_alive_[c.from] || !vertex_alive_[c.to]) continue;
      if (legal(c.from, c.to)) collapse(c.from, c.to);
    }
    return compact();
  }

 private:
  std::vector<std::uint32_t> aliveTriangles(std::uint32_t v) {
    auto& list = vertex_triangles_[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](std::uint32_t t) { return !triangle_alive_[t]; }), list.end());
    return list;
  }

  std::vector<std::uint32_t> neighbours(std::uint32_t v) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t t : aliveTriangles(v)) {
      for (std::uint32_t w : triangles_[t]) {
        if (w != v) out.push_back(w);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  void push(std::uint32_t from, std::uint32_t to) {
    if (params_.may_remove && !params_.may_remove(from)) return;
    Quadric q = quadrics_[from];
    q += quadrics_[to];
    heap_.push({std::max(0.0, q.at(positions_[to])), from, to, version_[from], version_[to]});
  }

  bool legal(std::uint32_t u, std::uint32_t v) {
    const std::vector<std::uint32_t> around_u = neighbours(u), around_v = neighbours(v);
    if (!std::binary_search(around_u.begin(), around_u.end(), v)) return false;
    // Link condition (Dey et al. 1999): on a closed manifold, u and v may share exactly the two
    // vertices opposite their edge; any other common neighbour would pinch the surface.
    std::vector<std::uint32_t> common;
    std::set_intersection(around_u.begin(), around_u.end(), around_v.begin(), around_v.end(), std::back_inserter(common));
    std::vector<std::uint32_t> shared_triangles;
    for (std::uint32_t t : aliveTriangles(u)) {
      const auto& tri = triangles_[t];
      if (tri[0] == v || tri[1] == v || tri[2] == v) shared_triangles.push_back(t);
    }
    if (shared_triangles.size() != 2 || common.size() != 2) return false;
    if (around_u.size() <= 3 || around_v.size() <= 3) return false;  // a tetrahedron's corner

    const glm::dvec3& target = positions_[v];
    for (std::uint32_t w : around_u) {
      if (w == v) continue;
      if (glm::length(positions_[w] - target) > params_.max_edge_m) return false;
      if (params_.may_join && !params_.may_join(v, w)) return false;
    }
    const double min_cos = std::cos(params_.max_normal_change_rad);
    double nearest_m = INFINITY;
    for (std::uint32_t t : aliveTriangles(u)) {
      auto tri = triangles_[t];
      if (tri[0] == v || tri[1] == v || tri[2] == v) continue;  // removed by the collapse
      const glm::dvec3 before = glm::cross(positions_[tri[1]] - positions_[tri[0]], positions_[tri[2]] - positions_[tri[0]]);
      for (auto& corner : tri) corner = corner == u ? v : corner;
      const glm::dvec3 a = positions_[tri[0]], b = positions_[tri[1]], c = positions_[tri[2]];
      const glm::dvec3 after = glm::cross(b - a, c - a);
      const double after_length = glm::length(after), before_length = glm::length(before);
      if (after_length <= 1e-12 || glm::dot(after, before) < min_cos * after_length * before_length) return false;
      nearest_m = std::min(nearest_m, glm::length(positions_[u] - closestOnTriangle(positions_[u], a, b, c)));
    }
    // The vertex that goes must stay close to the surface that replaces it.
    return nearest_m <= params_.max_error_m;
  }

  void collapse(std::uint32_t u, std::uint32_t v) {
    for (std::uint32_t t : aliveTriangles(u)) {
      auto& tri = triangles_[t];
      if (tri[0] == v || tri[1] == v || tri[2] == v) {
        triangle_alive_[t] = false;
        continue;
      }
      for (auto& corner : tri) corner = corner == u ? v : corner;
      vertex_triangles_[v].push_back(t);
    }
    vertex_triangles_[u].clear();
    vertex_alive_[u] = false;
    quadrics_[v] += quadrics_[u];
    ++version_[u];
    ++version_[v];
    for (std::uint32_t w : neighbours(v)) {
      push(v, w);
      push(w, v);
    }
  }

  DecimatedMesh compact() const {
    DecimatedMesh out;
    std::vector<std::uint32_t> index(positions_.size(), 0);
    for (std::uint32_t v = 0; v < positions_.size(); ++v) {
      if (!vertex_alive_[v]) continue;
      index[v] = static_cast<std::uint32_t>(out.mesh.positions_m.size());
      out.mesh.positions_m.push_back(positions_[v]);
      out.source_vertex.push_back(v);
    }
    for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
      if (!triangle_alive_[t]) continue;
      const auto& tri = triangles_[t];
      out.mesh.triangles.push_back({index[tri[0]], index[tri[1]], index[tri[2]]});
    }
    return out;
  }

  std::vector<glm::dvec3> positions_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  DecimationParams params_;
  std::vector<bool> triangle_alive_, vertex_alive_;
  std::vector<std::uint32_t> version_;
  std::vector<std::vector<std::uint32_t>> vertex_triangles_;
  std::vector<Quadric> quadrics_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap_;
};

}  // namespace

DecimatedMesh decimate(const TriangleMesh& mesh, const DecimationParams& params) {
  return Decimator(mesh, params).run();
}

}  // namespace armtracker::model
