#pragma once
// The names and locations the C++ side and shaders/ agree on, in one place.
#include <cstddef>

namespace armtracker::gfx::shader_interface {

// Vertex attributes of mesh.vert (layout(location = N)).
inline constexpr unsigned kPosition = 0;  // vec3, model units
inline constexpr unsigned kNormal = 1;    // vec3
inline constexpr unsigned kUv0 = 2;       // vec2
inline constexpr unsigned kJoints = 3;    // uvec4 (integer attribute)
inline constexpr unsigned kWeights = 4;   // vec4
// line.vert
inline constexpr unsigned kLinePosition = 0;  // vec3, world
inline constexpr unsigned kLineColor = 1;     // vec4, linear RGBA

// The std140 block of joint matrices and its binding point.
inline constexpr const char* kJointsBlock = "Joints";
inline constexpr unsigned kJointsBinding = 0;
inline constexpr std::size_t kMaxJoints = 128;  // u_joint_matrices[128] and u_joint_highlight[128] in mesh.vert

// Texture units.
inline constexpr int kBaseColorUnit = 0;
inline constexpr int kMetallicRoughnessUnit = 1;
inline constexpr int kShadowUnit = 2;

}  // namespace armtracker::gfx::shader_interface
