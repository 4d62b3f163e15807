#include "core/colormap.h"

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
float linear(float s) { return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f); }
}  // namespace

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
