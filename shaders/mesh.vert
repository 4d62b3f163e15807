#version 450 core
// Extruded meshes: position, normal and the ring (cross-section) each vertex belongs to. Per
// ring the renderer keeps the attribute value (for the transfer function) and, for volumetric
// opacity, the centerline point, frame and radius, interpolated along each segment.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in uint in_ring;

layout(std430, binding = 0) readonly buffer RingValues { float ring_value[]; };
layout(std430, binding = 1) readonly buffer RingRadius { float ring_radius[]; };
layout(std430, binding = 2) readonly buffer RingCenter { float ring_center[]; };    // xyz per ring
layout(std430, binding = 3) readonly buffer RingNormal { float ring_normal[]; };    // xyz per ring
layout(std430, binding = 4) readonly buffer RingBinormal { float ring_binormal[]; };
layout(std430, binding = 5) readonly buffer RingOpacity { float ring_opacity[]; };  // longitudinal kernel

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out float v_value;
out vec3 v_center;
out vec3 v_frame_normal;
out vec3 v_frame_binormal;
out float v_radius;
out float v_opacity;

vec3 ring_vec3(uint r, int which) {
  uint i = 3u * r;
  if (which == 0) return vec3(ring_center[i], ring_center[i + 1u], ring_center[i + 2u]);
  if (which == 1) return vec3(ring_normal[i], ring_normal[i + 1u], ring_normal[i + 2u]);
  return vec3(ring_binormal[i], ring_binormal[i + 1u], ring_binormal[i + 2u]);
}

void main() {
  v_world = in_position;
  v_normal = in_normal;
  v_value = ring_value[in_ring];
  v_radius = ring_radius[in_ring];
  v_opacity = ring_opacity[in_ring];
  v_center = ring_vec3(in_ring, 0);
  v_frame_normal = ring_vec3(in_ring, 1);
  v_frame_binormal = ring_vec3(in_ring, 2);
  gl_Position = u_view_projection * vec4(in_position, 1.0);
}
