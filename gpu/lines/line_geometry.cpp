#include "gpu/lines/line_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace fc {

namespace {
const Attribute& attribute(const LineSet& lines, const std::string& name, const char* role) {
  if (const Attribute* a = lines.find_vertex_attribute(name)) return *a;
  std::string known;
  for (const Attribute& a : lines.vertex_attributes) known += (known.empty() ? "" : ", ") + a.name;
  throw std::invalid_argument(std::string("lines: no vertex attribute '") + name + "' for the " + role + " (they have: " + known + ")");
}
}  // namespace

LineGeometry line_geometry(const LineSet& lines, const std::string& color_attribute, const std::string& opacity_attribute, const Backend& backend) {
  const Attribute& color = attribute(lines, color_attribute, "colour");
  const Attribute& opacity = attribute(lines, opacity_attribute, "opacity");
  const Attribute* arc = lines.find_vertex_attribute("arc_length");
  const char* ao_names[6] = {"ao_px", "ao_nx", "ao_py", "ao_ny", "ao_pz", "ao_nz"};
  const Attribute* ao[6];
  bool has_ao = true;
  for (int h = 0; h < 6; ++h) has_ao &= (ao[h] = lines.find_vertex_attribute(ao_names[h])) != nullptr;
  const std::size_t n = lines.vertex_count();
  LineGeometry g;
  g.positions = lines.positions;
  g.offsets = lines.offsets;
  g.color_value.resize(n);
  g.opacity_value.resize(n);
  g.arc_length.resize(n);
  if (has_ao) g.occlusion.resize(n);
  auto finite_or_zero = [](float x) { return std::isfinite(x) ? x : 0.f; };
  parallel_for(backend, std::int64_t(n), 4096, [&](std::int64_t i) {
    const std::size_t v = std::size_t(i);
    g.color_value[v] = finite_or_zero(color.normalized(v));
    g.opacity_value[v] = finite_or_zero(opacity.normalized(v));
    g.arc_length[v] = arc ? arc->values[v] : 0.f;
    if (has_ao)
      for (int h = 0; h < 6; ++h) g.occlusion[v][std::size_t(h)] = ao[h]->values[v];
  });
  if (!arc) {  // measured here when the lines come without it
    for (std::size_t l = 0; l < lines.line_count(); ++l)
      for (std::uint32_t v = g.offsets[l] + 1; v < g.offsets[l + 1]; ++v)
        g.arc_length[v] = g.arc_length[v - 1] + std::sqrt(std::max(0.f, glm::dot(g.positions[v] - g.positions[v - 1], g.positions[v] - g.positions[v - 1])));
  }
  return g;
}

}  // namespace fc
