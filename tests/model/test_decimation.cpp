// Quadric-error simplification (engine/model/mesh_decimation.hpp) on a polygonised sphere,
// whose true surface is known: fewer triangles, still a closed oriented manifold, every vertex
// one of the input's, the faces within the error bound of the sphere, the caller's limits
// kept, and the same result every time.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "armtracker/model/mesh_decimation.hpp"

using namespace armtracker;

namespace {

constexpr double kRadius_m = 0.1;

model::TriangleMesh sphere() {
  model::SampleGrid grid;
  grid.step_m = 0.01;
  grid.origin_m = glm::dvec3(-0.13);
  grid.samples = glm::ivec3(27);
  return model::polygonise([](const glm::dvec3& p) { return glm::length(p) - kRadius_m; }, grid, 4);
}

// Closed and consistently oriented (every directed edge once, its reverse once), genus 0.
void checkClosedSphereTopology(const model::TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) bad += count != 1 || directed.count({edge.second, edge.first}) != 1;
  CHECK(bad == 0);
  const long long V = static_cast<long long>(mesh.positions_m.size()), E = static_cast<long long>(directed.size() / 2),
                  F = static_cast<long long>(mesh.triangles.size());
  CHECK(V - E + F == 2);
}

void checkSameMesh(const model::TriangleMesh& a, const model::TriangleMesh& b) {
  CHECK(a.positions_m == b.positions_m);
  CHECK(a.triangles == b.triangles);
}

double longestEdge_m(const model::TriangleMesh& mesh) {
  double longest = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) longest = std::max(longest, glm::length(mesh.positions_m[t[e]] - mesh.positions_m[t[(e + 1) % 3]]));
  }
  return longest;
}

}  // namespace

TEST_CASE("decimate: a sphere keeps its shape and topology with far fewer triangles") {
  const model::TriangleMesh input = sphere();
  checkClosedSphereTopology(input);
  model::DecimationParams params;
  params.max_error_m = 0.001;
  params.max_edge_m = 0.05;
  const model::DecimatedMesh decimated = model::decimate(input, params);
  const model::TriangleMesh& output = decimated.mesh;
  INFO("triangles " << input.triangles.size() << " -> " << output.triangles.size());
  // A sphere bends both ways, the hardest case (3,708 -> 2,364 at this bound when written).
  CHECK(output.triangles.size() < input.triangles.size() * 3 / 4);
  checkClosedSphereTopology(output);

  // Every vertex is an input vertex, bit for bit, in the input's order.
  std::map<std::tuple<double, double, double>, std::size_t> index;
  for (std::size_t v = 0; v < input.positions_m.size(); ++v) {
    index[{input.positions_m[v].x, input.positions_m[v].y, input.positions_m[v].z}] = v;
  }
  std::size_t previous = 0;
  int foreign = 0, out_of_order = 0;
  for (std::size_t v = 0; v < output.positions_m.size(); ++v) {
    const auto it = index.find({output.positions_m[v].x, output.positions_m[v].y, output.positions_m[v].z});
    if (it == index.end()) {
      ++foreign;
      continue;
    }
    out_of_order += v > 0 && it->second <= previous;
    previous = it->second;
  }
  CHECK(foreign == 0);
  CHECK(out_of_order == 0);
  // ... and says which: the source index of each.
  REQUIRE(decimated.source_vertex.size() == output.positions_m.size());
  int misnamed = 0;
  for (std::size_t v = 0; v < output.positions_m.size(); ++v) {
    misnamed += input.positions_m[decimated.source_vertex[v]] != output.positions_m[v];
  }
  CHECK(misnamed == 0);

  // Faces: outward (the sphere's normal on their front) and, at their centroids and edge
  // midpoints, within the error bound of the sphere (plus the input's own chord error,
  // 0.01² / (8 r) = 0.13 mm); no edge past the limit.
  int inward = 0;
  double worst_m = 0.0;
  for (const auto& t : output.triangles) {
    const glm::dvec3 a = output.positions_m[t[0]], b = output.positions_m[t[1]], c = output.positions_m[t[2]];
    inward += glm::dot(glm::cross(b - a, c - a), a + b + c) <= 0.0;
    for (const glm::dvec3& p : {(a + b + c) / 3.0, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)}) {
      worst_m = std::max(worst_m, std::abs(glm::length(p) - kRadius_m));
    }
  }
  CHECK(inward == 0);
  CHECK(worst_m < params.max_error_m + 0.00015);
  CHECK(longestEdge_m(output) <= params.max_edge_m);

  // Deterministic.
  checkSameMesh(model::decimate(input, params).mesh, output);
}

TEST_CASE("decimate: vertices the caller keeps stay, edges it refuses are never made") {
  const model::TriangleMesh input = sphere();
  model::DecimationParams params;
  params.max_error_m = 0.002;
  params.max_edge_m = 0.08;

  // Keep the upper half: every vertex with y > 0 survives.
  params.may_remove = [&](std::uint32_t v) { return input.positions_m[v].y <= 0.0; };
  const model::TriangleMesh half = model::decimate(input, params).mesh;
  checkClosedSphereTopology(half);
  std::set<std::tuple<double, double, double>> kept;
  for (const auto& p : half.positions_m) kept.insert({p.x, p.y, p.z});
  int lost = 0, upper = 0;
  for (const auto& p : input.positions_m) {
    if (p.y <= 0.0) continue;
    ++upper;
    lost += kept.count({p.x, p.y, p.z}) == 0;
  }
  CHECK(upper > 100);
  CHECK(lost == 0);
  CHECK(half.triangles.size() < input.triangles.size());

  // Refusing every edge across the equator: the hemispheres simplify on their own, and no
  // edge of the result crosses it except the input's own.
  params.may_remove = nullptr;
  params.may_join = [&](std::uint32_t a, std::uint32_t b) {
    return (input.positions_m[a].y > 0.0) == (input.positions_m[b].y > 0.0);
  };
  const model::TriangleMesh split = model::decimate(input, params).mesh;
  checkClosedSphereTopology(split);
  CHECK(split.triangles.size() < input.triangles.size() * 3 / 4);
  std::set<std::pair<std::tuple<double, double, double>, std::tuple<double, double, double>>> input_edges;
  const auto key = [](const glm::dvec3& p) { return std::make_tuple(p.x, p.y, p.z); };
  for (const auto& t : input.triangles) {
    for (int e = 0; e < 3; ++e) input_edges.insert({key(input.positions_m[t[e]]), key(input.positions_m[t[(e + 1) % 3]])});
  }
  int new_crossings = 0;
  for (const auto& t : split.triangles) {
    for (int e = 0; e < 3; ++e) {
      const glm::dvec3 a = split.positions_m[t[e]], b = split.positions_m[t[(e + 1) % 3]];
      new_crossings += (a.y > 0.0) != (b.y > 0.0) && input_edges.count({key(a), key(b)}) == 0;
    }
  }
  CHECK(new_crossings == 0);

  // Refusing every join leaves the mesh as it was; so does a zero error bound on a surface
  // curved everywhere.
  params.may_join = [](std::uint32_t, std::uint32_t) { return false; };
  checkSameMesh(model::decimate(input, params).mesh, input);
  params.may_join = nullptr;
  params.max_error_m = 0.0;
  checkSameMesh(model::decimate(input, params).mesh, input);
}
