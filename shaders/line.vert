#version 450 core
// Illuminated lines as screen-aligned strips (the core profile has no wide lines): six
// vertices per segment, two triangles made here from the segment's two line vertices. The
// width is in pixels, or in world units scaled by depth (dense-lines paper §7). Halos are the
// same strips, wider by the halo ratio and pushed back along the view ray.
#include "pulse.glsl"

// Per line vertex, three vec4s: (position, arc length), (colour value, opacity value, AO +z,
// AO -z), (AO +x, -x, +y, -y).
layout(std430, binding = 0) readonly buffer LineVertices { vec4 vertex_data[]; };
layout(std430, binding = 1) readonly buffer Segments { uint segment_start[]; };

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform vec2 u_viewport_size;     // of the whole image (guard band included)
uniform float u_pixels_per_unit;  // projection[1][1] * height / 2: pixels per world unit at w = 1
uniform float u_width;            // pixels, or world units with u_world_width
uniform bool u_world_width;
uniform float u_width_scale;      // 1 for a line, the halo ratio for its halo
uniform float u_depth_push;       // world units along the view ray (halos sit behind their line)
uniform bool u_caps;              // opaque lines overlap at joints; transparent ones must not
uniform bool u_pulse_per_segment; // the paper's unit: one value per segment (else per vertex)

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
  const uint ends[6] = uint[](0u, 1u, 1u, 0u, 1u, 0u);
  const float sides[6] = float[](-1.0, -1.0, 1.0, -1.0, 1.0, 1.0);
  uint corner = uint(gl_VertexID) % 6u;
  uint i0 = segment_start[uint(gl_VertexID) / 6u];
  uint end = ends[corner];
  vec4 a = vertex_data[3u * i0], b = vertex_data[3u * (i0 + 1u)];
  uint i = i0 + end;
  vec4 d = vertex_data[3u * i + 1u], e = vertex_data[3u * i + 2u];
  v_tangent = b.xyz - a.xyz;
  v_color_value = d.x;
  v_opacity_value = d.y;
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
  // Caps: the strip goes on past each end by half the width. The extension is made along the
  // segment itself (as far as the segment is long on screen), so that the position and arc
  // length interpolated over the strip stay those of the line; what remains of it (a segment
  // seen end-on) is added on screen.
  bool clipped = end == 0u ? f0 > 0.0 : f1 < 1.0;
  float cap = u_caps && !clipped ? half_width : 0.0;
  float extend = min(cap / max(pixels, 1e-6), 1.0) * (f1 - f0);
  float f = end == 0u ? f0 - extend : f1 + extend;
  vec4 clip = mix(c0, c1, f);
  v_world = mix(a.xyz, b.xyz, f);
  v_arc = mix(a.w, b.w, f);
  float rest = max(cap - extend / max(f1 - f0, 1e-6) * pixels, 0.0);
  vec2 offset = across * sides[corner] * half_width + along * (end == 0u ? -rest : rest);
  if (clip.w > 0.0) {
    // Snapped to 1/64 pixel of the whole image, like mesh.vert: tiles rasterize as the whole.
    vec2 window = (clip.xy / clip.w + 1.0) * half_size + offset;
    window = round(window * 64.0) / 64.0;
    clip.xy = (window / half_size - 1.0) * clip.w;
  }
  v_side = sides[corner];
  gl_Position = clip;
}
