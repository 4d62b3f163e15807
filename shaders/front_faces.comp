#version 450 core
// Exact mode, per view: the triangles of each chunk the view keeps whose planes face the eye,
// in their order, in the chunk's own range of a second index buffer, with their planes, and the
// chunk's indirect draw command. Passes that cull back faces draw these, so that back faces
// are not rasterized at all: the shader's discard leaves llvmpipe every instruction to run.
// A chunk takes a group; each invocation counts a slice of it, the slices' starts are summed,
// and each writes its slice: the order, and so a tile's triangles, are the whole view's.
layout(local_size_x = 64) in;
struct KeptChunk { uint first_triangle, triangle_count, chunk, unused; };
layout(std430, binding = 0) readonly buffer Kept { KeptChunk kept_chunk[]; };
layout(std430, binding = 1) readonly buffer Indices { uint mesh_index[]; };
layout(std430, binding = 3) writeonly buffer FrontIndices { uint front_index[]; };
layout(std430, binding = 4) writeonly buffer FrontPlanes { vec4 front_plane[]; };
layout(std430, binding = 5) readonly buffer Planes { vec4 triangle_plane[]; };
struct DrawCommand { uint count, instance_count, first_index; int base_vertex; uint base_instance; };
layout(std430, binding = 6) writeonly buffer Commands { DrawCommand command[]; };
uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform uint u_first;  // dispatches hold at most 65535 groups: later ones start here

#include "facing.glsl"

shared uint slice_start[64];

void main() {
  KeptChunk k = kept_chunk[u_first + gl_WorkGroupID.x];
  uint lid = gl_LocalInvocationID.x;
  uint per = (k.triangle_count + 63u) / 64u;
  uint begin = min(lid * per, k.triangle_count), end = min(begin + per, k.triangle_count);
  uint count = 0u;
  for (uint i = begin; i < end; ++i) count += plane_faces_eye(triangle_plane[k.first_triangle + i]) ? 1u : 0u;
  slice_start[lid] = count;
  barrier();
  if (lid == 0u) {
    uint sum = 0u;
    for (uint s = 0u; s < 64u; ++s) {
      uint n = slice_start[s];
      slice_start[s] = sum;
      sum += n;
    }
    command[k.chunk] = DrawCommand(3u * sum, 1u, 3u * k.first_triangle, 0, 0u);
  }
  barrier();
  uint at = k.first_triangle + slice_start[lid];
  for (uint i = begin; i < end; ++i) {
    uint t = k.first_triangle + i;
    vec4 p = triangle_plane[t];
    if (!plane_faces_eye(p)) continue;
    front_index[3u * at] = mesh_index[3u * t];
    front_index[3u * at + 1u] = mesh_index[3u * t + 1u];
    front_index[3u * at + 2u] = mesh_index[3u * t + 2u];
    front_plane[at] = p;
    ++at;
  }
}
