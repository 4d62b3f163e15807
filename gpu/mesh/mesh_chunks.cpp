#include "gpu/mesh/mesh_chunks.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include <glm/common.hpp>

namespace fc {

namespace {
struct Box {
  glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
  void add(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  void add(const Box& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
};
}  // namespace

void chunk_mesh(Mesh& mesh, const Backend& backend, std::uint32_t triangles_per_chunk) {
  if (triangles_per_chunk == 0) throw std::invalid_argument("chunk_mesh: 0 triangles per chunk");
  const std::size_t per = std::size_t(triangles_per_chunk) * 3, n = mesh.indices.size();
  mesh.chunks.assign((n + per - 1) / per, MeshChunk{});
  auto vertex_line = [&](std::uint32_t v) { return mesh.ring_line[mesh.ring_of_vertex[v]]; };
  parallel_for(backend, std::int64_t(mesh.chunks.size()), 16, [&](std::int64_t c) {
    MeshChunk& k = mesh.chunks[std::size_t(c)];
    k.first_index = std::uint32_t(std::size_t(c) * per);
    k.index_count = std::uint32_t(std::min(per, n - k.first_index));
    Box b;
    for (std::size_t i = k.first_index; i < std::size_t(k.first_index) + k.index_count; ++i) b.add(mesh.positions[mesh.indices[i]]);
    k.lo = b.lo, k.hi = b.hi;
  });
  if (mesh.chunks.empty()) return;
  if (!mesh.closed) {
    for (MeshChunk& k : mesh.chunks) k.pieces_lo = k.lo, k.pieces_hi = k.hi;
    return;
  }
  // A closed mesh's pieces lie within its lines (a line is one closed piece or several): each
  // line's box, then per chunk the boxes of the lines its triangles belong to.
  std::vector<Box> line_box;
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t l = vertex_line(mesh.indices[i]);
    if (l >= line_box.size()) line_box.resize(std::size_t(l) + 1);
    for (std::size_t j = 0; j < 3; ++j) line_box[l].add(mesh.positions[mesh.indices[i + j]]);
  }
  parallel_for(backend, std::int64_t(mesh.chunks.size()), 16, [&](std::int64_t c) {
    MeshChunk& k = mesh.chunks[std::size_t(c)];
    Box b;
    std::uint32_t previous = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t i = k.first_index; i < std::size_t(k.first_index) + k.index_count; i += 3) {
      const std::uint32_t l = vertex_line(mesh.indices[i]);
      if (l != previous) b.add(line_box[l]), previous = l;
    }
    k.pieces_lo = b.lo, k.pieces_hi = b.hi;
  });
}

}  // namespace fc
