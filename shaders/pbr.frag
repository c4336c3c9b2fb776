#version 330 core
// glTF PBR metallic-roughness (glTF 2.0 spec, Appendix B): GGX distribution, Smith-GGX
// correlated visibility, Schlick Fresnel; a shadowed key light, an unshadowed diffuse fill and a
// sky/ground hemisphere ambient. Output is linear; the sRGB framebuffer encodes it.
in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_uv0;
in vec4 v_light_clip;
in float v_highlight;  // skin weight on highlighted joints (mesh.vert)

uniform vec4 u_base_color_factor;
uniform float u_metallic_factor;
uniform float u_roughness_factor;
uniform vec3 u_emissive_factor;
uniform bool u_has_base_color_texture;
uniform bool u_has_metallic_roughness_texture;
uniform sampler2D u_base_color_texture;          // sRGB texture: sampled as linear
uniform sampler2D u_metallic_roughness_texture;  // G = roughness, B = metallic
uniform bool u_alpha_mask;
uniform float u_alpha_cutoff;
uniform vec3 u_highlight_color;  // linear RGB

uniform vec3 u_camera_world;
uniform vec3 u_key_direction;  // unit, from the surface toward the light
uniform vec3 u_key_color;
uniform vec3 u_fill_direction;
uniform vec3 u_fill_color;
uniform vec3 u_sky_color;
uniform vec3 u_ground_color;
uniform sampler2DShadow u_shadow_map;

out vec4 o_color;

// Filmic tone curve (Narkowicz 2015 fit of ACES) with exposure: keeps lit skin from clipping.
uniform float u_exposure;
vec3 toneMap(vec3 linear_color) {
  vec3 x = linear_color * u_exposure;
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

const float kPi = 3.14159265;

float shadowFactor(vec3 normal) {
  vec3 p = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // Slope-scaled bias; one bilinear comparison (GL_LINEAR: a 2x2-texel PCF). The shadow map
  // holds back faces (renderer.cpp), so the bias only has to cover the filter's footprint.
  float bias = 0.0005 + 0.0015 * (1.0 - clamp(dot(normal, u_key_direction), 0.0, 1.0));
  return texture(u_shadow_map, vec3(p.xy, p.z - bias));
}

vec3 brdf(vec3 n, vec3 v, vec3 l, vec3 albedo, float metallic, float roughness) {
  vec3 h = normalize(v + l);
  float n_l = clamp(dot(n, l), 0.0, 1.0);
  float n_v = clamp(abs(dot(n, v)), 1e-4, 1.0);
  float n_h = clamp(dot(n, h), 0.0, 1.0);
  float v_h = clamp(dot(v, h), 0.0, 1.0);
  float a = roughness * roughness;
  float a2 = a * a;
  float denominator = n_h * n_h * (a2 - 1.0) + 1.0;
  float d = a2 / (kPi * denominator * denominator);
  float vis = 0.5 / (n_l * sqrt(n_v * n_v * (1.0 - a2) + a2) + n_v * sqrt(n_l * n_l * (1.0 - a2) + a2) + 1e-5);
  vec3 f0 = mix(vec3(0.04), albedo, metallic);
  float m = 1.0 - v_h;
  float m2 = m * m;
  vec3 f = f0 + (1.0 - f0) * (m2 * m2 * m);
  vec3 diffuse = (1.0 - f) * (1.0 - metallic) * albedo / kPi;
  return (diffuse + f * d * vis) * n_l;
}

void main() {
  vec4 base = u_base_color_factor;
  if (u_has_base_color_texture) base *= texture(u_base_color_texture, v_uv0);
  // The highlight (the tracked arm) takes over where kHighlightBorder of the surface follows
  // its joints: one clean line a little below the shoulder, not a tint fading over the chest
  // (at 0.5 the line would run through the armpit, where the shoulder's blend is widest).
  // fwidth makes the line one pixel wide, anti-aliased like an edge.
  const float kHighlightBorder = 0.8;
  float border_width = max(fwidth(v_highlight), 1e-4);
  base.rgb = mix(base.rgb, u_highlight_color,
                 smoothstep(kHighlightBorder - 0.5 * border_width, kHighlightBorder + 0.5 * border_width, v_highlight));
  if (u_alpha_mask && base.a < u_alpha_cutoff) discard;
  float metallic = u_metallic_factor;
  float roughness = u_roughness_factor;
  if (u_has_metallic_roughness_texture) {
    vec4 mr = texture(u_metallic_roughness_texture, v_uv0);
    roughness *= mr.g;
    metallic *= mr.b;
  }
  roughness = clamp(roughness, 0.04, 1.0);
  vec3 n = normalize(v_world_normal);
  vec3 v = normalize(u_camera_world - v_world_position);
  if (!gl_FrontFacing) n = -n;  // double-sided materials light their back faces too
  vec3 color = kPi * u_key_color * brdf(n, v, u_key_direction, base.rgb, metallic, roughness) * shadowFactor(n);
  // The fill only lifts the shadowed side: diffuse alone (its highlight would be a second,
  // fainter one beside the key's), which halves the lighting cost per pixel.
  color += u_fill_color * (1.0 - metallic) * base.rgb * clamp(dot(n, u_fill_direction), 0.0, 1.0);
  float up = n.y * 0.5 + 0.5;
  color += base.rgb * (1.0 - 0.5 * metallic) * mix(u_ground_color, u_sky_color, up);
  color += u_emissive_factor;
  o_color = vec4(toneMap(color), base.a);
}
