#version 450 core
// Illuminated lines, one program per pass (LINE_PASS): 0 opaque, 1 MBOIT moments, 2 MBOIT
// resolve, 3 blended, 4 depth peeling; halos are drawn by pass 0 with LINE_HALO 1 (their colour,
// unshaded) or 2 (invisible: depth alone, colour writes off). Shading is looked up in
// the texture-encoded Phong model (core/illuminated_lines.h) by s = L.T and t = V.T; the
// colour comes from the transfer function over the colour value (or the depth), the opacity
// from the opacity map over the opacity value.
#include "shading.glsl"
#include "pulse.glsl"
// Compiled in (renderer/line_pass.cpp), so a halo's fragments skip the line's shading: llvmpipe
// runs both sides of a branch on a uniform.
#ifndef LINE_HALO
#define LINE_HALO 0
#endif
#if LINE_PASS == 1 || LINE_PASS == 2
#include "moment_oit.glsl"
#endif

in vec3 v_world;
in vec3 v_tangent;
in float v_color_value;
in float v_opacity_value;
in float v_arc;
in float v_occlusion;
flat in float v_segment_pulse;
in float v_side;

uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform sampler2D u_shading;      // (ambient + diffuse, specular) over ((s + 1) / 2, (t + 1) / 2)
uniform float u_ambient;
uniform sampler1D u_transfer;
uniform sampler1D u_opacity_map;
uniform float u_alpha;
uniform bool u_halo_strips;       // the halo as the two strips beside the line (exact mode)
uniform vec4 u_halo_color;       // opaque halos: the background, its alpha included
uniform float u_width_scale;     // the halo ratio while drawing halos
uniform bool u_pulse_per_segment;
uniform vec2 u_depth_range;       // eye distances the depth opacity spans (transparent geometry)
#if FC_AO
uniform sampler1D u_ao_opacity_map;
#endif
#if FC_DEPTH_OPACITY
uniform float u_depth_opacity[4];
#endif

#if LINE_PASS == 0
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal;
#elif LINE_PASS == 1
layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_b;
layout(location = 2) out vec4 out_b_extra;
#elif LINE_PASS == 2
uniform sampler2D u_b0;
uniform sampler2D u_b;
uniform sampler2D u_b_extra;
layout(location = 0) out vec4 out_accum;
#elif LINE_PASS == 3 || LINE_PASS == 4
layout(location = 0) out vec4 out_color;
#endif
#if LINE_PASS == 4
uniform sampler2D u_previous_depth;
uniform sampler2D u_opaque_depth;
#endif

float eye_distance() { return u_orthographic ? dot(v_world - u_eye, u_view_dir) : length(v_world - u_eye); }
float share_of(vec2 range) { return clamp((eye_distance() - range.x) / max(range.y - range.x, 1e-6), 0.0, 1.0); }

// Per segment (flat) or per fragment (smooth).
float line_pulse() { return u_pulse_per_segment ? v_segment_pulse : pulse_factor(v_arc); }

// Diffuse plus specular light from direction l, by the texture.
vec2 line_light(vec3 t, vec3 v, vec3 l) {
  return texture(u_shading, vec2(dot(l, t), dot(v, t)) * 0.5 + 0.5).rg;
}

vec3 line_color() {
#if LINE_HALO
  return u_halo_color.rgb;
#else
  vec3 t = normalize(v_tangent);
  vec3 v = u_orthographic ? -u_view_dir : normalize(u_eye - v_world);
  vec3 base = texture(u_transfer, color_input(v_color_value, v_world, u_eye, u_view_dir, u_orthographic)).rgb;
  vec3 c = u_ambient * base;
#if FC_HEADLIGHT
  vec2 k = line_light(t, v, v);
  c += (k.r - u_ambient) * base + k.g;
#endif
#if FC_POINT_LIGHTS > 0
  for (int i = 0; i < FC_POINT_LIGHTS; ++i) {
    vec3 to_light = u_light_position[i] - v_world;
    float d2 = max(dot(to_light, to_light), 1e-8);
    vec2 k = line_light(t, v, to_light * inversesqrt(d2));
    c += ((k.r - u_ambient) * base + k.g) * u_light_radiance[i] / d2;
  }
#endif
  return occluded(c, v_occlusion);
#endif
}

// -1: cut off (not there at all).
float line_alpha() {
  if (cut_off(v_world, u_eye, u_view_dir)) return -1.0;
  float pulse = pulse_width() ? 1.0 : line_pulse();
  float a = u_alpha * pulse * texture(u_opacity_map, clamp(v_opacity_value, 0.0, 1.0)).r;
#if FC_AO
  a *= texture(u_ao_opacity_map, clamp(v_occlusion, 0.0, 1.0)).r;
#endif
#if FC_DEPTH_OPACITY
  float x = 3.0 * share_of(u_depth_range);
  int k = min(int(x), 2);
  a *= mix(u_depth_opacity[k], u_depth_opacity[k + 1], x - float(k));
#endif
  return a;
}

void main() {
  // A halo is the ring around its line: inside, the line itself is drawn (or seen through).
#if LINE_HALO
  if (!u_halo_strips && abs(v_side) * u_width_scale < 1.0) discard;
#endif
#if LINE_PASS == 0
  if (cut_off(v_world, u_eye, u_view_dir)) discard;
  if (!pulse_width() && line_pulse() <= 0.0) discard;  // a dash: opaque lines (and their halos) are there or not
#if LINE_HALO == 2
  return;  // an invisible halo: its depth alone (the pass writes no colour)
#endif
  out_color = vec4(line_color(), LINE_HALO != 0 ? u_halo_color.a : 1.0);
  // The outline pass reads a normal: the one facing the viewer most, across the line.
  vec3 t = normalize(v_tangent);
  vec3 v = u_orthographic ? -u_view_dir : normalize(u_eye - v_world);
  vec3 n = v - t * dot(v, t);
  out_normal = vec4(dot(n, n) > 1e-12 ? normalize(n) : v, eye_distance(v_world, u_eye, u_view_dir, u_orthographic));
#elif LINE_PASS == 1
  float alpha = line_alpha();
  if (alpha <= 0.0) discard;
  float a = absorbance_of(alpha);
  out_b0 = a;
  moments_of(moment_depth(eye_distance()), a, out_b, out_b_extra);
#elif LINE_PASS == 2
  float alpha = line_alpha();
  if (alpha <= 0.0) discard;
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 b_extra = MOMENT_COUNT > 4 ? texelFetch(u_b_extra, px, 0) : vec4(0.0);
  float tr = transmittance_at(texelFetch(u_b0, px, 0).r, texelFetch(u_b, px, 0), b_extra, moment_depth(eye_distance()));
  out_accum = vec4(line_color() * alpha * tr, alpha * tr);
#elif LINE_PASS == 3
  float alpha = line_alpha();
  if (alpha <= 0.0) discard;
  out_color = vec4(line_color() * alpha, alpha);
#elif LINE_PASS == 4
  ivec2 px = ivec2(gl_FragCoord.xy);
  if (gl_FragCoord.z <= texelFetch(u_previous_depth, px, 0).r || gl_FragCoord.z >= texelFetch(u_opaque_depth, px, 0).r) discard;
  float alpha = line_alpha();
  if (alpha < 0.0) discard;
  out_color = vec4(line_color() * alpha, alpha);
#endif
}
