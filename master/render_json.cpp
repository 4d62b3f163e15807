#include "master/render_json.h"

#include <nlohmann/json.hpp>

#include "config/json_fields.h"
#include "core/colormap.h"
#include "gpu/filter/filter_lines.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;

void apply_render_settings(const nlohmann::json& j, const std::string& path, View& v, Material& m) {
  if (!j.is_object()) throw ConfigError(path, "render settings are an object");
  allow_keys(j, path, {"transparency", "moments", "trigonometric", "sigma", "alpha", "colormap", "color", "roughness", "background",
                       "outlines", "opacity", "focus"});
  focus_filter(j, path);
  if (j.contains("opacity")) {
    const auto& o = j["opacity"];
    if (!o.is_array() || o.size() < 2) throw ConfigError(path + "/opacity", "must be a list of at least 2 opacities over [0, 1]");
    m.opacity_map.clear();
    for (std::size_t i = 0; i < o.size(); ++i) {
      const float a = number(o[i], path + "/opacity/" + std::to_string(i));
      if (!(a >= 0.f && a <= 1.f)) throw ConfigError(path + "/opacity/" + std::to_string(i), "must be in [0, 1]");
      m.opacity_map.push_back(a);
    }
  }
  if (j.contains("outlines")) {
    if (!j["outlines"].is_boolean()) throw ConfigError(path + "/outlines", "must be true or false");
    v.outlines = j["outlines"].get<bool>();
  }
  if (j.contains("transparency")) {
    const std::string t = text(j["transparency"], path + "/transparency");
    if (t == "opaque") m.transparent = false;
    else if (t == "blended") v.transparency = View::Transparency::Blended;
    else if (t == "mboit") v.transparency = View::Transparency::Mboit;
    else if (t == "exact") v.transparency = View::Transparency::Exact;
    else throw ConfigError(path + "/transparency", "must be \"opaque\", \"blended\", \"mboit\" or \"exact\"");
    if (t != "opaque") m.transparent = true;
  }
  if (j.contains("moments")) {
    const float n = number(j["moments"], path + "/moments");
    if (n != 4.f && n != 6.f && n != 8.f) throw ConfigError(path + "/moments", "must be 4, 6 or 8");
    v.moments = int(n);
  }
  if (j.contains("trigonometric")) {
    if (!j["trigonometric"].is_boolean()) throw ConfigError(path + "/trigonometric", "must be true or false");
    v.trigonometric_moments = j["trigonometric"].get<bool>();
  }
  if (j.contains("color")) {
    const auto& c = j["color"];
    if (!c.is_array() || c.size() != 3) throw ConfigError(path + "/color", "must be [r, g, b]");
    glm::vec3 rgb;
    for (int k = 0; k < 3; ++k) {
      rgb[k] = number(c[std::size_t(k)], path + "/color/" + std::to_string(k));
      if (!(rgb[k] >= 0.f && rgb[k] <= 1.f)) throw ConfigError(path + "/color/" + std::to_string(k), "must be in [0, 1]");
    }
    m.color = rgb;
  }
  if (j.contains("sigma")) {
    m.sigma = number(j["sigma"], path + "/sigma");
    if (m.sigma < 0.f) throw ConfigError(path + "/sigma", "must not be negative");
  }
  if (j.contains("alpha")) {
    m.alpha = number(j["alpha"], path + "/alpha");
    if (!(m.alpha >= 0.f && m.alpha <= 1.f)) throw ConfigError(path + "/alpha", "must be in [0, 1]");
  }
  if (j.contains("colormap")) {
    m.colormap = text(j["colormap"], path + "/colormap");
    try {
      colormap_table(m.colormap, 2);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + "/colormap", e.what());
    }
  }
  if (j.contains("roughness")) {
    m.roughness = number(j["roughness"], path + "/roughness");
    if (!(m.roughness > 0.f && m.roughness <= 1.f)) throw ConfigError(path + "/roughness", "must be in (0, 1]");
  }
  if (j.contains("background")) {
    const auto& b = j["background"];
    if (!b.is_array() || b.size() != 4) throw ConfigError(path + "/background", "must be [r, g, b, a]");
    for (int k = 0; k < 4; ++k) v.background[k] = number(b[std::size_t(k)], path + "/background/" + std::to_string(k));
  }
}

std::string focus_filter(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object() || !j.contains("focus")) return {};
  const std::string f = text(j["focus"], path + "/focus");
  try {
    parse_line_filter(f);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path + "/focus", e.what());
  }
  return f;
}

}  // namespace fc
