#pragma once
// A coarser index list of the same vertices for the shadow-map pass, by vertex clustering
// (Rossignac & Borrel 1993): the vertices are binned into cubes of side cell_m, every vertex
// stands for the first vertex of its cube, and the triangles that collapse (two corners in
// one cube) or repeat are dropped. The proxy reuses the mesh's own vertices, skin weights
// included, so it deforms with the mesh; its corners lie on the surface, and the shadow pass
// draws back faces only (renderer.cpp), so it hides inside the body as the real one does.
// On a software rasteriser a small triangle costs about the same as a large one, so a third
// of the triangles is most of the shadow pass saved.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace armtracker::gfx {

// `indices` are triangles (a multiple of 3) into `positions`; cell_m > 0. The result holds
// triangles into the same positions, each with three distinct corners, each corner the first
// vertex (in index order) of its cube, no triangle twice with the same winding.
std::vector<std::uint32_t> shadowProxyIndices(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                                              float cell_m);

// The cell for a mesh: its bounding box's diagonal over 100 (1.9 cm for a 1.75 m figure, a
// little over our human's 1.3 cm polygonisation step, finer than its simplified triangles).
float shadowProxyCell_m(std::span<const glm::vec3> positions);

}  // namespace armtracker::gfx
