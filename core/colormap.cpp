#include "core/colormap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fc {

namespace {
struct Anchors {
  const char* name;
  std::vector<glm::vec3> srgb;  // evenly spaced over [0,1]
};
const std::vector<Anchors>& maps() {
  static const std::vector<Anchors> m{
      {"viridis", {{0.267f, 0.005f, 0.329f}, {0.229f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f}, {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}}},
      {"magma", {{0.001f, 0.000f, 0.014f}, {0.316f, 0.072f, 0.485f}, {0.716f, 0.215f, 0.475f}, {0.987f, 0.536f, 0.382f}, {0.987f, 0.991f, 0.750f}}},
      {"coolwarm", {{0.230f, 0.299f, 0.754f}, {0.865f, 0.865f, 0.865f}, {0.706f, 0.016f, 0.150f}}},
      {"grey", {{0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}}},
  };
  return m;
}
float linear(float s) { return srgb_to_linear(s); }

// CIELAB (D65) of an sRGB colour and back, and Moreland's Msh (magnitude, saturation, hue) of
// a Lab colour ("Diverging Color Maps for Scientific Visualization", 2009).
glm::vec3 lab_of(glm::vec3 srgb) {
  const glm::vec3 l(linear(srgb.r), linear(srgb.g), linear(srgb.b));
  const glm::vec3 xyz(0.4124f * l.r + 0.3576f * l.g + 0.1805f * l.b, 0.2126f * l.r + 0.7152f * l.g + 0.0722f * l.b,
                      0.0193f * l.r + 0.1192f * l.g + 0.9505f * l.b);
  const glm::vec3 white(0.95047f, 1.f, 1.08883f);
  auto f = [](float t) { return t > 0.008856f ? std::cbrt(t) : 7.787f * t + 16.f / 116.f; };
  const glm::vec3 n(f(xyz.x / white.x), f(xyz.y / white.y), f(xyz.z / white.z));
  return {116.f * n.y - 16.f, 500.f * (n.x - n.y), 200.f * (n.y - n.z)};
}
glm::vec3 srgb_of_lab(glm::vec3 lab) {
  const float fy = (lab.x + 16.f) / 116.f, fx = fy + lab.y / 500.f, fz = fy - lab.z / 200.f;
  auto g = [](float t) { return t > 0.206893f ? t * t * t : (t - 16.f / 116.f) / 7.787f; };
  const glm::vec3 xyz(0.95047f * g(fx), g(fy), 1.08883f * g(fz));
  const glm::vec3 l(3.2406f * xyz.x - 1.5372f * xyz.y - 0.4986f * xyz.z, -0.9689f * xyz.x + 1.8758f * xyz.y + 0.0415f * xyz.z,
                    0.0557f * xyz.x - 0.2040f * xyz.y + 1.0570f * xyz.z);
  auto s = [](float c) { return std::clamp(linear_to_srgb(std::clamp(c, 0.f, 1.f)), 0.f, 1.f); };
  return {s(l.r), s(l.g), s(l.b)};
}
glm::vec3 msh_of(glm::vec3 lab) {
  const float m = std::sqrt(lab.x * lab.x + lab.y * lab.y + lab.z * lab.z);
  return {m, m > 0.f ? std::acos(std::clamp(lab.x / m, -1.f, 1.f)) : 0.f, std::atan2(lab.z, lab.y)};
}
glm::vec3 lab_of_msh(glm::vec3 msh) {
  return {msh.x * std::cos(msh.y), msh.x * std::sin(msh.y) * std::cos(msh.z), msh.x * std::sin(msh.y) * std::sin(msh.z)};
}
// The hue an unsaturated end takes towards a saturated one, so the map does not swing hue.
float adjusted_hue(glm::vec3 saturated, float unsaturated_m) {
  if (saturated.x >= unsaturated_m) return saturated.z;
  const float spin = saturated.y * std::sqrt(unsaturated_m * unsaturated_m - saturated.x * saturated.x) / (saturated.x * std::sin(saturated.y));
  return saturated.z > -0.3f * 3.14159265f ? saturated.z + spin : saturated.z - spin;
}
glm::vec3 diverging(glm::vec3 a_srgb, glm::vec3 b_srgb, float t) {
  glm::vec3 a = msh_of(lab_of(a_srgb)), b = msh_of(lab_of(b_srgb));
  const float pi = 3.14159265f;
  float hue_gap = std::abs(a.z - b.z);
  if (hue_gap > pi) hue_gap = 2.f * pi - hue_gap;
  if (a.y > 0.05f && b.y > 0.05f && hue_gap > pi / 3.f) {  // through white in the middle
    const float mid = std::max({a.x, b.x, 88.f});
    if (t < 0.5f) b = {mid, 0.f, 0.f}, t *= 2.f;
    else a = {mid, 0.f, 0.f}, t = 2.f * t - 1.f;
  }
  if (a.y < 0.05f && b.y > 0.05f) a.z = adjusted_hue(b, a.x);
  else if (b.y < 0.05f && a.y > 0.05f) b.z = adjusted_hue(a, b.x);
  return srgb_of_lab(lab_of_msh(a + t * (b - a)));
}
}  // namespace

float srgb_to_linear(float s) { return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f); }
float linear_to_srgb(float l) { return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.f / 2.4f) - 0.055f; }

std::string colormap_points_error(const std::vector<float>& p) {
  if (p.size() % 4 != 0) return "x, r, g, b quadruples: " + std::to_string(p.size()) + " numbers is not a multiple of 4";
  if (p.size() < 8) return "at least two points (8 numbers)";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i])) return "number " + std::to_string(i) + " is not finite";
    if (i % 4 != 0 && (p[i] < 0.f || p[i] > 1.f)) return "colour number " + std::to_string(i) + " is outside [0, 1]";
  }
  if (p.front() != 0.f || p[p.size() - 4] != 1.f) return "the points' x must run from 0 to 1";
  for (std::size_t i = 4; i < p.size(); i += 4)
    if (p[i] < p[i - 4]) return "the points' x must not fall (point " + std::to_string(i / 4) + ")";
  return {};
}

std::vector<glm::vec3> colormap_table(const std::vector<float>& p, ColormapSpace space, int size) {
  if (size < 2) throw std::invalid_argument("colormap: need at least 2 entries");
  if (const std::string why = colormap_points_error(p); !why.empty()) throw std::invalid_argument("colormap points: " + why);
  const std::size_t n = p.size() / 4;
  auto color = [&](std::size_t k) { return glm::vec3(p[4 * k + 1], p[4 * k + 2], p[4 * k + 3]); };
  std::vector<glm::vec3> out(static_cast<std::size_t>(size));
  std::size_t k = 0;
  for (int i = 0; i < size; ++i) {
    const float x = float(i) / float(size - 1);
    while (k + 2 < n && p[4 * (k + 1)] <= x) ++k;
    const float x0 = p[4 * k], x1 = p[4 * (k + 1)];
    const float t = x1 > x0 ? std::clamp((x - x0) / (x1 - x0), 0.f, 1.f) : 1.f;
    const glm::vec3 a = color(k), b = color(k + 1);
    glm::vec3 s;
    if (t == 0.f) s = a;
    else if (t == 1.f) s = b;
    else if (space == ColormapSpace::Rgb) s = a + t * (b - a);
    else if (space == ColormapSpace::Lab) s = srgb_of_lab(lab_of(a) + t * (lab_of(b) - lab_of(a)));
    else s = diverging(a, b, t);
    out[std::size_t(i)] = glm::vec3(linear(s.r), linear(s.g), linear(s.b));
  }
  return out;
}

const std::vector<std::string>& colormap_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Anchors& a : maps()) n.emplace_back(a.name);
    return n;
  }();
  return names;
}

std::vector<glm::vec3> colormap_table(std::string_view name, int size) {
  if (size < 2) throw std::invalid_argument("colormap: need at least 2 entries");
  for (const Anchors& a : maps()) {
    if (name != a.name) continue;
    std::vector<glm::vec3> out(static_cast<std::size_t>(size));
    const int k = int(a.srgb.size()) - 1;
    for (int i = 0; i < size; ++i) {
      const float x = float(i) / float(size - 1) * float(k);
      const int j = std::min(int(x), k - 1);
      const glm::vec3 s = a.srgb[std::size_t(j)] + (x - float(j)) * (a.srgb[std::size_t(j) + 1] - a.srgb[std::size_t(j)]);
      out[std::size_t(i)] = glm::vec3(linear(s.r), linear(s.g), linear(s.b));
    }
    return out;
  }
  std::string known;
  for (const std::string& n : colormap_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown colormap '" + std::string(name) + "' (" + known + ")");
}

}  // namespace fc
