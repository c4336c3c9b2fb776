#version 330 core
// The floor: one quad at the model's feet, drawn with a procedural grid. Its colours are the
// same for every pixel, so they are lit and tone-mapped here, once per vertex, and reach the
// fragment stage flat: on a software rasteriser per-pixel work is what a frame pays for.
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_world;
uniform mat4 u_light_clip_from_world;
uniform vec3 u_floor_color;
uniform vec3 u_line_color;
uniform vec3 u_key_direction;
uniform vec3 u_key_color;
uniform vec3 u_sky_color;
out vec3 v_world_position;
out vec4 v_light_clip;
flat out vec3 v_lit_color;       // display-referred (after the tone curve)
flat out vec3 v_shadowed_color;
flat out vec3 v_line_color;

// Filmic tone curve (Narkowicz 2015 fit of ACES) with exposure: the same as pbr.frag's.
uniform float u_exposure;
vec3 toneMap(vec3 linear_color) {
  vec3 x = linear_color * u_exposure;
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
  v_world_position = a_position;
  v_light_clip = u_light_clip_from_world * vec4(a_position, 1.0);
  gl_Position = u_clip_from_world * vec4(a_position, 1.0);
  float n_l = max(u_key_direction.y, 0.0);
  v_lit_color = toneMap(u_floor_color * (u_key_color * n_l + u_sky_color));
  v_shadowed_color = toneMap(u_floor_color * u_sky_color);
  v_line_color = toneMap(u_line_color);
}
