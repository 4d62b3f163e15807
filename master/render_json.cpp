#include "master/render_json.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "config/json_fields.h"
#include "core/colormap.h"
#include "gpu/filter/filter_lines.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;
using json_fields::boolean;
using json_fields::number_in;
using json_fields::integer;

namespace {
glm::vec3 rgb_of(const nlohmann::json& c, const std::string& path) {
  if (!c.is_array() || c.size() != 3) throw ConfigError(path, "must be [r, g, b]");
  glm::vec3 rgb;
  for (int k = 0; k < 3; ++k) {
    rgb[k] = number(c[std::size_t(k)], path + "/" + std::to_string(k));
    if (!(rgb[k] >= 0.f && rgb[k] <= 1.f)) throw ConfigError(path + "/" + std::to_string(k), "must be in [0, 1]");
  }
  return rgb;
}

void parse_lights(const nlohmann::json& j, const std::string& path, Lighting& lighting) {
  if (j.contains("headlight")) {
    if (!j["headlight"].is_boolean()) throw ConfigError(path + "/headlight", "must be true or false");
    lighting.headlight = j["headlight"].get<bool>();
  }
  if (!j.contains("lights")) return;
  const auto& list = j["lights"];
  if (!list.is_array()) throw ConfigError(path + "/lights", "must be a list of point lights");
  if (list.size() > std::size_t(kMaxPointLights)) throw ConfigError(path + "/lights", "at most " + std::to_string(kMaxPointLights) + " lights");
  lighting.lights.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = path + "/lights/" + std::to_string(i);
    const auto& l = list[i];
    if (!l.is_object()) throw ConfigError(at, "must be an object with \"position\"");
    allow_keys(l, at, {"position", "color", "intensity"});
    if (!l.contains("position")) throw ConfigError(at + "/position", "missing");
    const auto& p = l["position"];
    if (!p.is_array() || p.size() != 3) throw ConfigError(at + "/position", "must be [x, y, z]");
    PointLight light;
    for (int k = 0; k < 3; ++k) light.position[k] = number(p[std::size_t(k)], at + "/position/" + std::to_string(k));
    if (l.contains("color")) light.color = rgb_of(l["color"], at + "/color");
    if (l.contains("intensity")) {
      light.intensity = number(l["intensity"], at + "/intensity");
      if (!(light.intensity >= 0.f)) throw ConfigError(at + "/intensity", "must not be negative");
    }
    lighting.lights.push_back(light);
  }
}
void parse_lines(const nlohmann::json& j, const std::string& path, RenderSettings& settings) {
  if (!j.is_object()) throw ConfigError(path, "must be an object: {\"width\", \"halo\", ...}");
  allow_keys(j, path, {"width", "world_width", "halo", "halo_ratio", "halo_color", "halo_depth", "shading", "color_attribute", "opacity_attribute",
                       "pulse_per_segment"});
  LineDrawing d = settings.lines.value_or(LineDrawing{});
  LineStyle& y = d.style;
  if (j.contains("world_width")) y.world_width = boolean(j["world_width"], path + "/world_width");
  if (j.contains("width")) y.width = number_in(j["width"], path + "/width", 1e-6f, y.world_width ? 1e6f : 256.f);
  if (j.contains("halo")) {
    const std::string h = text(j["halo"], path + "/halo");
    if (h == "none") y.halo = HaloMode::None;
    else if (h == "invisible") y.halo = HaloMode::Invisible;
    else if (h == "opaque") y.halo = HaloMode::Opaque;
    else if (h == "colored") y.halo = HaloMode::Colored;
    else throw ConfigError(path + "/halo", "must be \"none\", \"invisible\", \"opaque\" or \"colored\"");
  }
  if (j.contains("halo_ratio")) y.halo_ratio = number_in(j["halo_ratio"], path + "/halo_ratio", 1.f, 16.f);
  if (j.contains("halo_color")) y.halo_color = rgb_of(j["halo_color"], path + "/halo_color");
  if (j.contains("halo_depth")) y.halo_depth = number_in(j["halo_depth"], path + "/halo_depth", 0.f, 1.f);
  if (j.contains("shading")) {
    const auto& k = j["shading"];
    const std::string at = path + "/shading";
    if (!k.is_object()) throw ConfigError(at, "must be an object");
    allow_keys(k, at, {"ambient", "diffuse", "diffuse_exponent", "specular", "shininess", "texture_size"});
    LineShading& c = y.shading;
    if (k.contains("ambient")) c.ambient = number_in(k["ambient"], at + "/ambient", 0.f, 1.f);
    if (k.contains("diffuse")) c.diffuse = number_in(k["diffuse"], at + "/diffuse", 0.f, 4.f);
    if (k.contains("diffuse_exponent")) c.diffuse_exponent = number_in(k["diffuse_exponent"], at + "/diffuse_exponent", 0.f, 64.f);
    if (k.contains("specular")) c.specular = number_in(k["specular"], at + "/specular", 0.f, 4.f);
    if (k.contains("shininess")) c.shininess = number_in(k["shininess"], at + "/shininess", 1.f, 1024.f);
    if (k.contains("texture_size")) c.texture_size = int(number_in(k["texture_size"], at + "/texture_size", 2.f, 4096.f));
  }
  if (j.contains("color_attribute")) d.color_attribute = text(j["color_attribute"], path + "/color_attribute");
  if (j.contains("opacity_attribute")) d.opacity_attribute = text(j["opacity_attribute"], path + "/opacity_attribute");
  if (j.contains("pulse_per_segment")) settings.view.pulse_per_segment = boolean(j["pulse_per_segment"], path + "/pulse_per_segment");
  settings.lines = d;
}
}  // namespace

void apply_render_settings(const nlohmann::json& j, const std::string& path, RenderSettings& settings) {
  if (!j.is_object()) throw ConfigError(path, "render settings are an object");
  View& v = settings.view;
  Material& m = settings.material;
  allow_keys(j, path, {"transparency", "moments", "trigonometric", "sigma", "alpha", "colormap", "color", "roughness", "background",
                       "outlines", "opacity", "focus", "headlight", "lights", "ao", "pulse", "depth_cutoff", "depth_opacity", "color_by_depth", "lines"});
  if (j.contains("color_by_depth")) v.color_by_depth = boolean(j["color_by_depth"], path + "/color_by_depth");
  if (j.contains("lines")) parse_lines(j["lines"], path + "/lines", settings);
  if (j.contains("depth_opacity")) {  // 2 to 4 values, near to far, resampled to the 4 the shader takes
    const auto& d = j["depth_opacity"];
    const std::string at = path + "/depth_opacity";
    if (!d.is_array() || d.size() < 2 || d.size() > 4) throw ConfigError(at, "must be a list of 2 to 4 opacities, near to far");
    std::vector<float> o;
    for (std::size_t i = 0; i < d.size(); ++i) {
      o.push_back(number(d[i], at + "/" + std::to_string(i)));
      if (!(o.back() >= 0.f && o.back() <= 1.f)) throw ConfigError(at + "/" + std::to_string(i), "must be in [0, 1]");
    }
    for (int k = 0; k < 4; ++k) {
      const float x = float(k) / 3.f * float(o.size() - 1);
      const std::size_t i = std::min(std::size_t(x), o.size() - 2);
      v.depth_opacity[std::size_t(k)] = o[i] + (o[i + 1] - o[i]) * (x - float(i));
    }
    v.depth_opacity_enabled = true;
  }
  if (j.contains("depth_cutoff")) {
    v.depth_cutoff = number(j["depth_cutoff"], path + "/depth_cutoff");
    if (!(v.depth_cutoff >= 0.f)) throw ConfigError(path + "/depth_cutoff", "must not be negative");
  }
  if (j.contains("pulse")) {
    const auto& q = j["pulse"];
    const std::string at = path + "/pulse";
    if (!q.is_object()) throw ConfigError(at, "must be {\"mode\", \"length\", \"spacing\", \"modulate\"}");
    allow_keys(q, at, {"mode", "length", "spacing", "modulate"});
    Pulse& p = v.pulse;
    if (q.contains("mode")) {
      const std::string m = text(q["mode"], at + "/mode");
      if (m == "up") p.mode = PulseMode::StairUp;
      else if (m == "down") p.mode = PulseMode::StairDown;
      else if (m == "triangle") p.mode = PulseMode::StairTriangle;
      else if (m == "dash") p.mode = PulseMode::Dash;
      else throw ConfigError(at + "/mode", "must be \"up\", \"down\", \"triangle\" or \"dash\"");
    }
    if (q.contains("length")) p.length = number(q["length"], at + "/length");
    if (q.contains("spacing")) p.spacing = number(q["spacing"], at + "/spacing");
    if (!(p.length > 0.f)) throw ConfigError(at + "/length", "must be positive");
    if (!(p.spacing >= 0.f)) throw ConfigError(at + "/spacing", "must not be negative");
    if (q.contains("modulate")) {
      const std::string m = text(q["modulate"], at + "/modulate");
      if (m != "opacity" && m != "width") throw ConfigError(at + "/modulate", "must be \"opacity\" or \"width\"");
      v.pulse_width = m == "width";
    }
    v.pulse_enabled = true;
  }
  if (j.contains("ao")) {
    const auto& a = j["ao"];
    const std::string at = path + "/ao";
    if (!a.is_object()) throw ConfigError(at, "must be {\"voxels\", \"distance\", \"subdivisions\", \"strength\"}");
    allow_keys(a, at, {"voxels", "distance", "subdivisions", "coarsen", "strength", "opacity"});
    if (a.contains("opacity")) {  // density peeling: opacity over the occlusion
      const auto& o = a["opacity"];
      if (!o.is_array() || o.size() < 2) throw ConfigError(at + "/opacity", "must be a list of at least 2 opacities over occlusion 0..1");
      settings.material.ao_opacity_map.clear();
      for (std::size_t i = 0; i < o.size(); ++i) {
        const float x = number(o[i], at + "/opacity/" + std::to_string(i));
        if (!(x >= 0.f && x <= 1.f)) throw ConfigError(at + "/opacity/" + std::to_string(i), "must be in [0, 1]");
        settings.material.ao_opacity_map.push_back(x);
      }
    }
    LineAoParams p;
    if (a.contains("voxels")) p.voxels = integer(a["voxels"], at + "/voxels", 2, 1024);
    if (a.contains("distance")) p.max_distance = number(a["distance"], at + "/distance");
    if (a.contains("subdivisions")) p.subdivisions = integer(a["subdivisions"], at + "/subdivisions", 0, 5);
    if (p.voxels < 2 || p.voxels > 1024) throw ConfigError(at + "/voxels", "must be in 2..1024");
    if (!(p.max_distance >= 1.f && p.max_distance <= 128.f)) throw ConfigError(at + "/distance", "must be in 1..128 voxels");
    if (p.subdivisions < 0 || p.subdivisions > 5) throw ConfigError(at + "/subdivisions", "must be in 0..5");
    if (a.contains("coarsen")) p.coarsen = integer(a["coarsen"], at + "/coarsen", 1, 16);
    if (p.coarsen < 1 || p.coarsen > 16) throw ConfigError(at + "/coarsen", "must be in 1..16 (1: the exact method)");
    if (a.contains("strength")) {
      settings.material.ao_strength = number(a["strength"], at + "/strength");
      if (!(settings.material.ao_strength >= 0.f && settings.material.ao_strength <= 1.f)) throw ConfigError(at + "/strength", "must be in [0, 1]");
    }
    settings.ao = p;
  }
  parse_lights(j, path, settings.lighting);
  if (j.contains("focus")) {
    const std::string f = text(j["focus"], path + "/focus");
    try {
      parse_line_filter(f);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + "/focus", e.what());
    }
    settings.focus = f;
  }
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
  if (j.contains("color")) m.color = rgb_of(j["color"], path + "/color");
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

}  // namespace fc
