#include "config/paraview_preset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/enum_names.h"

namespace fc {

namespace {
using json = nlohmann::json;

constexpr std::uintmax_t kMaxPresetFileBytes = 16u << 20;

float finite_at(const json& v, const std::string& at, const std::string& file) {
  if (!v.is_number()) throw ConfigError(at, "must be a number", file);
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 3.0e38) throw ConfigError(at, "must be a finite number", file);
  return float(d);
}

// Points of `stride` numbers: x is normalised from [x0, x1] to [0, 1]; the rest are checked
// to lie in [0, 1] where `unit` says so.
std::vector<float> points_at(const json& p, const std::string& at, std::size_t stride, std::size_t used, const std::string& file, float& x0, float& x1) {
  if (!p.is_array() || p.size() < 2 * stride || p.size() % stride != 0 || p.size() > 4096 * stride)
    throw ConfigError(at, "must be a list of " + std::to_string(stride) + " numbers per point, at least 2 points", file);
  std::vector<float> raw;
  for (std::size_t i = 0; i < p.size(); ++i) raw.push_back(finite_at(p[i], at + "/" + std::to_string(i), file));
  x0 = raw.front(), x1 = raw[raw.size() - stride];
  for (std::size_t i = stride; i < raw.size(); i += stride)
    if (raw[i] < raw[i - stride]) throw ConfigError(at + "/" + std::to_string(i), "the points' x must not fall", file);
  if (!(x1 > x0)) throw ConfigError(at, "the points must span a range of x", file);
  std::vector<float> out;
  for (std::size_t i = 0; i < raw.size(); i += stride) {
    out.push_back(i + stride >= raw.size() ? 1.f : i == 0 ? 0.f : std::clamp((raw[i] - x0) / (x1 - x0), 0.f, 1.f));
    for (std::size_t k = 1; k < used; ++k) {
      const float c = raw[i + k];
      if (c < 0.f || c > 1.f) throw ConfigError(at + "/" + std::to_string(i + k), "must be in [0, 1]", file);
      out.push_back(c);
    }
  }
  return out;
}

ColormapPreset preset_at(const json& j, const std::string& at, const std::string& file) {
  if (!j.is_object()) throw ConfigError(at, "must be a preset object {\"Name\", \"ColorSpace\", \"RGBPoints\"}", file);
  ColormapPreset p;
  p.name = j.contains("Name") && j["Name"].is_string() ? j["Name"].get<std::string>() : "imported";
  if (j.contains("ColorSpace")) {
    if (!j["ColorSpace"].is_string()) throw ConfigError(at + "/ColorSpace", "must be a name", file);
    const std::string s = j["ColorSpace"].get<std::string>();
    if (s == "RGB") p.space = ColormapSpace::Rgb;
    else if (s == "Lab" || s == "Lab/CIEDE2000" || s == "CIELAB") p.space = ColormapSpace::Lab;
    else if (s == "Diverging") p.space = ColormapSpace::Diverging;
    else throw ConfigError(at + "/ColorSpace", "\"" + s + "\" is not supported (RGB, Lab, Diverging)", file);
  }
  if (!j.contains("RGBPoints"))
    throw ConfigError(at, j.contains("IndexedColors") ? "an indexed (categorical) preset has no RGBPoints; only continuous maps can be imported"
                                                      : "has no RGBPoints",
                      file);
  p.rgb_points = points_at(j["RGBPoints"], at + "/RGBPoints", 4, 4, file, p.x_min, p.x_max);
  if (j.contains("Points")) {
    float a = 0.f, b = 1.f;
    // x, opacity, midpoint, sharpness: the midpoint and sharpness shape each segment in
    // ParaView; their defaults (0.5, 0) are linear, which is how they are read here.
    p.opacity_points = points_at(j["Points"], at + "/Points", 4, 2, file, a, b);
  }
  return p;
}

float sample(const std::vector<float>& points, std::size_t stride, std::size_t channel, float x) {
  const std::size_t n = points.size() / stride;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const float x0 = points[k * stride], x1 = points[(k + 1) * stride];
    if (x > x1 && k + 2 < n) continue;
    const float t = x1 > x0 ? std::clamp((x - x0) / (x1 - x0), 0.f, 1.f) : 1.f;
    return points[k * stride + channel] + t * (points[(k + 1) * stride + channel] - points[k * stride + channel]);
  }
  return points[channel];
}
}  // namespace

std::vector<ColormapPreset> paraview_presets_from_json(const json& j, const std::string& file) {
  std::vector<ColormapPreset> out;
  if (j.is_array()) {
    if (j.empty()) throw ConfigError("/", "an empty list of presets", file);
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(preset_at(j[i], "/" + std::to_string(i), file));
  } else {
    out.push_back(preset_at(j, "", file));
  }
  return out;
}

std::vector<ColormapPreset> read_paraview_presets(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw ConfigError("", "cannot read the preset file: " + ec.message(), path);
  if (bytes > kMaxPresetFileBytes) throw ConfigError("", std::to_string(bytes) + " bytes is more than a preset file's 16 MiB", path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (j.is_discarded()) throw ConfigError("", "not JSON", path);
  return paraview_presets_from_json(j, path);
}

json paraview_preset_json(const ColormapPreset& p) {
  json rgb = json::array(), opacity = json::array();
  for (float x : p.rgb_points) rgb.push_back(float_json(x));
  json o{{"Name", p.name}, {"ColorSpace", p.space == ColormapSpace::Rgb ? "RGB" : p.space == ColormapSpace::Lab ? "Lab" : "Diverging"},
         {"RGBPoints", rgb}, {"Creator", "flowcave"}};
  for (std::size_t i = 0; i + 1 < p.opacity_points.size(); i += 2) {
    for (float v : {p.opacity_points[i], p.opacity_points[i + 1], 0.5f, 0.f}) opacity.push_back(float_json(v));
  }
  if (!opacity.empty()) o["Points"] = opacity;
  return json::array({o});
}

ColormapPreset preset_of(const RenderSpec& r) {
  const Material& m = r.material;
  ColormapPreset p;
  p.name = m.colormap;
  p.space = m.colormap_space;
  if (!m.colormap_points.empty()) {
    p.rgb_points = m.colormap_points;
  } else {
    const int n = 17;
    const std::vector<glm::vec3> t = m.color ? std::vector<glm::vec3>(n, *m.color) : colormap_table(m.colormap, n);
    for (int i = 0; i < n; ++i) {
      const glm::vec3 c = t[std::size_t(i)];
      for (float v : {float(i) / float(n - 1), linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)}) p.rgb_points.push_back(v);
    }
    if (m.color) p.name = "constant";
  }
  for (std::size_t i = 0; i < m.opacity_map.size(); ++i) {
    p.opacity_points.push_back(float(i) / float(m.opacity_map.size() - 1));
    p.opacity_points.push_back(m.opacity_map[i]);
  }
  return p;
}

json preset_patch(const ColormapPreset& p) {
  json points = json::array();
  for (float x : p.rgb_points) points.push_back(float_json(x));
  json r{{"colormap", p.name}, {"colormap_points", points}, {"colormap_space", name_of(kColormapSpaceNames, p.space)}, {"color", nullptr}};
  if (!p.opacity_points.empty()) {
    json o = json::array();
    for (int i = 0; i < 64; ++i) o.push_back(float_json(std::clamp(sample(p.opacity_points, 2, 1, float(i) / 63.f), 0.f, 1.f)));
    r["opacity"] = o;
  }
  return json{{"render", r}};
}

}  // namespace fc
