#pragma once
// Fewer triangles for the same surface: quadric-error simplification (Garland & Heckbert
// 1997) by half-edge collapse. A vertex is merged into a neighbour that stays where it is, so
// every remaining vertex is one the polygoniser put on the surface, with the surface's own
// normal; the error of a collapse is the summed squared distance of the neighbour's position
// to the planes of the triangles the two vertices stood for.
//
// Why: surface nets (surface_nets.hpp) spend the same 1.3 cm step on a flat back as on a
// finger, and on a software rasteriser each small triangle costs about as much as a large
// one. Simplifying where the surface is flat or bends in one direction only (along the limbs)
// keeps the silhouette within max_error_m while drawing far fewer triangles.
//
// Kept: a closed, consistently oriented 2-manifold stays one (the link condition), no face
// turns over or tilts past max_normal_change_rad, no edge grows past max_edge_m, and no edge
// joins two vertices the caller's may_join refuses (the human refuses vertices whose skin
// weights differ much: a bend folds a long edge across a blend). Deterministic: ties are
// broken by vertex index, so the same mesh gives the same result bit for bit.
#include <cstdint>
#include <functional>
#include <vector>

#include "armtracker/model/surface_nets.hpp"

namespace armtracker::model {

struct DecimationParams {
  double max_error_m = 0.0005;         // root of the collapse's quadric error, at most
  double max_edge_m = 0.04;            // no edge longer after a collapse
  double max_normal_change_rad = 0.5;  // a face's normal turns at most this much per collapse
  // Vertex indices of the input; empty: any.
  std::function<bool(std::uint32_t)> may_remove;
  std::function<bool(std::uint32_t, std::uint32_t)> may_join;
};

struct DecimatedMesh {
  TriangleMesh mesh;
  std::vector<std::uint32_t> source_vertex;  // per vertex of `mesh`, its index in the input
};

// Vertices keep their relative order; the result's triangles are the survivors in their
// original order.
DecimatedMesh decimate(const TriangleMesh& mesh, const DecimationParams& params);

}  // namespace armtracker::model
