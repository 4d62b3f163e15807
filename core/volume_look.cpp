#include "core/volume_look.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include <glm/common.hpp>

namespace fc {

namespace {
std::string names_of(const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  return known;
}

float fract(float x) { return x - std::floor(x); }

void validate(const OpacityTable& t, const char* what) {
  if (!(t.period > 0.f) || !std::isfinite(t.period)) throw std::invalid_argument(std::string(what) + ": period must be positive");
  if (!std::isfinite(t.cycles)) throw std::invalid_argument(std::string(what) + ": cycles must be finite");
  if (t.values.size() > 4096) throw std::invalid_argument(std::string(what) + ": at most 4096 entries");
  for (float v : t.values)
    if (!(v >= 0.f && v <= 1.f)) throw std::invalid_argument(std::string(what) + ": entries must lie in [0, 1]");
}
}  // namespace

float table_factor(const OpacityTable& table, float t, float phase) {
  if (table.values.empty()) return 1.f;
  const float n = float(table.values.size());
  // Entry k is centred at (k + 0.5) / n of the period, as a texel is.
  const float x = fract(t / table.period - table.cycles * phase) * n - 0.5f;
  const float k = std::floor(x), w = x - k;
  const auto at = [&](float i) { return table.values[std::size_t(std::fmod(i + n, n))]; };
  return at(k) * (1.f - w) + at(k + 1.f) * w;
}

float release_age(const VolumeLook& look, float phase) {
  if (look.age_from < 0.f) return -1.f;
  return look.age_from + (look.age_to - look.age_from) * phase;
}

const std::vector<std::string>& opacity_table_names() {
  static const std::vector<std::string> names{"puffs", "bands", "saw"};
  return names;
}

std::vector<float> opacity_table(const std::string& name, int size) {
  if (size < 2 || size > 4096) throw std::invalid_argument("opacity table of " + std::to_string(size) + " entries: must be 2..4096");
  std::vector<float> v(static_cast<std::size_t>(size));
  for (int k = 0; k < size; ++k) {
    const float x = (float(k) + 0.5f) / float(size);
    if (name == "puffs") {
      const float d = (x - 0.5f) / 0.15f;
      v[std::size_t(k)] = std::exp(-0.5f * d * d);
    } else if (name == "bands") {
      v[std::size_t(k)] = x < 0.5f ? 1.f : 0.f;
    } else if (name == "saw") {
      v[std::size_t(k)] = x;
    } else {
      throw std::invalid_argument("'" + name + "' is not an opacity table (" + names_of(opacity_table_names()) + ")");
    }
  }
  return v;
}

const std::vector<std::string>& detail_pattern_names() {
  static const std::vector<std::string> names{"grid", "dots"};
  return names;
}

InflowTexture detail_pattern(const std::string& name, int size, glm::vec4 colour, int cells) {
  if (size < 4 || size > 2048) throw std::invalid_argument("detail texture of " + std::to_string(size) + " texels a side: must be 4..2048");
  if (cells < 1 || cells > size / 2) throw std::invalid_argument("detail pattern '" + name + "': cells must be 1.." + std::to_string(size / 2));
  if (name == "grid") return inflow_pattern("grid", size, size, colour, cells);
  if (name != "dots") throw std::invalid_argument("'" + name + "' is not a detail pattern (" + names_of(detail_pattern_names()) + ")");
  // Poisson disc samples on the unit torus: dart throwing with a minimum distance of 1 / cells,
  // a fixed linear congruential sequence so the pattern is the same on every machine.
  const float spacing = 1.f / float(cells), radius = 0.3f * spacing;
  std::vector<glm::vec2> dots;
  std::uint32_t state = 12345u;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  auto torus_distance2 = [](glm::vec2 a, glm::vec2 b) {
    glm::vec2 d = glm::abs(a - b);
    d = glm::min(d, glm::vec2(1.f) - d);
    return d.x * d.x + d.y * d.y;
  };
  for (int tries = 0; tries < 64 * cells * cells; ++tries) {
    const glm::vec2 p{next(), next()};
    if (std::none_of(dots.begin(), dots.end(), [&](glm::vec2 q) { return torus_distance2(p, q) < spacing * spacing; })) dots.push_back(p);
  }
  InflowTexture t{size, size, std::vector<glm::vec4>(std::size_t(size) * std::size_t(size), glm::vec4(0.f))};
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const glm::vec2 c{(float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size)};
      for (const glm::vec2& q : dots)
        if (torus_distance2(c, q) <= radius * radius) {
          t.at(i, j) = colour;
          break;
        }
    }
  return t;
}

void validate(const VolumeLook& look) {
  if (!(look.density >= 0.f) || !std::isfinite(look.density)) throw std::invalid_argument("volume density must be a non-negative number");
  validate(look.table, "volume opacity table");
  validate(look.detail_table, "detail opacity table");
  if (!std::isfinite(look.age_from) || !std::isfinite(look.age_to)) throw std::invalid_argument("release age must be finite");
  if (look.age_from >= 0.f && look.age_to < 0.f) throw std::invalid_argument("release age: the end must not be negative");
  if (!look.detail.texels.empty()) {
    if (look.detail.width < 1 || look.detail.height < 1 || look.detail.width > 2048 || look.detail.height > 2048 ||
        look.detail.texels.size() != std::size_t(look.detail.width) * std::size_t(look.detail.height))
      throw std::invalid_argument("detail texture: each side must be 1..2048 and hold width x height texels");
    if (!(look.detail_tiles.x > 0.f && look.detail_tiles.y > 0.f)) throw std::invalid_argument("detail tiles must be positive");
  }
  if (std::uint8_t(look.detail_mode) > std::uint8_t(DetailMode::Over)) throw std::invalid_argument("detail mode out of range");
}

}  // namespace fc
