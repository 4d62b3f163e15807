#include "master/render_json.h"

#include <nlohmann/json.hpp>

#include "config/json_fields.h"
#include "core/colormap.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;

void apply_render_settings(const nlohmann::json& j, const std::string& path, View& v) {
  if (!j.is_object()) throw ConfigError(path, "render settings are an object");
  allow_keys(j, path, {"transparency", "sigma", "alpha", "colormap", "roughness", "background", "outlines", "opacity"});
  if (j.contains("opacity")) {
    const auto& o = j["opacity"];
    if (!o.is_array() || o.size() < 2) throw ConfigError(path + "/opacity", "must be a list of at least 2 opacities over [0, 1]");
    v.opacity_map.clear();
    for (std::size_t i = 0; i < o.size(); ++i) {
      const float a = number(o[i], path + "/opacity/" + std::to_string(i));
      if (!(a >= 0.f && a <= 1.f)) throw ConfigError(path + "/opacity/" + std::to_string(i), "must be in [0, 1]");
      v.opacity_map.push_back(a);
    }
  }
  if (j.contains("outlines")) {
    if (!j["outlines"].is_boolean()) throw ConfigError(path + "/outlines", "must be true or false");
    v.outlines = j["outlines"].get<bool>();
  }
  if (j.contains("transparency")) {
    const std::string t = text(j["transparency"], path + "/transparency");
    if (t == "opaque") v.transparency = View::Transparency::Opaque;
    else if (t == "blended") v.transparency = View::Transparency::Blended;
    else if (t == "mboit") v.transparency = View::Transparency::Mboit;
    else if (t == "exact") v.transparency = View::Transparency::Exact;
    else throw ConfigError(path + "/transparency", "must be \"opaque\", \"blended\", \"mboit\" or \"exact\"");
  }
  if (j.contains("sigma")) {
    v.sigma = number(j["sigma"], path + "/sigma");
    if (v.sigma < 0.f) throw ConfigError(path + "/sigma", "must not be negative");
  }
  if (j.contains("alpha")) {
    v.alpha = number(j["alpha"], path + "/alpha");
    if (!(v.alpha >= 0.f && v.alpha <= 1.f)) throw ConfigError(path + "/alpha", "must be in [0, 1]");
  }
  if (j.contains("colormap")) {
    v.colormap = text(j["colormap"], path + "/colormap");
    try {
      colormap_table(v.colormap, 2);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + "/colormap", e.what());
    }
  }
  if (j.contains("roughness")) {
    v.roughness = number(j["roughness"], path + "/roughness");
    if (!(v.roughness > 0.f && v.roughness <= 1.f)) throw ConfigError(path + "/roughness", "must be in (0, 1]");
  }
  if (j.contains("background")) {
    const auto& b = j["background"];
    if (!b.is_array() || b.size() != 4) throw ConfigError(path + "/background", "must be [r, g, b, a]");
    for (int k = 0; k < 4; ++k) v.background[k] = number(b[std::size_t(k)], path + "/background/" + std::to_string(k));
  }
}

}  // namespace fc
