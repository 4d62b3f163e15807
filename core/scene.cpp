#include "core/scene.h"

#include <glm/geometric.hpp>

namespace fc {

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    lo = hi = p;
    empty = false;
  } else {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

float Bounds::radius() const { return empty ? 0.f : 0.5f * glm::length(hi - lo); }

Bounds bounds_of(const Mesh& mesh) {
  Bounds b;
  for (const glm::vec3& p : mesh.positions) b.add(p);
  return b;
}

namespace {
Bounds bounds_where(const Scene& scene, int transparent) {
  Bounds b;
  for (const Surface& s : scene.surfaces) {
    if (transparent >= 0 && s.material.transparent != bool(transparent)) continue;
    const Bounds m = bounds_of(s.mesh);
    if (!m.empty) {
      b.add(m.lo);
      b.add(m.hi);
    }
  }
  return b;
}
}  // namespace

Bounds bounds_of(const Scene& scene) { return bounds_where(scene, -1); }
Bounds bounds_of(const Scene& scene, bool transparent) { return bounds_where(scene, transparent ? 1 : 0); }

Scene single_surface_scene(Mesh mesh, Material material, DistanceTable table, std::uint64_t version) {
  Scene s;
  s.version = version;
  s.surfaces.push_back(Surface{std::move(mesh), std::move(table), std::move(material)});
  return s;
}

}  // namespace fc
