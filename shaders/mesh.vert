#version 450 core
// Extruded meshes: position, normal and the ring (cross-section) each vertex belongs to; the
// ring's attribute value colours it through the transfer function.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in uint in_ring;

layout(std430, binding = 0) readonly buffer RingValues { float ring_value[]; };

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out float v_value;

void main() {
  v_world = in_position;
  v_normal = in_normal;
  v_value = ring_value[in_ring];
  gl_Position = u_view_projection * vec4(in_position, 1.0);
}
