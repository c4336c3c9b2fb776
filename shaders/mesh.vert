#version 330 core
// Every mesh draw: glTF linear blend skinning on the GPU (glTF 2.0 §3.7.3.3), the same
// formula as assets/skinning's CPU reference. Attribute locations and block names are the
// ones in engine/gfx/include/armtracker/gfx/shader_interface.hpp.
//   SHADOW_PASS: depth only, from the key light.
//   SKIN_CAPTURE: also write the skinned model-space position and normal for transform
//     feedback (the GPU-vs-CPU skinning test).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv0;
layout(location = 3) in uvec4 a_joints;
layout(location = 4) in vec4 a_weights;

layout(std140) uniform Joints {
  mat4 u_joint_matrices[128];  // model_from_joint * inverse bind matrix, per skin joint
};

uniform mat4 u_world_from_mesh;  // model placement, times the node's global for rigid meshes
uniform mat4 u_clip_from_world;  // camera (or, in SHADOW_PASS, the light)
uniform bool u_skinned;

#ifdef SKIN_CAPTURE
out vec3 tf_position;
out vec3 tf_normal;
#endif

#ifndef SHADOW_PASS
uniform mat4 u_light_clip_from_world;
// Per skin joint: how much it is highlighted, in [0, 1] (renderer.hpp, FrameScene::joint_highlight).
uniform float u_joint_highlight[128];
out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_uv0;
out vec4 v_light_clip;
out float v_highlight;  // the vertex's skin weight on highlighted joints, in [0, 1]
#endif

// The cofactor matrix is det(m) times the inverse transpose: it keeps normals normal under
// non-uniform scale like the inverse transpose does (up to a length the fragment stage
// normalises), for three cross products instead of a matrix inverse per vertex. The sign of
// det keeps a mirroring joint from turning normals inward.
mat3 normalMatrix(mat3 m) {
  mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  return dot(m[0], cofactor[0]) < 0.0 ? -cofactor : cofactor;
}

void main() {
  mat4 skin = mat4(1.0);
  if (u_skinned) {
    skin = a_weights.x * u_joint_matrices[a_joints.x] + a_weights.y * u_joint_matrices[a_joints.y] +
           a_weights.z * u_joint_matrices[a_joints.z] + a_weights.w * u_joint_matrices[a_joints.w];
  }
  mat4 world_from_vertex = u_world_from_mesh * skin;
  vec4 world = world_from_vertex * vec4(a_position, 1.0);
  gl_Position = u_clip_from_world * world;
#ifdef SKIN_CAPTURE
  tf_position = world.xyz;
  tf_normal = normalize(normalMatrix(mat3(world_from_vertex)) * a_normal);
#endif
#ifndef SHADOW_PASS
  v_world_position = world.xyz;
  v_world_normal = normalMatrix(mat3(world_from_vertex)) * a_normal;
  v_uv0 = a_uv0;
  v_light_clip = u_light_clip_from_world * world;
  v_highlight = u_skinned ? dot(a_weights, vec4(u_joint_highlight[a_joints.x], u_joint_highlight[a_joints.y],
                                                u_joint_highlight[a_joints.z], u_joint_highlight[a_joints.w]))
                          : 0.0;
#endif
}
