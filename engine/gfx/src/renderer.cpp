#include "armtracker/gfx/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "armtracker/gfx/shader_interface.hpp"
#include "armtracker/gfx/shadow_footprint.hpp"

namespace armtracker::gfx {
namespace {

namespace si = shader_interface;

constexpr float kFloorHalfSide_m = 6.0f;

struct RibbonVertex {
  float position[3];
  float color[4];
};

void setVec3(const ShaderProgram& p, const char* name, const glm::vec3& v) { glUniform3fv(p.uniform(name), 1, glm::value_ptr(v)); }
void setMat4(const ShaderProgram& p, const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(p.uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}

std::filesystem::file_time_type newestShader(const std::filesystem::path& dir) {
  std::filesystem::file_time_type newest{};
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    newest = std::max(newest, entry.last_write_time(error));
  }
  return newest;
}

}  // namespace

Renderer::Renderer(std::filesystem::path shader_dir) : shader_dir_(std::move(shader_dir)) {
  joints_ubo_ = GlBuffer::generate();
  glBindBuffer(GL_UNIFORM_BUFFER, joints_ubo_.id());
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(si::kMaxJoints * sizeof(glm::mat4)), nullptr, GL_DYNAMIC_DRAW);

  shadow_depth_ = GlTexture::generate();
  glBindTexture(GL_TEXTURE_2D, shadow_depth_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow_size_, shadow_size_, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  shadow_fbo_ = GlFramebuffer::generate();
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth_.id(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GfxError("shadow map framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  floor_vao_ = GlVertexArray::generate();
  glBindVertexArray(floor_vao_.id());
  floor_vbo_ = GlBuffer::generate();
  glBindBuffer(GL_ARRAY_BUFFER, floor_vbo_.id());
  glEnableVertexAttribArray(si::kPosition);
  glVertexAttribPointer(si::kPosition, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);

  ribbon_vao_ = GlVertexArray::generate();
  glBindVertexArray(ribbon_vao_.id());
  ribbon_vbo_ = GlBuffer::generate();
  glBindBuffer(GL_ARRAY_BUFFER, ribbon_vbo_.id());
  glEnableVertexAttribArray(si::kLinePosition);
  glVertexAttribPointer(si::kLinePosition, 3, GL_FLOAT, GL_FALSE, sizeof(RibbonVertex), nullptr);
  glEnableVertexAttribArray(si::kLineColor);
  glVertexAttribPointer(si::kLineColor, 4, GL_FLOAT, GL_FALSE, sizeof(RibbonVertex),
                        reinterpret_cast<const void*>(offsetof(RibbonVertex, color)));
  glBindVertexArray(0);
  checkGl("Renderer setup");
  shader_time_ = newestShader(shader_dir_);
  programs_ = loadPrograms();
}

Renderer::Programs Renderer::loadPrograms() const {
  const auto& d = shader_dir_;
  Programs p{ShaderProgram(d / "mesh.vert", d / "pbr.frag"), ShaderProgram(d / "mesh.vert", d / "shadow.frag", {"SHADOW_PASS"}),
             ShaderProgram(d / "floor.vert", d / "floor.frag"), ShaderProgram(d / "line.vert", d / "line.frag"),
             ShaderProgram(d / "mesh.vert", d / "unlit.frag")};
  for (const ShaderProgram* program : {&p.mesh, &p.shadow, &p.unlit}) {
    const GLuint block = glGetUniformBlockIndex(program->id(), si::kJointsBlock);
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(program->id(), block, si::kJointsBinding);
  }
  return p;
}

std::string Renderer::reloadIfChanged() {
  const auto newest = newestShader(shader_dir_);
  if (newest <= shader_time_) return {};
  shader_time_ = newest;
  try {
    programs_ = loadPrograms();
    background_key_.reset();  // the floor's shader may be the one that changed
  } catch (const GfxError& e) {
    return e.what();
  }
  return {};
}

Renderer::KeyLight Renderer::keyLight(const FrameScene& scene) const {
  // An orthographic box looking down the key light, fitted across the light to what casts
  // shadows, so the map's texels are spent on it: every node origin (a skinned figure's
  // joints) with a margin for the flesh around them (a hand reaches ~0.2 m past its joint),
  // and the bounds of every rigid mesh where its node puts it. Without a model, a fixed
  // 3.2 m box around the camera target.
  const glm::vec3 centre = scene.camera.target_world;
  const glm::vec3 eye = centre + scene.lights.key_direction * 4.0f;
  const glm::vec3 up = std::abs(scene.lights.key_direction.y) > 0.95f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::mat4 light_from_world = glm::lookAt(eye, centre, up);
  KeyLight light;
  light.world_from_view = glm::inverse(light_from_world);
  if (scene.node_globals.empty()) {
    light.casters_view_xy = {{-1.6f, -1.6f}, {1.6f, -1.6f}, {1.6f, 1.6f}, {-1.6f, 1.6f}};
  } else {
    constexpr float kMargin_m = 0.3f;
    const glm::mat4 light_from_model = light_from_world * scene.world_from_model;
    std::vector<glm::vec3> casters_view;  // node origins, then rigid meshes' box corners
    for (const glm::mat4& node : scene.node_globals) casters_view.emplace_back(light_from_model * node[3]);
    if (scene.gpu_model) {
      for (const GpuDraw& draw : scene.gpu_model->draws()) {
        if (draw.skin >= 0 || static_cast<std::size_t>(draw.node) >= scene.node_globals.size()) continue;
        for (const GpuPrimitive& primitive : scene.gpu_model->meshes()[draw.mesh]) {
          addBoxCorners(light_from_model * scene.node_globals[draw.node], primitive.bounds_min, primitive.bounds_max,
                        casters_view);
        }
      }
    }
    for (const glm::vec3& p : casters_view) {
      for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        light.casters_view_xy.push_back(glm::vec2(p) + kMargin_m * corner);
      }
    }
  }
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec2& p : light.casters_view_xy) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  light.clip_from_world = glm::ortho(lo.x, hi.x, lo.y, hi.y, 0.5f, 8.0f) * light_from_world;
  return light;
}

void Renderer::drawModel(const FrameScene& scene, const ShaderProgram& program, const glm::mat4& clip_from_world,
                         bool depth_only) {
  if (!scene.model || !scene.gpu_model) return;
  setMat4(program, "u_clip_from_world", clip_from_world);
  const auto& materials = scene.model->materials;
  for (const GpuDraw& draw : scene.gpu_model->draws()) {
    const bool skinned = draw.skin >= 0 && static_cast<std::size_t>(draw.skin) < scene.joint_matrices.size();
    if (skinned) {
      const auto& joints = scene.joint_matrices[draw.skin];
      glBindBuffer(GL_UNIFORM_BUFFER, joints_ubo_.id());
      glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(std::min(joints.size(), si::kMaxJoints) * sizeof(glm::mat4)),
                      joints.data());
      glBindBufferBase(GL_UNIFORM_BUFFER, si::kJointsBinding, joints_ubo_.id());
    }
    // glTF §3.7.3.3: a skinned mesh ignores its node's transform; the joints place it.
    const glm::mat4 node_global = !skinned && static_cast<std::size_t>(draw.node) < scene.node_globals.size()
                                      ? scene.node_globals[draw.node]
                                      : glm::mat4(1.0f);
    setMat4(program, "u_world_from_mesh", scene.world_from_model * node_global);
    glUniform1i(program.uniform("u_skinned"), skinned ? 1 : 0);
    if (!depth_only) {
      // Every joint set, so a skin without highlights never shows the previous draw's.
      std::array<float, si::kMaxJoints> highlight{};
      if (skinned && static_cast<std::size_t>(draw.skin) < scene.joint_highlight.size()) {
        const auto& weights = scene.joint_highlight[draw.skin];
        std::copy_n(weights.begin(), std::min(weights.size(), si::kMaxJoints), highlight.begin());
      }
      glUniform1fv(program.uniform("u_joint_highlight"), static_cast<GLsizei>(highlight.size()), highlight.data());
      setVec3(program, "u_highlight_color", scene.highlight_color);
    }
    for (const GpuPrimitive& primitive : scene.gpu_model->meshes()[draw.mesh]) {
      if (!depth_only) {
        const assets::Material fallback;
        const assets::Material& m = primitive.material >= 0 && static_cast<std::size_t>(primitive.material) < materials.size()
                                        ? materials[primitive.material]
                                        : fallback;
        glUniform4fv(program.uniform("u_base_color_factor"), 1, glm::value_ptr(m.base_color_factor));
        glUniform1f(program.uniform("u_metallic_factor"), m.metallic_factor);
        glUniform1f(program.uniform("u_roughness_factor"), m.roughness_factor);
        setVec3(program, "u_emissive_factor", m.emissive_factor);
        const GLuint base = scene.gpu_model->baseColorTexture(m.base_color_texture);
        const GLuint mr = scene.gpu_model->linearTexture(m.metallic_roughness_texture);
        glUniform1i(program.uniform("u_has_base_color_texture"), base ? 1 : 0);
        glUniform1i(program.uniform("u_has_metallic_roughness_texture"), mr ? 1 : 0);
        glActiveTexture(GL_TEXTURE0 + si::kBaseColorUnit);
        glBindTexture(GL_TEXTURE_2D, base);
        glActiveTexture(GL_TEXTURE0 + si::kMetallicRoughnessUnit);
        glBindTexture(GL_TEXTURE_2D, mr);
        glUniform1i(program.uniform("u_alpha_mask"), m.alpha_mode == assets::AlphaMode::kMask ? 1 : 0);
        glUniform1f(program.uniform("u_alpha_cutoff"), m.alpha_cutoff);
        if (m.double_sided) glDisable(GL_CULL_FACE); else glEnable(GL_CULL_FACE);
      }
      // The shadow map takes the coarser proxy of the same vertices (shadow_proxy.hpp).
      glBindVertexArray(depth_only ? primitive.shadow_vertex_array.id() : primitive.vertex_array.id());
      glDrawElements(GL_TRIANGLES, depth_only ? primitive.shadow_index_count : primitive.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
}

void Renderer::drawShadowMap(const FrameScene& scene, const glm::mat4& light_clip_from_world) {
  GLint previous_fbo = 0;
  GLint viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_.id());
  glViewport(0, 0, shadow_size_, shadow_size_);
  glClear(GL_DEPTH_BUFFER_BIT);
  // Back faces only: the lit side's depth never competes with the surface it shades (no acne)
  // and half the triangles skip rasterisation; the meshes are closed, so nothing is lost.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  programs_.shadow.use();
  drawModel(scene, programs_.shadow, light_clip_from_world, true);
  glCullFace(GL_BACK);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void Renderer::drawRibbons(const FrameScene& scene, const glm::mat4& clip_from_world) {
  std::vector<RibbonVertex> vertices;
  const glm::vec3 eye = scene.camera.position();
  auto add_quad = [&](glm::vec3 a, glm::vec3 b, float width, glm::vec4 ca, glm::vec4 cb) {
    glm::vec3 side = glm::cross(b - a, eye - 0.5f * (a + b));
    const float len = glm::length(side);
    if (len < 1e-9f) return;
    side *= 0.5f * width / len;
    const RibbonVertex q[6] = {{{a.x - side.x, a.y - side.y, a.z - side.z}, {ca.r, ca.g, ca.b, ca.a}},
                               {{a.x + side.x, a.y + side.y, a.z + side.z}, {ca.r, ca.g, ca.b, ca.a}},
                               {{b.x + side.x, b.y + side.y, b.z + side.z}, {cb.r, cb.g, cb.b, cb.a}},
                               {{a.x - side.x, a.y - side.y, a.z - side.z}, {ca.r, ca.g, ca.b, ca.a}},
                               {{b.x + side.x, b.y + side.y, b.z + side.z}, {cb.r, cb.g, cb.b, cb.a}},
                               {{b.x - side.x, b.y - side.y, b.z - side.z}, {cb.r, cb.g, cb.b, cb.a}}};
    vertices.insert(vertices.end(), q, q + 6);
  };
  for (const Trail& trail : scene.trails) {
    const std::size_t n = std::min(trail.points_world.size(), trail.age_s.size());
    for (std::size_t i = 1; i < n; ++i) {
      auto alpha = [&](std::size_t k) { return std::clamp(1.0f - trail.age_s[k] / trail.fade_s, 0.0f, 1.0f); };
      if (alpha(i) <= 0.0f) continue;
      add_quad(trail.points_world[i - 1], trail.points_world[i], trail.width_m, glm::vec4(trail.color, alpha(i - 1)),
               glm::vec4(trail.color, alpha(i)));
    }
  }
  for (const Marker& marker : scene.markers) {
    // A 24-gon facing the camera; `up` is any direction not along the line of sight.
    const glm::vec3 to_eye = eye - marker.position_world;
    if (glm::length(to_eye) < 1e-6f || marker.radius_m <= 0.0f) continue;
    const glm::vec3 forward = glm::normalize(to_eye);
    const glm::vec3 hint = std::abs(forward.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 right = glm::normalize(glm::cross(hint, forward)) * marker.radius_m;
    const glm::vec3 up = glm::normalize(glm::cross(forward, right)) * marker.radius_m;
    const glm::vec4& k = marker.color;
    constexpr int kSides = 24;
    for (int i = 0; i < kSides; ++i) {
      const float a0 = 6.2831853f * static_cast<float>(i) / kSides, a1 = 6.2831853f * static_cast<float>(i + 1) / kSides;
      const glm::vec3 corners[3] = {marker.position_world,
                                    marker.position_world + std::cos(a0) * right + std::sin(a0) * up,
                                    marker.position_world + std::cos(a1) * right + std::sin(a1) * up};
      for (const glm::vec3& v : corners) vertices.push_back({{v.x, v.y, v.z}, {k.r, k.g, k.b, k.a}});
    }
  }
  const std::size_t trail_vertices = vertices.size();
  for (const Fan& fan : scene.fans) {
    const glm::vec4& k = fan.fill_color;
    for (std::size_t i = 1; i < fan.arc_world.size(); ++i) {
      for (const glm::vec3& v : {fan.apex_world, fan.arc_world[i - 1], fan.arc_world[i]}) {
        vertices.push_back({{v.x, v.y, v.z}, {k.r, k.g, k.b, k.a}});
      }
      add_quad(fan.arc_world[i - 1], fan.arc_world[i], fan.edge_width_m, fan.edge_color, fan.edge_color);
    }
    if (fan.arc_world.size() < 2) continue;
    add_quad(fan.apex_world, fan.arc_world.front(), fan.edge_width_m, fan.edge_color, fan.edge_color);
    add_quad(fan.apex_world, fan.arc_world.back(), fan.edge_width_m, fan.edge_color, fan.edge_color);
  }
  if (scene.gizmo_world_from_sensor) {
    const glm::mat4& m = *scene.gizmo_world_from_sensor;
    const glm::vec3 origin(m[3]);
    const glm::vec3 colors[3] = {{1.0f, 0.15f, 0.1f}, {0.2f, 1.0f, 0.2f}, {0.2f, 0.4f, 1.0f}};
    for (int axis = 0; axis < 3; ++axis) {
      const glm::vec3 tip = origin + glm::normalize(glm::vec3(m[axis])) * scene.gizmo_length_m;
      add_quad(origin, tip, 0.006f, glm::vec4(colors[axis], 1.0f), glm::vec4(colors[axis], 1.0f));
    }
  }
  if (vertices.empty()) return;
  for (const RibbonVertex& v : vertices) drawn_points_world_.emplace_back(v.position[0], v.position[1], v.position[2]);
  programs_.line.use();
  setMat4(programs_.line, "u_clip_from_world", clip_from_world);
  glBindVertexArray(ribbon_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, ribbon_vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(RibbonVertex)), vertices.data(), GL_STREAM_DRAW);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(trail_vertices));
  // The fans and the gizmo are overlays: drawn through the arm they sit in, so they show.
  glDisable(GL_DEPTH_TEST);
  glDrawArrays(GL_TRIANGLES, static_cast<GLint>(trail_vertices), static_cast<GLsizei>(vertices.size() - trail_vertices));
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

bool Renderer::BackgroundKey::operator==(const BackgroundKey& o) const {
  const auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  const SceneLights &l = lights, &m = o.lights;
  return width == o.width && height == o.height && samples == o.samples && same(clip_from_world, o.clip_from_world) &&
         same(eye, o.eye) && same(target, o.target) && same(floor_height_m, o.floor_height_m) &&
         same(l.key_direction, m.key_direction) && same(l.key_color, m.key_color) && same(l.sky_color, m.sky_color) &&
         same(l.background, m.background) && same(l.exposure, m.exposure);
}

// A square of floor centred under the camera target, lit by the key light: all of it, or
// (FloorPass::kShadowFootprint) only the part the shadow map covers, with its shadow.
void Renderer::drawFloor(const FrameScene& scene, const glm::mat4& clip_from_world, const KeyLight& light, FloorPass pass) {
  const glm::vec3 c(scene.camera.target_world.x, scene.floor_height_m, scene.camera.target_world.z);
  const glm::vec2 lo(c.x - kFloorHalfSide_m, c.z - kFloorHalfSide_m), hi(c.x + kFloorHalfSide_m, c.z + kFloorHalfSide_m);
  const std::vector<glm::vec3> polygon =
      pass == FloorPass::kShadowFootprint
          ? shadowFootprintOnFloor(light.world_from_view, light.casters_view_xy, scene.floor_height_m, lo, hi)
          : std::vector<glm::vec3>{{lo.x, c.y, lo.y}, {lo.x, c.y, hi.y}, {hi.x, c.y, hi.y}, {hi.x, c.y, lo.y}};
  if (polygon.size() < 3) return;
  if (pass == FloorPass::kShadowFootprint) drawn_points_world_.insert(drawn_points_world_.end(), polygon.begin(), polygon.end());
  std::vector<glm::vec3> fan;  // (n - 2) triangles
  for (std::size_t i = 2; i < polygon.size(); ++i) {
    fan.insert(fan.end(), {polygon[0], polygon[i - 1], polygon[i]});
  }
  const ShaderProgram& floor = programs_.floor;
  floor.use();
  setMat4(floor, "u_clip_from_world", clip_from_world);
  setMat4(floor, "u_light_clip_from_world", light.clip_from_world);
  glUniform1i(floor.uniform("u_receive_shadow"), pass == FloorPass::kBackground ? 0 : 1);
  setVec3(floor, "u_floor_color", {0.13f, 0.135f, 0.14f});
  setVec3(floor, "u_line_color", {0.17f, 0.18f, 0.2f});
  setVec3(floor, "u_camera_world", scene.camera.position());
  setVec3(floor, "u_key_direction", scene.lights.key_direction);
  setVec3(floor, "u_key_color", scene.lights.key_color * 0.35f);
  setVec3(floor, "u_sky_color", scene.lights.sky_color);
  glUniform1f(floor.uniform("u_exposure"), scene.lights.exposure);
  glUniform1i(floor.uniform("u_shadow_map"), si::kShadowUnit);
  glBindVertexArray(floor_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, floor_vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(fan.size() * sizeof(glm::vec3)), fan.data(), GL_STREAM_DRAW);
  glDisable(GL_CULL_FACE);
  if (pass != FloorPass::kDepthTested) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(fan.size()));
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

// The clear colour and the floor without its shadow change only with the camera, the lights
// or the target, so they are drawn once into a buffer of the target's own kind and copied in
// each frame: a same-format multisampled blit is a memory copy, where shading the floor is a
// screen's worth of fragments (on llvmpipe, about a fifth of the frame).
void Renderer::drawBackground(const FrameScene& scene, const RenderTarget& target, const glm::mat4& clip_from_world,
                              const KeyLight& light) {
  const BackgroundKey key{target.width(), target.height(),    target.samples(), clip_from_world, scene.camera.position(),
                          scene.camera.target_world, scene.floor_height_m, scene.lights};
  if (!background_key_ || !(*background_key_ == key)) {
    if (!background_key_ || background_key_->width != key.width || background_key_->height != key.height ||
        background_key_->samples != key.samples) {
      background_fbo_.reset();
      background_color_ = GlRenderbuffer::generate();
      glBindRenderbuffer(GL_RENDERBUFFER, background_color_.id());
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, target.samples(), GL_SRGB8_ALPHA8, target.width(), target.height());
      background_fbo_ = GlFramebuffer::generate();
      glBindFramebuffer(GL_FRAMEBUFFER, background_fbo_.id());
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, background_color_.id());
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GfxError("background framebuffer incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, background_fbo_.id());
    const glm::vec3& bg = scene.lights.background;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    drawFloor(scene, clip_from_world, light, FloorPass::kBackground);
    background_key_ = key;
    ++background_version_;
    last_frame_.background_redrawn = true;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, background_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.multisampledFramebuffer());
  glBlitFramebuffer(0, 0, target.width(), target.height(), 0, 0, target.width(), target.height(), GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  target.bind();
  glClear(GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw(const FrameScene& scene, const RenderTarget& target, ShadingMode mode) {
  const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
  const glm::mat4 clip_from_world = scene.camera.clipFromWorld(aspect);
  const KeyLight light = keyLight(scene);
  const glm::mat4& light_clip_from_world = light.clip_from_world;
  last_frame_ = {target.multisampledFramebuffer(), target.width(), target.height(), false, false, std::nullopt};
  drawn_points_world_.clear();
  target.bind();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glEnable(GL_MULTISAMPLE);
  if (mode == ShadingMode::kFull) drawShadowMap(scene, light_clip_from_world);
  const glm::vec3& bg = scene.lights.background;
  const glm::vec3 eye = scene.camera.position();
  // Seen from above, the floor can hide nothing (the figure stands on it): it is background,
  // drawn with neither depth test nor depth write, and the figure paints over it. From below,
  // it is drawn last and depth-tested, and hides the figure as a real floor would.
  const bool below_floor = eye.y < scene.floor_height_m;
  if (mode == ShadingMode::kFull && !below_floor) {
    drawBackground(scene, target, clip_from_world, light);
    last_frame_.over_background = true;
  } else {
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  if (mode == ShadingMode::kUnlitBaseline) {
    programs_.unlit.use();
    glEnable(GL_CULL_FACE);
    drawModel(scene, programs_.unlit, clip_from_world, false);
    return;
  }
  const auto& lights = scene.lights;
  glActiveTexture(GL_TEXTURE0 + si::kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_depth_.id());
  if (!below_floor) drawFloor(scene, clip_from_world, light, FloorPass::kShadowFootprint);

  // The figure, depth-tested against itself only.
  const ShaderProgram& mesh = programs_.mesh;
  mesh.use();
  setMat4(mesh, "u_light_clip_from_world", light_clip_from_world);
  setVec3(mesh, "u_camera_world", eye);
  setVec3(mesh, "u_key_direction", lights.key_direction);
  setVec3(mesh, "u_key_color", lights.key_color);
  setVec3(mesh, "u_fill_direction", lights.fill_direction);
  setVec3(mesh, "u_fill_color", lights.fill_color);
  setVec3(mesh, "u_sky_color", lights.sky_color);
  setVec3(mesh, "u_ground_color", lights.ground_color);
  glUniform1f(mesh.uniform("u_exposure"), lights.exposure);
  glUniform1i(mesh.uniform("u_base_color_texture"), si::kBaseColorUnit);
  glUniform1i(mesh.uniform("u_metallic_roughness_texture"), si::kMetallicRoughnessUnit);
  glUniform1i(mesh.uniform("u_shadow_map"), si::kShadowUnit);
  drawModel(scene, mesh, clip_from_world, false);
  if (below_floor) drawFloor(scene, clip_from_world, light, FloorPass::kDepthTested);

  drawRibbons(scene, clip_from_world);
  if (last_frame_.over_background && addFigureBounds(scene, drawn_points_world_)) {
    last_frame_.region = screenRegion(drawn_points_world_, clip_from_world, target.width(), target.height());
  }
}

bool Renderer::addFigureBounds(const FrameScene& scene, std::vector<glm::vec3>& points_world) const {
  if (!scene.model || !scene.gpu_model) return true;
  for (const GpuDraw& draw : scene.gpu_model->draws()) {
    // As drawModel decides it: skinned by the frame's joint matrices, else rigid at its node.
    const bool skinned = draw.skin >= 0 && static_cast<std::size_t>(draw.skin) < scene.joint_matrices.size();
    const glm::mat4 node_global = !skinned && static_cast<std::size_t>(draw.node) < scene.node_globals.size()
                                      ? scene.node_globals[draw.node]
                                      : glm::mat4(1.0f);
    for (const GpuPrimitive& primitive : scene.gpu_model->meshes()[draw.mesh]) {
      if (!skinned) {
        addBoxCorners(scene.world_from_model * node_global, primitive.bounds_min, primitive.bounds_max, points_world);
      } else if (!addSkinnedCorners(primitive.skin_bounds, scene.world_from_model, scene.joint_matrices[draw.skin],
                                    si::kMaxJoints, points_world)) {
        return false;
      }
    }
  }
  return true;
}

void Renderer::resolve(const RenderTarget& target) {
  glEnable(GL_FRAMEBUFFER_SRGB);  // as draw() leaves it: the resolve averages in linear
  const LastFrame& f = last_frame_;
  const bool this_target = f.target_fbo == target.multisampledFramebuffer() && f.width == target.width() &&
                           f.height == target.height();
  // The target's resolved image still holds the background outside what the previous frame
  // resolved, if that frame was ours, over the same background, and nothing has resolved
  // into the target since. Then this frame's rectangle and the previous one's (which the
  // background must reclaim) are all that change.
  const bool partial = this_target && f.over_background && !f.background_redrawn && f.region && resolved_.region &&
                       resolved_.target_fbo == target.multisampledFramebuffer() &&
                       resolved_.resolve_count == target.resolveCount() &&
                       resolved_.background_version == background_version_;
  if (partial) {
    const PixelRect& a = *f.region;
    const PixelRect& b = *resolved_.region;
    target.resolve({std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)});
  } else {
    target.resolve();
  }
  resolved_ = {target.multisampledFramebuffer(), target.resolveCount(), background_version_,
               this_target && f.over_background ? f.region : std::nullopt};
}

}  // namespace armtracker::gfx
