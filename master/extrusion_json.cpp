#include "master/extrusion_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/json_fields.h"
#include "config/glyph_json.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;

LongitudinalKernel parse_longitudinal_kernel(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "a kernel is {\"shape\": ...} or {\"table\": [...]}");
  allow_keys(j, path, {"shape", "ramps", "table", "floor"});
  LongitudinalKernel k;
  if (j.contains("table")) {
    if (!j["table"].is_array()) throw ConfigError(path + "/table", "must be a list of numbers");
    k.shape = KernelShape::Table;
    for (std::size_t i = 0; i < j["table"].size(); ++i) k.table.push_back(number(j["table"][i], path + "/table/" + std::to_string(i)));
  } else if (j.contains("shape")) {
    const std::string s = text(j["shape"], path + "/shape");
    if (s == "constant") k.shape = KernelShape::Constant;
    else if (s == "ramp") k.shape = KernelShape::Ramp;
    else if (s == "ramps") k.shape = KernelShape::Ramps;
    else if (s == "triangle") k.shape = KernelShape::Triangle;
    else throw ConfigError(path + "/shape", "'" + s + "' is not constant, ramp, ramps or triangle");
  }
  if (j.contains("ramps")) {
    if (!j["ramps"].is_number_integer()) throw ConfigError(path + "/ramps", "must be an integer");
    k.ramps = j["ramps"].get<int>();
  }
  if (j.contains("floor")) k.floor = number(j["floor"], path + "/floor");
  try {
    validate(k);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path, e.what());
  }
  return k;
}

ExtrusionConfig parse_extrusion(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "extrusion settings are an object");
  allow_keys(j, path, {"glyphs", "glyph_attribute", "color_attribute", "radius", "radius_kernel", "kernel_attribute", "opacity_kernel",
                       "radius_attribute", "radius_scale", "frames", "ribbons"});
  ExtrusionConfig c;
  ExtrudeParams& p = c.params;
  if (j.contains("glyphs")) p.glyphs = parse_glyph_transfer_function(j["glyphs"], path + "/glyphs");
  if (j.contains("glyph_attribute")) p.glyph_attribute = text(j["glyph_attribute"], path + "/glyph_attribute");
  if (j.contains("color_attribute")) p.color_attribute = text(j["color_attribute"], path + "/color_attribute");
  if (j.contains("radius")) {
    p.radius = number(j["radius"], path + "/radius");
    if (!(p.radius > 0.f)) throw ConfigError(path + "/radius", "must be positive");
  }
  if (j.contains("radius_kernel")) p.radius_kernel = parse_longitudinal_kernel(j["radius_kernel"], path + "/radius_kernel");
  if (j.contains("kernel_attribute")) p.kernel_attribute = text(j["kernel_attribute"], path + "/kernel_attribute");
  if (j.contains("opacity_kernel")) p.opacity_kernel = parse_longitudinal_kernel(j["opacity_kernel"], path + "/opacity_kernel");
  if (j.contains("radius_attribute")) p.radius_attribute = text(j["radius_attribute"], path + "/radius_attribute");
  if (j.contains("radius_scale")) {
    const auto& r = j["radius_scale"];
    if (!r.is_array() || r.size() != 2) throw ConfigError(path + "/radius_scale", "must be [min, max]");
    p.radius_min_scale = number(r[0], path + "/radius_scale/0");
    p.radius_max_scale = number(r[1], path + "/radius_scale/1");
  }
  if (j.contains("frames")) {
    const std::string f = text(j["frames"], path + "/frames");
    if (f == "rmf") p.frames = FrameSource::RotationMinimizing;
    else if (f == "traced") p.frames = FrameSource::Traced;
    else throw ConfigError(path + "/frames", "must be \"rmf\" or \"traced\"");
  }
  if (j.contains("ribbons")) {
    if (!j["ribbons"].is_boolean()) throw ConfigError(path + "/ribbons", "must be true or false");
    c.ribbons = j["ribbons"].get<bool>();
  }
  return c;
}

}  // namespace fc
