#include "armtracker/gfx/skin_capture.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "armtracker/gfx/shader_interface.hpp"

namespace armtracker::gfx {

SkinCapture::SkinCapture(const std::filesystem::path& shader_dir)
    : program_(shader_dir / "mesh.vert", shader_dir / "shadow.frag", {"SHADOW_PASS", "SKIN_CAPTURE"},
               {"tf_position", "tf_normal"}) {
  const GLuint block = glGetUniformBlockIndex(program_.id(), shader_interface::kJointsBlock);
  if (block != GL_INVALID_INDEX) glUniformBlockBinding(program_.id(), block, shader_interface::kJointsBinding);
}

SkinnedVertices SkinCapture::run(const GpuPrimitive& primitive, const std::vector<glm::mat4>& joint_matrices,
                                 const glm::mat4& world_from_mesh) {
  const auto count = static_cast<std::size_t>(primitive.vertex_count);
  const GlBuffer joints = GlBuffer::generate();
  glBindBuffer(GL_UNIFORM_BUFFER, joints.id());
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(shader_interface::kMaxJoints * sizeof(glm::mat4)), nullptr,
               GL_STATIC_DRAW);
  const std::size_t used = std::min(joint_matrices.size(), shader_interface::kMaxJoints);
  if (used) glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(used * sizeof(glm::mat4)), joint_matrices.data());
  glBindBufferBase(GL_UNIFORM_BUFFER, shader_interface::kJointsBinding, joints.id());
  const GlBuffer feedback = GlBuffer::generate();
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback.id());
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(count * 6 * sizeof(float)), nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback.id());

  target_.bind();
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_world_from_mesh"), 1, GL_FALSE, glm::value_ptr(world_from_mesh));
  const glm::mat4 identity(1.0f);
  glUniformMatrix4fv(program_.uniform("u_clip_from_world"), 1, GL_FALSE, glm::value_ptr(identity));
  glUniform1i(program_.uniform("u_skinned"), joint_matrices.empty() ? 0 : 1);
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(primitive.vertex_array.id());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, primitive.vertex_count);
  glEndTransformFeedback();
  glBindVertexArray(0);
  glDisable(GL_RASTERIZER_DISCARD);

  std::vector<float> data(count * 6);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
  checkGl("skin capture");
  SkinnedVertices out;
  out.positions.resize(count);
  out.normals.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    out.positions[i] = {data[6 * i], data[6 * i + 1], data[6 * i + 2]};
    out.normals[i] = {data[6 * i + 3], data[6 * i + 4], data[6 * i + 5]};
  }
  return out;
}

}  // namespace armtracker::gfx
