#version 450 core
// Extruded meshes: position, normal and the ring (cross-section) each vertex belongs to. Per
// ring the renderer keeps the attribute value (for the transfer function) and, for volumetric
// opacity, the centerline point, frame and radius, interpolated along each segment.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in uint in_ring;

// Per ring, four vec4s: (center, radius), (frame normal, glyph value), (frame binormal,
// opacity), (colour value, AO, t, 0). Packed so a vertex reads its ring with vector loads
// (scalar arrays cost llvmpipe most of a frame).
layout(std430, binding = 0) readonly buffer Rings { vec4 ring[]; };

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out float v_value;        // colour attribute: transfer function colour and opacity
out float v_glyph_value;  // glyph attribute: the distance table layer
out vec3 v_center;
out vec3 v_frame_normal;
out vec3 v_frame_binormal;
out float v_radius;
out float v_opacity;

void main() {
  v_world = in_position;
  v_normal = in_normal;
  uint at = 4u * in_ring;
  vec4 a = ring[at], b = ring[at + 1u], c = ring[at + 2u], d = ring[at + 3u];
  v_center = a.xyz;
  v_radius = a.w;
  v_frame_normal = b.xyz;
  v_glyph_value = b.w;
  v_value = d.x;
  v_frame_binormal = c.xyz;
  v_opacity = c.w;
  gl_Position = u_view_projection * vec4(in_position, 1.0);
}
