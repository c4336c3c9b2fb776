#include "armtracker/gfx/gpu_model.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/common.hpp>

#include "armtracker/gfx/shader_interface.hpp"
#include "armtracker/gfx/shadow_proxy.hpp"

namespace armtracker::gfx {
namespace {

namespace si = shader_interface;

// One interleaved vertex, as mesh.vert reads it.
struct PackedVertex {
  float position[3];
  float normal[3];
  float uv0[2];
  float weights[4];
  std::uint16_t joints[4];
};

// A vertex array over `vertex_buffer` (PackedVertex, as mesh.vert reads it) drawing
// `indices`, uploaded into a new element buffer returned in `index_buffer`.
GlVertexArray vertexArray(const GlBuffer& vertex_buffer, GlBuffer& index_buffer, const std::vector<std::uint32_t>& indices) {
  GlVertexArray vertex_array = GlVertexArray::generate();
  glBindVertexArray(vertex_array.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer.id());
  const auto stride = static_cast<GLsizei>(sizeof(PackedVertex));
  auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(si::kPosition);
  glVertexAttribPointer(si::kPosition, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(PackedVertex, position)));
  glEnableVertexAttribArray(si::kNormal);
  glVertexAttribPointer(si::kNormal, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(PackedVertex, normal)));
  glEnableVertexAttribArray(si::kUv0);
  glVertexAttribPointer(si::kUv0, 2, GL_FLOAT, GL_FALSE, stride, offset(offsetof(PackedVertex, uv0)));
  glEnableVertexAttribArray(si::kWeights);
  glVertexAttribPointer(si::kWeights, 4, GL_FLOAT, GL_FALSE, stride, offset(offsetof(PackedVertex, weights)));
  glEnableVertexAttribArray(si::kJoints);
  glVertexAttribIPointer(si::kJoints, 4, GL_UNSIGNED_SHORT, stride, offset(offsetof(PackedVertex, joints)));
  index_buffer = GlBuffer::generate();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  return vertex_array;
}

GpuPrimitive upload(const assets::Primitive& primitive) {
  const std::size_t n = primitive.positions.size();
  std::vector<PackedVertex> vertices(n);
  for (std::size_t i = 0; i < n; ++i) {
    PackedVertex& v = vertices[i];
    const glm::vec3 p = primitive.positions[i];
    const glm::vec3 nrm = i < primitive.normals.size() ? primitive.normals[i] : glm::vec3(0, 1, 0);
    const glm::vec2 uv = i < primitive.uv0.size() ? primitive.uv0[i] : glm::vec2(0);
    const glm::vec4 w = i < primitive.weights0.size() ? primitive.weights0[i] : glm::vec4(1, 0, 0, 0);
    const glm::u16vec4 j = i < primitive.joints0.size() ? primitive.joints0[i] : glm::u16vec4(0);
    v = {{p.x, p.y, p.z}, {nrm.x, nrm.y, nrm.z}, {uv.x, uv.y}, {w.x, w.y, w.z, w.w}, {j.x, j.y, j.z, j.w}};
  }
  GpuPrimitive gpu;
  gpu.material = primitive.material;
  if (n > 0) {
    gpu.bounds_min = gpu.bounds_max = primitive.positions.front();
    for (const glm::vec3& p : primitive.positions) {
      gpu.bounds_min = glm::min(gpu.bounds_min, p);
      gpu.bounds_max = glm::max(gpu.bounds_max, p);
    }
  }
  gpu.skin_bounds = skinBounds(primitive);
  gpu.index_count = static_cast<GLsizei>(primitive.indices.size());
  gpu.vertex_count = static_cast<GLsizei>(n);
  gpu.vertex_buffer = GlBuffer::generate();
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(PackedVertex)), vertices.data(),
               GL_STATIC_DRAW);
  gpu.vertex_array = vertexArray(gpu.vertex_buffer, gpu.index_buffer, primitive.indices);
  const std::vector<std::uint32_t> proxy =
      shadowProxyIndices(primitive.positions, primitive.indices, shadowProxyCell_m(primitive.positions));
  gpu.shadow_index_count = static_cast<GLsizei>(proxy.size());
  gpu.shadow_vertex_array = vertexArray(gpu.vertex_buffer, gpu.shadow_index_buffer, proxy);
  glBindVertexArray(0);
  return gpu;
}

GlTexture uploadTexture(const assets::Image& image, const assets::Texture& texture, bool srgb) {
  GlTexture gl_texture = GlTexture::generate();
  glBindTexture(GL_TEXTURE_2D, gl_texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width, image.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, image.rgba8.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, texture.min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, texture.mag_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, texture.wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, texture.wrap_t);
  return gl_texture;
}

}  // namespace

GpuModel::GpuModel(const assets::Model& model) {
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    if (model.skins[s].joints.size() > si::kMaxJoints) {
      throw GfxError(model.name + ": skin " + std::to_string(s) + " has " + std::to_string(model.skins[s].joints.size()) +
                     " joints; the renderer draws at most " + std::to_string(si::kMaxJoints));
    }
  }
  for (const auto& mesh : model.meshes) {
    auto& gpu_mesh = meshes_.emplace_back();
    for (const auto& primitive : mesh.primitives) {
      gpu_mesh.push_back(upload(primitive));
      triangles_ += primitive.indices.size() / 3;
    }
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const auto& node = model.nodes[i];
    if (node.mesh >= 0) draws_.push_back({static_cast<int>(i), node.mesh, node.skin});
  }
  // Textures are uploaded once per colour space they are used in.
  srgb_textures_.resize(model.textures.size());
  linear_textures_.resize(model.textures.size());
  auto valid = [&](int t) {
    return t >= 0 && static_cast<std::size_t>(t) < model.textures.size() && model.textures[t].image >= 0 &&
           static_cast<std::size_t>(model.textures[t].image) < model.images.size();
  };
  for (const auto& material : model.materials) {
    if (valid(material.base_color_texture) && !srgb_textures_[material.base_color_texture]) {
      const auto& t = model.textures[material.base_color_texture];
      srgb_textures_[material.base_color_texture] = uploadTexture(model.images[t.image], t, true);
    }
    if (valid(material.metallic_roughness_texture) && !linear_textures_[material.metallic_roughness_texture]) {
      const auto& t = model.textures[material.metallic_roughness_texture];
      linear_textures_[material.metallic_roughness_texture] = uploadTexture(model.images[t.image], t, false);
    }
  }
  checkGl(("uploading " + model.name).c_str());
}

GLuint GpuModel::baseColorTexture(int texture) const {
  return texture >= 0 && static_cast<std::size_t>(texture) < srgb_textures_.size() ? srgb_textures_[texture].id() : 0;
}

GLuint GpuModel::linearTexture(int texture) const {
  return texture >= 0 && static_cast<std::size_t>(texture) < linear_textures_.size() ? linear_textures_[texture].id() : 0;
}

}  // namespace armtracker::gfx
