// Per-fragment opacity of a transparent tube: the volumetric traveled distance (§4.2, mirrors
// core/volumetric_opacity.h, with the point and the ray put in the tube's frame at the
// vertices: glyph_plane_inputs) when u_sigma > 0, else the constant u_alpha; times the
// longitudinal opacity kernel (§3.4, per ring) and the transfer function's opacity at the
// fragment's value (focus + context). Needs the mesh.vert outputs, shading.glsl's PI and pulse.glsl.
in vec3 v_world;
in vec3 v_normal;
in float v_value;
in float v_contour;
flat in float v_facing;
in float v_glyph_value;
in vec2 v_glyph_plane;  // mesh.vert: the glyph-plane coordinates and the view ray in the frame
in vec3 v_frame_ray;
in float v_radius;
in float v_opacity;
#if FC_AO
in float v_occlusion;
#endif
#if FC_PULSE
in float v_arc;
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
// The renderer compiles a variant per opacity model (renderer/passes.h draw_surfaces).
#ifndef FC_VOLUMETRIC
#define FC_VOLUMETRIC 1
#endif
#ifndef FC_DEPTH_OPACITY
#define FC_DEPTH_OPACITY 0
#endif
#if FC_DEPTH_OPACITY
uniform float u_depth_opacity[4];  // opacity at four eye distances over u_depth_range
uniform vec2 u_depth_range;
#endif

#include "exact_fragment.glsl"
#include "stripes.glsl"

// What a fragment's opacity is made of. Interpolated by the rasterizer; in exact mode, where
// the pass sums what it computes (the MBOIT moments: EXACT_INPUTS), interpolated here from
// the triangle's corners by the exact point's barycentric coordinates, so that a tile sums the
// same moments as the whole wall (six and eight power moments magnify any difference).
#ifndef EXACT_INPUTS
#define EXACT_INPUTS 0
#endif
#if FC_EXACT && EXACT_INPUTS
layout(std430, binding = 0) readonly buffer Rings { vec4 ring[]; };
layout(std430, binding = 1) readonly buffer Indices { uint mesh_index[]; };
layout(std430, binding = 2) readonly buffer Positions { float mesh_position[]; };
layout(std430, binding = 4) readonly buffer RingIds { uint mesh_ring[]; };
struct TubeInputs {
  vec3 world, glyph_position, frame_normal, frame_binormal;
  float value, glyph_value, radius, opacity, occlusion, arc;
};
TubeInputs exact_inputs;
#include "ring_placement.glsl"

// One corner's inputs as mesh.vert makes them.
TubeInputs corner_inputs(uint v) {
  vec3 position = vec3(mesh_position[3u * v], mesh_position[3u * v + 1u], mesh_position[3u * v + 2u]);
  uint at = 5u * mesh_ring[v];
  vec4 a = ring[at], b = ring[at + 1u], c = ring[at + 2u], d = ring[at + 3u], e = ring[at + 4u];
  float width = pulse_width() ? max(pulse_factor(d.y), 0.15) : 1.0;
  TubeInputs t;
  t.world = placed(position, mesh_ring[v]);
  t.glyph_position = a.w > 0.0 ? (position - a.xyz) / a.w : vec3(0.0);
  t.frame_normal = b.xyz;
  t.frame_binormal = c.xyz;
  t.value = d.x;
  t.glyph_value = b.w;
  t.radius = a.w * width;
  t.opacity = c.w;
  vec3 to_eye = u_orthographic ? -u_view_dir : normalize(u_eye - t.world);
  vec3 w = to_eye * to_eye;
  t.occlusion = w.x * (to_eye.x >= 0.0 ? e.x : e.y) + w.y * (to_eye.y >= 0.0 ? e.z : e.w) + w.z * (to_eye.z >= 0.0 ? d.z : d.w);
  t.arc = d.y;
  return t;
}

// Fills exact_inputs for this fragment; call first.
void load_exact_inputs() {
  uint k = 3u * triangle_id();
  TubeInputs c0 = corner_inputs(mesh_index[k]), c1 = corner_inputs(mesh_index[k + 1u]), c2 = corner_inputs(mesh_index[k + 2u]);
  bool front;
  vec3 x = exact_point(exact_plane(front));
  vec3 e1 = c1.world - c0.world, e2 = c2.world - c0.world, q = x - c0.world;
  float d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), q1 = dot(q, e1), q2 = dot(q, e2);
  float den = d11 * d22 - d12 * d12;
  float l1 = den != 0.0 ? (d22 * q1 - d12 * q2) / den : 0.0, l2 = den != 0.0 ? (d11 * q2 - d12 * q1) / den : 0.0, l0 = 1.0 - l1 - l2;
  exact_inputs.world = x;
  exact_inputs.glyph_position = l0 * c0.glyph_position + l1 * c1.glyph_position + l2 * c2.glyph_position;
  exact_inputs.frame_normal = l0 * c0.frame_normal + l1 * c1.frame_normal + l2 * c2.frame_normal;
  exact_inputs.frame_binormal = l0 * c0.frame_binormal + l1 * c1.frame_binormal + l2 * c2.frame_binormal;
  exact_inputs.value = l0 * c0.value + l1 * c1.value + l2 * c2.value;
  exact_inputs.glyph_value = l0 * c0.glyph_value + l1 * c1.glyph_value + l2 * c2.glyph_value;
  exact_inputs.radius = l0 * c0.radius + l1 * c1.radius + l2 * c2.radius;
  exact_inputs.opacity = l0 * c0.opacity + l1 * c1.opacity + l2 * c2.opacity;
  exact_inputs.occlusion = l0 * c0.occlusion + l1 * c1.occlusion + l2 * c2.occlusion;
  exact_inputs.arc = l0 * c0.arc + l1 * c1.arc + l2 * c2.arc;
}
#define F_WORLD exact_inputs.world
#define F_GLYPH_POSITION exact_inputs.glyph_position
#define F_FRAME_NORMAL exact_inputs.frame_normal
#define F_FRAME_BINORMAL exact_inputs.frame_binormal
#define F_VALUE exact_inputs.value
#define F_GLYPH_VALUE exact_inputs.glyph_value
#define F_RADIUS exact_inputs.radius
#define F_OPACITY exact_inputs.opacity
#define OCCLUSION (FC_AO != 0 ? exact_inputs.occlusion : 0.0)
#define ARC (FC_PULSE != 0 ? exact_inputs.arc : 0.0)
#else
void load_exact_inputs() {}
#define F_WORLD v_world
#define F_VALUE v_value
#define F_GLYPH_VALUE v_glyph_value
#define F_RADIUS v_radius
#define F_OPACITY v_opacity
#if FC_AO
#define OCCLUSION v_occlusion
#else
#define OCCLUSION 0.0
#endif
#if FC_PULSE
#define ARC v_arc
#else
#define ARC 0.0
#endif
#endif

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

vec3 view_ray() { return u_orthographic ? u_view_dir : normalize(F_WORLD - u_eye); }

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
  float by_value = texture(u_opacity_map, clamp(F_VALUE, 0.0, 1.0)).r;
#if FC_AO
  by_value *= texture(u_ao_opacity_map, clamp(OCCLUSION, 0.0, 1.0)).r;
#endif
#if FC_DEPTH_OPACITY
  float t = 3.0 * clamp((moment_distance() - u_depth_range.x) / max(u_depth_range.y - u_depth_range.x, 1e-6), 0.0, 1.0);
  int k = min(int(t), 2);
  by_value *= mix(u_depth_opacity[k], u_depth_opacity[k + 1], t - float(k));
#endif
  return alpha * F_OPACITY * pulse * by_value;
}

// The fragment in the glyph plane (o: glyph coordinates along the frame normal and binormal)
// and the view ray in the tube's frame (normal, binormal, tangent): per fragment from the
// exact point in exact mode, else as mesh.vert projected them at the corners.
void glyph_plane_inputs(vec3 ray, out vec2 o, out vec3 frame_ray) {
#if FC_EXACT && EXACT_INPUTS
  vec3 nrm = normalize(exact_inputs.frame_normal);
  vec3 bin = normalize(exact_inputs.frame_binormal - dot(exact_inputs.frame_binormal, nrm) * nrm);
  vec3 rel = exact_inputs.glyph_position;  // centre and position are close: their difference, not each, is interpolated
  o = vec2(dot(rel, nrm), dot(rel, bin));
  frame_ray = vec3(dot(ray, nrm), dot(ray, bin), dot(ray, cross(nrm, bin)));
#else
  o = v_glyph_plane;
  frame_ray = v_frame_ray;
#endif
}

float fragment_alpha(vec3 ray) {
  if (cut_off(F_WORLD, u_eye, u_view_dir)) return -1.0;  // removed, as if not there
#if !FC_VOLUMETRIC
  return modulated(u_alpha);
#else  // chosen where sigma > 0 (draw_surfaces): no branch to a constant opacity, whose lookups llvmpipe would run too
  vec2 o;
  vec3 frame_ray;
  glyph_plane_inputs(ray, o, frame_ray);
  // The ray less its part along the tangent is (x, y) in the frame (the ray's length cancels).
  float sin_angle = length(frame_ray.xy) * inversesqrt(dot(frame_ray, frame_ray));
  float inv_sin = sin_angle > 1.0 / MAX_INV_SIN ? 1.0 / sin_angle : MAX_INV_SIN;
  if (!(sin_angle > 0.0)) return -1.0;
  vec2 d = normalize(frame_ray.xy);
  float b = dot(o, d), c = dot(o, o) - u_table_radius * u_table_radius;
  float disc = b * b - c;
  if (!(disc > 0.0)) return -1.0;
  float s = sqrt(disc);
  vec2 p_in = o + (-b - s) * d, p_out = o + (-b + s) * d;
  float psi_in = atan(p_in.y, p_in.x), psi_out = atan(p_out.y, p_out.x);
  float layer = texture(u_layer_of_value, clamp(F_GLYPH_VALUE, 0.0, 1.0)).r;
  float in_plane = texture(u_distance, vec3((psi_in + PI) / (2.0 * PI), (psi_out + PI) / (2.0 * PI), layer)).r;
  return modulated(1.0 - exp(-u_sigma * in_plane * F_RADIUS * inv_sin));
#endif
}

vec3 fragment_color(vec3 ray) {
  vec3 n = fragment_facing() * normalize(v_normal);  // by the triangle's facing, as in mesh.frag
  vec3 v = -ray;
  vec3 base = striped(texture(u_transfer, color_input(v_value, v_world, u_eye, u_view_dir, u_orthographic)).rgb, v_contour, v_value);
  return occluded(shade_surface(n, v, v_world, base, u_roughness), OCCLUSION);
}
