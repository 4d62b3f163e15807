#include "core/illuminated_lines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fc {

glm::vec2 line_shading(const LineShading& k, float s, float t) {
  s = std::clamp(s, -1.f, 1.f);
  t = std::clamp(t, -1.f, 1.f);
  const float sin_s = std::sqrt(std::max(0.f, 1.f - s * s)), sin_t = std::sqrt(std::max(0.f, 1.f - t * t));
  const float diffuse = std::pow(sin_s, k.diffuse_exponent);
  const float v_dot_r = std::max(0.f, sin_s * sin_t - s * t);
  return {k.ambient + k.diffuse * diffuse, k.specular * std::pow(v_dot_r, k.shininess)};
}

std::vector<glm::vec2> line_shading_texture(const LineShading& k) {
  const int n = k.texture_size;
  std::vector<glm::vec2> texels(std::size_t(n) * std::size_t(n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      texels[std::size_t(j) * std::size_t(n) + std::size_t(i)] = line_shading(k, (float(i) + 0.5f) / float(n) * 2.f - 1.f, (float(j) + 0.5f) / float(n) * 2.f - 1.f);
  return texels;
}

void validate(const LineShading& k) {
  auto in = [](float x, float lo, float hi) { return x >= lo && x <= hi; };
  if (!in(k.ambient, 0.f, 1.f)) throw std::invalid_argument("line shading: ambient must be in [0, 1]");
  if (!in(k.diffuse, 0.f, 4.f)) throw std::invalid_argument("line shading: diffuse must be in [0, 4]");
  if (!in(k.diffuse_exponent, 0.f, 64.f)) throw std::invalid_argument("line shading: diffuse exponent must be in [0, 64]");
  if (!in(k.specular, 0.f, 4.f)) throw std::invalid_argument("line shading: specular must be in [0, 4]");
  if (!in(k.shininess, 1.f, 1024.f)) throw std::invalid_argument("line shading: shininess must be in [1, 1024]");
  if (k.texture_size < 2 || k.texture_size > 4096) throw std::invalid_argument("line shading: texture size must be in 2..4096");
}

std::size_t LineGeometry::segment_count() const {
  std::size_t n = 0;
  for (std::size_t l = 0; l + 1 < offsets.size(); ++l) n += offsets[l + 1] - offsets[l] > 0 ? offsets[l + 1] - offsets[l] - 1 : 0;
  return n;
}

void validate(const LineGeometry& g) {
  const std::size_t n = g.positions.size();
  if (g.offsets.empty() || g.offsets.front() != 0 || g.offsets.back() != n) throw std::invalid_argument("lines: offsets must run from 0 to the vertex count");
  for (std::size_t l = 0; l + 1 < g.offsets.size(); ++l)
    if (g.offsets[l + 1] < g.offsets[l]) throw std::invalid_argument("lines: offsets decrease at line " + std::to_string(l));
  auto per_vertex = [&](std::size_t size, const char* what, bool optional) {
    if (size != n && !(optional && size == 0)) throw std::invalid_argument(std::string("lines: ") + what + " has " + std::to_string(size) + " values for " + std::to_string(n) + " vertices");
  };
  per_vertex(g.color_value.size(), "color_value", false);
  per_vertex(g.opacity_value.size(), "opacity_value", false);
  per_vertex(g.arc_length.size(), "arc_length", false);
  per_vertex(g.occlusion.size(), "occlusion", true);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(g.positions[i].x) || !std::isfinite(g.positions[i].y) || !std::isfinite(g.positions[i].z))
      throw std::invalid_argument("lines: vertex " + std::to_string(i) + " is not finite");
}

}  // namespace fc
