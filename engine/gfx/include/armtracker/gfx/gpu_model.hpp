#pragma once
// An assets::Model's GPU resources: per primitive a vertex array (and a coarser one for the
// shadow map over the same vertex buffer), textures, and the draw
// list (which node draws which mesh with which skin). Owns its GL objects; the context that
// created it must be current when it is destroyed.
#include <vector>

#include <glm/vec3.hpp>

#include "armtracker/assets/model.hpp"
#include "armtracker/gfx/frame_bounds.hpp"
#include "armtracker/gfx/gl_handles.hpp"

namespace armtracker::gfx {

struct GpuPrimitive {
  GlVertexArray vertex_array;
  GlBuffer vertex_buffer;
  GlBuffer index_buffer;
  GLsizei index_count = 0;
  GLsizei vertex_count = 0;
  // The shadow pass's coarser triangles over the same vertices (shadow_proxy.hpp).
  GlVertexArray shadow_vertex_array;
  GlBuffer shadow_index_buffer;
  GLsizei shadow_index_count = 0;
  int material = -1;  // index into the model's materials, -1 = glTF's default material
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};  // of the positions, mesh space (bind pose)
  SkinBounds skin_bounds;  // where skinning can put the vertices (frame_bounds.hpp)
};

struct GpuDraw {
  int node = -1;  // the node whose mesh this is (rigid meshes use its global transform)
  int mesh = -1;
  int skin = -1;  // -1: rigid
};

class GpuModel {
 public:
  // Throws GfxError naming the model and item that cannot be drawn (e.g. a skin with more
  // joints than mesh.vert's block holds).
  explicit GpuModel(const assets::Model& model);

  const std::vector<std::vector<GpuPrimitive>>& meshes() const { return meshes_; }
  const std::vector<GpuDraw>& draws() const { return draws_; }
  // GL texture for a model texture index as base colour (sRGB) or data (linear); 0 for none.
  GLuint baseColorTexture(int texture) const;
  GLuint linearTexture(int texture) const;
  std::size_t triangleCount() const { return triangles_; }

 private:
  std::vector<std::vector<GpuPrimitive>> meshes_;
  std::vector<GpuDraw> draws_;
  std::vector<GlTexture> srgb_textures_, linear_textures_;  // per model texture, none until needed
  std::size_t triangles_ = 0;
};

}  // namespace armtracker::gfx
