#version 450 core
// Exact mode (renderer/view.h View::exact): every triangle's plane, unit normal as wound and
// offset (n . p = w), from its three corners as mesh.vert places them (width pulses included).
// Fragments then take their depth, facing and outline inputs from it, the same in a wall's tile
// and in the whole wall.
#include "pulse.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Rings { vec4 ring[]; };
layout(std430, binding = 1) readonly buffer Indices { uint mesh_index[]; };
layout(std430, binding = 2) readonly buffer Positions { float mesh_position[]; };
layout(std430, binding = 4) readonly buffer RingIds { uint mesh_ring[]; };
layout(std430, binding = 5) writeonly buffer Planes { vec4 triangle_plane[]; };
uniform uint u_triangles;
uniform uint u_first;  // dispatches hold at most 65535 groups: later ones start here

#include "ring_placement.glsl"

vec3 placed(uint v) { return placed(vec3(mesh_position[3u * v], mesh_position[3u * v + 1u], mesh_position[3u * v + 2u]), mesh_ring[v]); }

void main() {
  uint t = u_first + gl_GlobalInvocationID.x;
  if (t >= u_triangles) return;
  vec3 p0 = placed(mesh_index[3u * t]), p1 = placed(mesh_index[3u * t + 1u]), p2 = placed(mesh_index[3u * t + 2u]);
  vec3 n = cross(p1 - p0, p2 - p0);
  float area = length(n);
  n = area > 0.0 ? n / area : vec3(0.0, 0.0, 1.0);
  triangle_plane[t] = vec4(n, dot(n, p0));
}
