#include "master/input/line_picking.h"

#include <algorithm>
#include <cstdio>

#include <glm/geometric.hpp>

namespace fc {

std::optional<LinePick> pick_nearest_line(const Scene& scene, const glm::vec3& origin, const glm::vec3& direction, float max_distance) {
  const float n = glm::length(direction);
  if (!(n > 0.f)) return std::nullopt;
  const glm::vec3 d = direction / n;
  std::optional<LinePick> best;
  auto consider = [&](const glm::vec3& p, bool drawn, std::size_t surface, std::uint32_t line, float value) {
    const glm::vec3 q = p - origin;
    const float along = glm::dot(q, d);
    if (along < 0.f) return;
    const float distance = glm::length(q - along * d);
    if (distance > max_distance) return;
    if (!best || distance < best->distance || (distance == best->distance && along < best->along)) best = LinePick{drawn, surface, line, p, distance, along, value};
  };
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Mesh& m = scene.surfaces[s].mesh;
    const bool own_color = m.ring_color.size() == m.ring_count();
    for (std::size_t r = 0; r < m.ring_count(); ++r) consider(m.ring_center[r], false, s, m.ring_line[r], own_color ? m.ring_color[r] : m.ring_value[r]);
  }
  for (std::size_t s = 0; s < scene.lines.size(); ++s) {
    const LineGeometry& g = scene.lines[s].lines;
    for (std::size_t l = 0; l < g.line_count(); ++l)
      for (std::uint32_t v = g.offsets[l]; v < g.offsets[l + 1]; ++v) consider(g.positions[v], true, s, std::uint32_t(l), g.color_value[v]);
  }
  return best;
}

std::string describe_pick(const LinePick& p, const LineSet* lines) {
  char head[256];
  std::snprintf(head, sizeof head, "pick: line %u of %s %zu at (%.3f, %.3f, %.3f), %.3g from the wand ray, %.3g along it; colour value %.3f",
                p.line, p.drawn ? "drawn lines" : "surface", p.surface, double(p.point.x), double(p.point.y), double(p.point.z), double(p.distance),
                double(p.along), double(p.value));
  std::string out = head;
  if (lines && p.line < lines->line_count()) {
    for (const Attribute& a : lines->line_attributes) {
      char item[96];
      std::snprintf(item, sizeof item, "; %s %.4g", a.name.c_str(), double(a.values[p.line]));
      out += item;
    }
  }
  return out;
}

}  // namespace fc
