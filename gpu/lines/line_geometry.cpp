#include "gpu/lines/line_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "gpu/ao/line_ao.h"

namespace fc {

namespace {
// A vertex attribute, or a line attribute (length, ...) that every vertex of its line takes.
struct PerVertex {
  const Attribute* attribute = nullptr;
  const std::vector<std::uint32_t>* line_of_vertex = nullptr;  // set for line attributes
  float normalized(std::size_t v) const {
    const float x = attribute->normalized(line_of_vertex ? (*line_of_vertex)[v] : v);
    return std::isfinite(x) ? x : 0.f;
  }
};

PerVertex attribute(const LineSet& lines, const std::string& name, const char* role, const std::vector<std::uint32_t>& line_of_vertex) {
  if (const Attribute* a = lines.find_vertex_attribute(name)) return {a, nullptr};
  if (const Attribute* a = lines.find_line_attribute(name)) return {a, &line_of_vertex};
  std::string known;
  for (const Attribute& a : lines.vertex_attributes) known += (known.empty() ? "" : ", ") + a.name;
  for (const Attribute& a : lines.line_attributes) known += (known.empty() ? "" : ", ") + a.name;
  throw std::invalid_argument(std::string("lines: no vertex attribute '") + name + "' for the " + role + " (they have: " + known + ")");
}
}  // namespace

LineGeometry line_geometry(const LineSet& lines, const std::string& color_attribute, const std::string& opacity_attribute, const Backend& backend) {
  const std::vector<std::uint32_t> line_of_vertex = lines.line_of_vertex();
  const PerVertex color = attribute(lines, color_attribute, "colour", line_of_vertex);
  const PerVertex opacity = attribute(lines, opacity_attribute, "opacity", line_of_vertex);
  const Attribute* arc = lines.find_vertex_attribute("arc_length");
  const std::optional<std::array<const Attribute*, 6>> ao = find_line_ao_attributes(lines);
  const bool has_ao = ao.has_value();
  const std::size_t n = lines.vertex_count();
  LineGeometry g;
  g.positions = lines.positions;
  g.offsets = lines.offsets;
  g.color_value.resize(n);
  g.opacity_value.resize(n);
  g.arc_length.resize(n);
  if (has_ao) g.occlusion.resize(n);
  parallel_for(backend, std::int64_t(n), 4096, [&](std::int64_t i) {
    const std::size_t v = std::size_t(i);
    g.color_value[v] = color.normalized(v);
    g.opacity_value[v] = opacity.normalized(v);
    g.arc_length[v] = arc ? arc->values[v] : 0.f;
    if (has_ao)
      for (int h = 0; h < 6; ++h) g.occlusion[v][std::size_t(h)] = (*ao)[std::size_t(h)]->values[v];
  });
  if (!arc) {  // measured here when the lines come without it
    for (std::size_t l = 0; l < lines.line_count(); ++l)
      for (std::uint32_t v = g.offsets[l] + 1; v < g.offsets[l + 1]; ++v)
        g.arc_length[v] = g.arc_length[v - 1] + std::sqrt(std::max(0.f, glm::dot(g.positions[v] - g.positions[v - 1], g.positions[v] - g.positions[v - 1])));
  }
  return g;
}

}  // namespace fc
