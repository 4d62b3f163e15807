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
  for (std::size_t v = 0; v < nv; ++v) {
    if (m.ring_of_vertex[v] >= nr) throw std::invalid_argument("mesh: vertex " + std::to_string(v) + " names ring " + std::to_string(m.ring_of_vertex[v]) + " of " + std::to_string(nr));
    const glm::vec3& p = m.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw std::invalid_argument("mesh: vertex " + std::to_string(v) + " is not finite");
  }
}

}  // namespace fc
