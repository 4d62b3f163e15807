// Per-fragment opacity of a transparent tube: the volumetric traveled distance (§4.2, mirrors
// core/volumetric_opacity.h) when u_sigma > 0, else the constant u_alpha; times the
// longitudinal opacity kernel (§3.4, per ring) and the transfer function's opacity at the
// fragment's value (focus + context). Needs the mesh.vert outputs, shading.glsl's PI and pulse.glsl.
in vec3 v_world;
in vec3 v_normal;
in float v_value;
flat in float v_facing;
in float v_glyph_value;
in vec3 v_glyph_position;
in vec3 v_frame_normal;
in vec3 v_frame_binormal;
in float v_radius;
in float v_opacity;
#if FC_AO
in float v_occlusion;
#define OCCLUSION v_occlusion
#else
#define OCCLUSION 0.0
#endif
#if FC_PULSE
in float v_arc;
#define ARC v_arc
#else
#define ARC 0.0
#endif

uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform sampler1D u_transfer;
uniform float u_roughness;
uniform sampler3D u_distance;        // psi_in, psi_out, layer
uniform sampler1D u_layer_of_value;  // attribute value -> layer texture coordinate
uniform float u_table_radius;        // bounding circle, glyph units
uniform float u_sigma;               // absorption coefficient; 0: constant u_alpha
uniform float u_alpha;
uniform sampler1D u_opacity_map;     // transfer-function opacity over the value
#if FC_AO
uniform sampler1D u_ao_opacity_map;  // opacity over the line AO (density peeling)
#endif
#ifndef FC_DEPTH_OPACITY
#define FC_DEPTH_OPACITY 0
#endif
#if FC_DEPTH_OPACITY
uniform float u_depth_opacity[4];  // opacity at four eye distances over u_depth_range
uniform vec2 u_depth_range;
#endif

#include "exact_fragment.glsl"

// Which side of its triangle a fragment shows (+1: the front): in exact mode from the
// triangle's plane, else from the provoking vertex (mesh.vert).
float fragment_facing() {
#if FC_EXACT
  bool front;
  exact_plane(front);
  return front ? 1.0 : -1.0;
#else
  return v_facing;
#endif
}

// The fragment's depth: in exact mode from its triangle's plane (to be written to
// gl_FragDepth first thing: begin_exact_fragment), else the rasterizer's.
float fragment_depth() {
#if FC_EXACT
  bool front;
  return exact_depth(exact_point(exact_plane(front)));
#else
  return gl_FragCoord.z;
#endif
}

// Exact mode: back faces culled where the pass culls them, and the depth written. False:
// the fragment is discarded.
bool begin_exact_fragment(float depth) {
#if FC_EXACT
  gl_FragDepth = depth;
  return !(u_cull_back && fragment_facing() < 0.0);
#else
  return true;
#endif
}

const float MAX_INV_SIN = 5.0;

vec3 view_ray() { return u_orthographic ? u_view_dir : normalize(v_world - u_eye); }

// Distance from the eye along the view ray (orthographic: along the view direction); in exact
// mode to the point on the triangle's plane, so the moments are the same in a tile.
float moment_distance() {
#if FC_EXACT
  bool front;
  vec3 p = exact_point(exact_plane(front));
#else
  vec3 p = v_world;
#endif
  return u_orthographic ? dot(p - u_eye, u_view_dir) : length(p - u_eye);
}

// -1 when the projected ray misses the bounding circle (the fragment is discarded).
float modulated(float alpha) {
  float pulse = pulse_width() ? 1.0 : pulse_factor(ARC);  // per fragment: the smooth variant
  float by_value = texture(u_opacity_map, clamp(v_value, 0.0, 1.0)).r;
#if FC_AO
  by_value *= texture(u_ao_opacity_map, clamp(OCCLUSION, 0.0, 1.0)).r;
#endif
#if FC_DEPTH_OPACITY
  float t = 3.0 * clamp((moment_distance() - u_depth_range.x) / max(u_depth_range.y - u_depth_range.x, 1e-6), 0.0, 1.0);
  int k = min(int(t), 2);
  by_value *= mix(u_depth_opacity[k], u_depth_opacity[k + 1], t - float(k));
#endif
  return alpha * v_opacity * pulse * by_value;
}

float fragment_alpha(vec3 ray) {
  if (cut_off(v_world, u_eye, u_view_dir)) return -1.0;  // removed, as if not there
  if (!(u_sigma > 0.0)) return modulated(u_alpha);
  vec3 nrm = normalize(v_frame_normal);
  vec3 bin = normalize(v_frame_binormal - dot(v_frame_binormal, nrm) * nrm);
  vec3 tangent = cross(nrm, bin);
  vec3 across = ray - dot(ray, tangent) * tangent;
  float sin_angle = length(across);
  float inv_sin = sin_angle > 1.0 / MAX_INV_SIN ? 1.0 / sin_angle : MAX_INV_SIN;
  if (!(sin_angle > 0.0)) return -1.0;
  vec3 rel = v_glyph_position;  // centre and position are close: their difference, not each, is interpolated
  vec2 o = vec2(dot(rel, nrm), dot(rel, bin));
  vec2 d = normalize(vec2(dot(across, nrm), dot(across, bin)));
  float b = dot(o, d), c = dot(o, o) - u_table_radius * u_table_radius;
  float disc = b * b - c;
  if (!(disc > 0.0)) return -1.0;
  float s = sqrt(disc);
  vec2 p_in = o + (-b - s) * d, p_out = o + (-b + s) * d;
  float psi_in = atan(p_in.y, p_in.x), psi_out = atan(p_out.y, p_out.x);
  float layer = texture(u_layer_of_value, clamp(v_glyph_value, 0.0, 1.0)).r;
  float in_plane = texture(u_distance, vec3((psi_in + PI) / (2.0 * PI), (psi_out + PI) / (2.0 * PI), layer)).r;
  return modulated(1.0 - exp(-u_sigma * in_plane * v_radius * inv_sin));
}

vec3 fragment_color(vec3 ray) {
  vec3 n = fragment_facing() * normalize(v_normal);  // by the triangle's facing, as in mesh.frag
  vec3 v = -ray;
  vec3 base = texture(u_transfer, color_input(v_value, v_world, u_eye, u_view_dir, u_orthographic)).rgb;
  return occluded(shade_surface(n, v, v_world, base, u_roughness), OCCLUSION);
}
