#version 450 core
// Illuminated lines as screen-aligned strips (the core profile has no wide lines): four
// corners per segment, made here from the segment's two line vertices. Where two segments
// meet, both put their corners on the same miter (the bisector of their screen normals), so
// the strip has neither gaps nor overlaps: transparent lines blend once per pixel, and short
// segments cost no more fragments than the line covers. Line ends get square caps. The width
// is in pixels, or in world units scaled by depth (dense-lines paper §7). Halos are the ring
// outside the line, pushed back along the view ray: one strip wider by the halo ratio whose
// inside line.frag discards, or in exact mode two strips beside the line, from its edge out,
// whose inner edge is geometry, not a threshold on an interpolated value, so that a wall's tile
// and the whole wall cover the same pixels with it.
#include "pulse.glsl"

// Per line vertex, three vec4s: (position, arc length), (colour value, opacity value, AO +z,
// AO -z), (AO +x, -x, +y, -y).
layout(std430, binding = 0) readonly buffer LineVertices { vec4 vertex_data[]; };
// Per segment: its first vertex, bit 31 set when it starts its line, bit 30 when it ends it.
layout(std430, binding = 1) readonly buffer Segments { uint segment_start[]; };
const uint FIRST_OF_LINE = 0x80000000u, LAST_OF_LINE = 0x40000000u;

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform vec2 u_viewport_size;     // of the whole image (guard band included)
uniform float u_pixels_per_unit;  // projection[1][1] * height / 2: pixels per world unit at w = 1
uniform float u_width;            // pixels, or world units with u_world_width
uniform bool u_world_width;
uniform float u_width_scale;      // 1 for a line, the halo ratio for its halo
uniform bool u_halo_strips;       // a halo of eight corners per segment: the two strips beside the line
uniform float u_depth_push;       // world units along the view ray (halos sit behind their line)
uniform bool u_pulse_per_segment; // the paper's unit: one value per segment (else per vertex)
uniform vec2 u_value_window;       // the normalized values the colour and opacity maps span
uniform vec2 u_opacity_window;     // (core/value_range.h)

out vec3 v_world;
out vec3 v_tangent;
out float v_color_value;
out float v_opacity_value;
out float v_arc;
out float v_occlusion;
flat out float v_segment_pulse;
out float v_side;  // -1 .. 1 across the strip

vec3 pushed(vec3 p) {
  if (u_depth_push <= 0.0) return p;
  return p + (u_orthographic ? u_view_dir : normalize(p - u_eye)) * u_depth_push;
}

void main() {
  // Four corners per segment, two triangles (0 1 2, 0 2 3) from the index buffer, so the
  // vertex cache shades each corner once; a halo has eight, its two strips (0-3 and 4-7), the
  // inner corners at the line's own edge (the halo's width over its ratio).
  const uint ends[8] = uint[](0u, 1u, 1u, 0u, 0u, 1u, 1u, 0u);
  float inner = 1.0 / u_width_scale;
  float sides[8] = float[](-1.0, -1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0);
  if (u_halo_strips) sides = float[](-1.0, -1.0, -inner, -inner, inner, inner, 1.0, 1.0);
  uint per_segment = u_halo_strips ? 8u : 4u;
  uint corner = uint(gl_VertexID) % per_segment;
  uint flags = segment_start[uint(gl_VertexID) / per_segment];
  uint i0 = flags & ~(FIRST_OF_LINE | LAST_OF_LINE);
  uint end = ends[corner];
  vec4 a = vertex_data[3u * i0], b = vertex_data[3u * (i0 + 1u)];
  uint i = i0 + end;
  vec4 d = vertex_data[3u * i + 1u], e = vertex_data[3u * i + 2u];
  v_tangent = b.xyz - a.xyz;
  v_color_value = (d.x - u_value_window.x) / (u_value_window.y - u_value_window.x);
  v_opacity_value = (d.y - u_opacity_window.x) / (u_opacity_window.y - u_opacity_window.x);
  vec3 to_eye = u_orthographic ? -u_view_dir : normalize(u_eye - (end == 0u ? a.xyz : b.xyz));
  vec3 w2 = to_eye * to_eye;  // the hemispheres facing the viewer (§6.3.2)
  v_occlusion = w2.x * (to_eye.x >= 0.0 ? e.x : e.y) + w2.y * (to_eye.y >= 0.0 ? e.z : e.w) + w2.z * (to_eye.z >= 0.0 ? d.z : d.w);
  v_segment_pulse = pulse_factor(0.5 * (a.w + b.w));
  float pulse = u_pulse_per_segment ? v_segment_pulse : pulse_factor(end == 0u ? a.w : b.w);
  float thickness = pulse_width() ? max(pulse, 0.15) : 1.0;

  vec4 c0 = u_view_projection * vec4(pushed(a.xyz), 1.0), c1 = u_view_projection * vec4(pushed(b.xyz), 1.0);
  // An end behind the eye moves along the segment to just in front of it.
  const float near_w = 1e-5;
  float f0 = 0.0, f1 = 1.0;  // where the strip's ends lie along the segment
  if (c0.w < near_w && c1.w >= near_w) f0 = (near_w - c0.w) / (c1.w - c0.w);
  if (c1.w < near_w && c0.w >= near_w) f1 = 1.0 - (near_w - c1.w) / (c0.w - c1.w);
  vec4 e0 = mix(c0, c1, f0), e1 = mix(c0, c1, f1);
  vec2 half_size = 0.5 * u_viewport_size;
  vec2 s0 = e0.xy / e0.w * half_size, s1 = e1.xy / e1.w * half_size;
  vec2 along = s1 - s0;
  float pixels = length(along);
  along = pixels > 1e-6 ? along / pixels : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float half_width = 0.5 * u_width * u_width_scale * thickness;
  if (u_world_width) half_width *= u_pixels_per_unit / max(end == 0u ? e0.w : e1.w, near_w);
  bool clipped = end == 0u ? f0 > 0.0 : f1 < 1.0;
  bool line_end = (flags & (end == 0u ? FIRST_OF_LINE : LAST_OF_LINE)) != 0u;
  // The joint: the neighbouring segment's screen direction, in the line's own orientation.
  vec2 normal = across;
  if (!line_end && !clipped) {
    vec4 cn = u_view_projection * vec4(pushed(vertex_data[3u * (end == 0u ? i0 - 1u : i0 + 2u)].xyz), 1.0);
    vec2 here = end == 0u ? s0 : s1;
    vec2 other = cn.w >= near_w ? (end == 0u ? here - cn.xy / cn.w * half_size : cn.xy / cn.w * half_size - here) : vec2(0.0);
    if (dot(other, other) > 1e-12) {
      other = normalize(other);
      vec2 m = vec2(-other.y, other.x) + across;  // the same sum from both segments
      if (dot(m, m) > 1e-12) {
        m = normalize(m);
        normal = m / max(dot(m, across), 0.5);  // a miter at most twice the half width
      }
    }
  }
  // Caps: at the line's ends the strip goes on by half the width. The extension is made along
  // the segment itself (as far as the segment is long on screen), so that the position and
  // arc length interpolated over the strip stay those of the line; what remains of it (a
  // segment seen end-on) is added on screen.
  float cap = line_end && !clipped ? half_width : 0.0;
  float extend = min(cap / max(pixels, 1e-6), 1.0) * (f1 - f0);
  float f = end == 0u ? f0 - extend : f1 + extend;
  vec4 clip = mix(c0, c1, f);
  v_world = mix(a.xyz, b.xyz, f);
  v_arc = mix(a.w, b.w, f);
  float rest = max(cap - extend / max(f1 - f0, 1e-6) * pixels, 0.0);
  vec2 offset = normal * sides[corner] * half_width + along * (end == 0u ? -rest : rest);
  if (clip.w > 0.0) {
    // Snapped to 1/64 pixel of the whole image, like mesh.vert: tiles rasterize as the whole.
    vec2 window = (clip.xy / clip.w + 1.0) * half_size + offset;
    window = round(window * 64.0) / 64.0;
    clip.xy = (window / half_size - 1.0) * clip.w;
  }
  v_side = sides[corner];
  gl_Position = clip;
}
