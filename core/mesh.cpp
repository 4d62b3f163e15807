#include "core/mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fc {

void validate(const Mesh& m) {
  const std::size_t nv = m.positions.size(), nr = m.ring_center.size();
  auto same = [](std::size_t a, std::size_t b, const char* what) {
    if (a != b) throw std::invalid_argument(std::string("mesh: ") + what + " has " + std::to_string(a) + " entries, expected " + std::to_string(b));
  };
  same(m.normals.size(), nv, "normals");
  same(m.ring_of_vertex.size(), nv, "ring_of_vertex");
  for (const auto* a : {&m.ring_t, &m.ring_value, &m.ring_radius, &m.ring_opacity, &m.ring_ao}) same(a->size(), nr, "a per-ring array");
  same(m.ring_line.size(), nr, "ring_line");
  same(m.ring_normal.size(), nr, "ring_normal");
  same(m.ring_binormal.size(), nr, "ring_binormal");
  if (!m.ring_color.empty()) same(m.ring_color.size(), nr, "ring_color");
  if (!m.ring_occlusion.empty()) same(m.ring_occlusion.size(), nr, "ring_occlusion");
  if (!m.ring_arc_length.empty()) same(m.ring_arc_length.size(), nr, "ring_arc_length");
  if (m.indices.size() % 3) throw std::invalid_argument("mesh: " + std::to_string(m.indices.size()) + " indices is not a whole number of triangles");
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= nv) throw std::invalid_argument("mesh: index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + ", past the " + std::to_string(nv) + " vertices");
  std::size_t next = 0;  // where the next chunk starts
  for (std::size_t c = 0; c < m.chunks.size(); ++c) {
    const MeshChunk& k = m.chunks[c];
    const std::string at = "mesh: chunk " + std::to_string(c);
    if (k.first_index != next) throw std::invalid_argument(at + " starts at index " + std::to_string(k.first_index) + ", not " + std::to_string(next));
    if (k.index_count == 0 || k.index_count % 3 || std::size_t(k.first_index) + k.index_count > m.indices.size())
      throw std::invalid_argument(at + ": " + std::to_string(k.index_count) + " indices from " + std::to_string(k.first_index) + " is not whole triangles of the " +
                                  std::to_string(m.indices.size()));
    next = std::size_t(k.first_index) + k.index_count;
    for (std::size_t i = k.first_index; i < next; ++i) {
      const glm::vec3& p = m.positions[m.indices[i]];
      if (!(p.x >= k.lo.x && p.y >= k.lo.y && p.z >= k.lo.z && p.x <= k.hi.x && p.y <= k.hi.y && p.z <= k.hi.z))
        throw std::invalid_argument(at + "'s box leaves out vertex " + std::to_string(m.indices[i]));
      if (!(p.x >= k.pieces_lo.x && p.y >= k.pieces_lo.y && p.z >= k.pieces_lo.z && p.x <= k.pieces_hi.x && p.y <= k.pieces_hi.y && p.z <= k.pieces_hi.z))
        throw std::invalid_argument(at + "'s box of pieces leaves out vertex " + std::to_string(m.indices[i]));
    }
  }
  if (!m.chunks.empty() && next != m.indices.size())
    throw std::invalid_argument("mesh: the chunks end at index " + std::to_string(next) + " of " + std::to_string(m.indices.size()));
  for (std::size_t v = 0; v < nv; ++v) {
    if (m.ring_of_vertex[v] >= nr) throw std::invalid_argument("mesh: vertex " + std::to_string(v) + " names ring " + std::to_string(m.ring_of_vertex[v]) + " of " + std::to_string(nr));
    const glm::vec3& p = m.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw std::invalid_argument("mesh: vertex " + std::to_string(v) + " is not finite");
  }
}

}  // namespace fc
