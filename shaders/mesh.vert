#version 450 core
// Extruded meshes: position, normal and the ring (cross-section) each vertex belongs to. Per
// ring the renderer keeps the attribute value (for the transfer function) and, for volumetric
// opacity, the centerline point, frame and radius, interpolated along each segment.
#include "pulse.glsl"
#ifndef FC_AO
#define FC_AO 0
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in uint in_ring;

// Per ring, five vec4s: (center, radius), (frame normal, glyph value), (frame binormal,
// opacity), (colour value, t, AO +z, AO -z), (AO +x, -x, +y, -y). Packed so a vertex reads its
// ring with vector loads (scalar arrays cost llvmpipe most of a frame).
layout(std430, binding = 0) readonly buffer Rings { vec4 ring[]; };

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform vec2 u_viewport_size;  // of the whole image (guard band included) this draw is part of
uniform vec2 u_value_window;   // the normalized colour values the transfer functions span (core/value_range.h)

out vec3 v_world;
out vec3 v_normal;
out float v_value;        // colour attribute: transfer function colour and opacity
out float v_glyph_value;  // glyph attribute: the distance table layer
// Volumetric opacity's inputs in the glyph plane (volumetric.glsl): the vertex's glyph
// coordinates (position - centre) / radius along the frame normal and binormal, and the view
// ray (position - eye, not normalized) in the frame (normal, binormal, tangent). Both are
// linear in the position, so where the frame is the same at a triangle's corners they
// interpolate to the fragment's own; between rings of different frames they differ from
// projecting onto an interpolated frame by second-order terms. Projected here, once per
// vertex, the fragments save the frame's varyings and its orthonormalization.
out vec2 v_glyph_plane;
out vec3 v_frame_ray;
out float v_radius;
out float v_opacity;
// +1 where the provoking vertex's normal faces the eye, else -1: which side of a triangle is
// seen, decided from vertex data alone (the rasterizer's interpolation and winding test round
// relative to the target's origin; exact mode decides from the triangle's plane instead).
flat out float v_facing;
#if FC_AO
out float v_occlusion;  // line AO of the three hemispheres facing the viewer (§6.3.2)
#endif
#if FC_PULSE
out float v_arc;        // arc length along the line
#endif
out float v_contour;    // flow surfaces: the contour coordinate their stripes run across

#include "ring_placement.glsl"

void main() {
  uint at = 5u * in_ring;
  vec4 a = ring[at], b = ring[at + 1u], c = ring[at + 2u], d = ring[at + 3u], e = ring[at + 4u];
#if FC_PULSE
  v_arc = d.y;
#endif
  v_contour = d.y;
  float width = pulse_width() ? max(pulse_factor(d.y), 0.15) : 1.0;
  vec3 position = placed(in_position, in_ring);
  v_world = position;
  v_normal = in_normal;
  v_facing = dot(in_normal, u_orthographic ? -u_view_dir : u_eye - position) >= 0.0 ? 1.0 : -1.0;
#if FC_AO
  // The view direction's squared components weigh the hemispheres facing it.
  vec3 to_eye = u_orthographic ? -u_view_dir : normalize(u_eye - position);
  vec3 w = to_eye * to_eye;
  v_occlusion = w.x * (to_eye.x >= 0.0 ? e.x : e.y) + w.y * (to_eye.y >= 0.0 ? e.z : e.w) + w.z * (to_eye.z >= 0.0 ? d.z : d.w);
#endif
  vec3 glyph_position = a.w > 0.0 ? (in_position - a.xyz) / a.w : vec3(0.0);
  vec3 frame_normal = normalize(b.xyz);
  vec3 frame_binormal = normalize(c.xyz - dot(c.xyz, frame_normal) * frame_normal);
  vec3 ray = u_orthographic ? u_view_dir : position - u_eye;
  v_glyph_plane = vec2(dot(glyph_position, frame_normal), dot(glyph_position, frame_binormal));
  v_frame_ray = vec3(dot(ray, frame_normal), dot(ray, frame_binormal), dot(ray, cross(frame_normal, frame_binormal)));
  v_radius = a.w * width;
  v_glyph_value = b.w;
  v_value = (d.x - u_value_window.x) / (u_value_window.y - u_value_window.x);
  v_opacity = c.w;
  // Vertices snap to 1/64 pixel of the whole image, in the whole image's window coordinates:
  // a tile (its window of that image) then rasterizes exactly as the whole does, whatever
  // rounding its own viewport transform adds.
  vec4 clip = u_view_projection * vec4(position, 1.0);
  if (clip.w > 0.0) {
    vec2 window = (clip.xy / clip.w * 0.5 + 0.5) * u_viewport_size;
    window = round(window * 64.0) / 64.0;
    clip.xy = (window / u_viewport_size * 2.0 - 1.0) * clip.w;
  }
  gl_Position = clip;
}
