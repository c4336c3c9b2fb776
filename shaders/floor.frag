#version 330 core
// Anti-aliased grid lines (10 cm minor, 1 m major) from screen-space derivatives, fading with
// distance, on a matte floor that receives the key light's shadow. The colours come lit and
// tone-mapped from floor.vert; the blends between them happen after the tone curve, which
// differs from blending before it only inside the shadow's penumbra and the lines' edges.
in vec3 v_world_position;
in vec4 v_light_clip;
flat in vec3 v_lit_color;
flat in vec3 v_shadowed_color;
flat in vec3 v_line_color;
uniform vec3 u_camera_world;
uniform sampler2DShadow u_shadow_map;
uniform bool u_receive_shadow;  // false for the cached background (renderer.cpp), drawn unshadowed
out vec4 o_color;

// Coverage of grid lines one pixel wide, spacing in metres, w = fwidth of the coordinate.
float gridLine(vec2 coord, vec2 w, float spacing) {
  vec2 c = coord / spacing;
  vec2 g = abs(fract(c - 0.5) - 0.5) / max(w / spacing, vec2(1e-6));
  return 1.0 - min(min(g.x, g.y), 1.0);
}

void main() {
  vec3 p = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
  // One hardware-filtered comparison (GL_LINEAR: a 2x2 bilinear PCF), and only inside the
  // light's box.
  float lit = 1.0;
  if (u_receive_shadow && all(greaterThan(p.xy, vec2(0.0))) && all(lessThan(p.xy, vec2(1.0)))) lit = texture(u_shadow_map, vec3(p.xy, p.z - 0.001));
  vec3 color = mix(v_shadowed_color, v_lit_color, lit);
  float distance_m = length(v_world_position.xz - u_camera_world.xz);
  float fade = 1.0 - smoothstep(3.0, 9.0, distance_m);
  vec2 w = fwidth(v_world_position.xz);
  float line = max(gridLine(v_world_position.xz, w, 0.1) * 0.35, gridLine(v_world_position.xz, w, 1.0));
  o_color = vec4(mix(color, v_line_color, line * fade), 1.0);
}
