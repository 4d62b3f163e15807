#include "core/inflow_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace fc {

const std::vector<std::string>& inflow_pattern_names() {
  static const std::vector<std::string> names{"clear", "solid", "checker", "stripes_u", "stripes_v", "grid"};
  return names;
}

InflowTexture inflow_pattern(const std::string& name, int width, int height, glm::vec4 colour, int cells) {
  if (width < 1 || height < 1 || width > 4096 || height > 4096)
    throw std::invalid_argument("inflow texture of " + std::to_string(width) + "x" + std::to_string(height) + ": each side must be 1..4096");
  if (cells < 1) throw std::invalid_argument("inflow pattern '" + name + "': cells must be at least 1");
  InflowTexture t{width, height, std::vector<glm::vec4>(std::size_t(width) * std::size_t(height), glm::vec4(0.f))};
  auto fill = [&](auto painted) {
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) {
        const float u = (float(i) + 0.5f) / float(width), v = (float(j) + 0.5f) / float(height);
        if (painted(u * float(cells), v * float(cells))) t.at(i, j) = colour;
      }
  };
  auto frac = [](float x) { return x - std::floor(x); };
  if (name == "clear") return t;
  if (name == "solid") fill([](float, float) { return true; });
  else if (name == "checker") fill([](float a, float b) { return (int(std::floor(a)) + int(std::floor(b))) % 2 == 0; });
  else if (name == "stripes_u") fill([](float a, float) { return int(std::floor(a)) % 2 == 0; });
  else if (name == "stripes_v") fill([](float, float b) { return int(std::floor(b)) % 2 == 0; });
  else if (name == "grid") fill([&](float a, float b) { return frac(a) < 0.1f || frac(b) < 0.1f; });
  else {
    std::string known;
    for (const std::string& n : inflow_pattern_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("'" + name + "' is not an inflow pattern (" + known + ")");
  }
  return t;
}

bool under_brush(const InflowTexture& t, const BrushStroke& s, int i, int j) {
  const glm::vec2 c{(float(i) + 0.5f) / float(t.width), (float(j) + 0.5f) / float(t.height)};
  const float r2 = s.radius * s.radius;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const glm::vec2 a = s.points[k], b = k + 1 < s.points.size() ? s.points[k + 1] : a;
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float x = len2 > 0.f ? std::clamp(glm::dot(c - a, ab) / len2, 0.f, 1.f) : 0.f;
    const glm::vec2 d = c - (a + x * ab);
    if (glm::dot(d, d) <= r2) return true;
  }
  return false;
}

void apply_stroke(InflowTexture& t, const BrushStroke& s) {
  if (s.mode == PaintMode::ClearAndPaint) std::fill(t.texels.begin(), t.texels.end(), glm::vec4(0.f));
  if (s.mode == PaintMode::Fade)
    for (glm::vec4& x : t.texels) x.a *= s.fade;
  if (s.points.empty()) return;
  // Only the texels of the stroke's bounding box can be under it.
  glm::vec2 lo = s.points[0], hi = s.points[0];
  for (const glm::vec2& p : s.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const int i0 = std::max(0, int(std::floor((lo.x - s.radius) * float(t.width)))), i1 = std::min(t.width - 1, int(std::ceil((hi.x + s.radius) * float(t.width))));
  const int j0 = std::max(0, int(std::floor((lo.y - s.radius) * float(t.height)))), j1 = std::min(t.height - 1, int(std::ceil((hi.y + s.radius) * float(t.height))));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (!under_brush(t, s, i, j)) continue;
      glm::vec4& x = t.at(i, j);
      if (s.mode == PaintMode::Erase) {
        x.a *= 1.f - s.colour.a;
        continue;
      }
      // The stroke over what is there (each texel once per stroke, however many points cover it).
      const float a = s.colour.a + x.a * (1.f - s.colour.a);
      const glm::vec3 rgb = a > 0.f ? (glm::vec3(s.colour) * s.colour.a + glm::vec3(x) * x.a * (1.f - s.colour.a)) / a : glm::vec3(0.f);
      x = glm::vec4(rgb, a);
    }
}

glm::vec4 sample(const InflowTexture& t, glm::vec2 uv) {
  const float x = std::clamp(uv.x * float(t.width) - 0.5f, 0.f, float(t.width - 1)), y = std::clamp(uv.y * float(t.height) - 0.5f, 0.f, float(t.height - 1));
  const int i = std::min(int(x), t.width - 2 < 0 ? 0 : t.width - 2), j = std::min(int(y), t.height - 2 < 0 ? 0 : t.height - 2);
  const int i1 = std::min(i + 1, t.width - 1), j1 = std::min(j + 1, t.height - 1);
  const float fx = x - float(i), fy = y - float(j);
  const glm::vec4 a = t.at(i, j) + fx * (t.at(i1, j) - t.at(i, j)), b = t.at(i, j1) + fx * (t.at(i1, j1) - t.at(i, j1));
  return a + fy * (b - a);
}

InflowTexture make_inflow_texture(const InflowSpec& spec, const InflowTexture* image) {
  InflowTexture t = image ? *image : inflow_pattern(spec.pattern, spec.width, spec.height, spec.colour, spec.cells);
  for (const BrushStroke& s : spec.strokes) apply_stroke(t, s);
  return t;
}

}  // namespace fc
