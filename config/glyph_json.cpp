#include "config/glyph_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "config/json_fields.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;

namespace {

template <class F>
auto with_path(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path, e.what());
  }
}

}  // namespace

Glyph parse_glyph(const nlohmann::json& j, const std::string& path) {
  if (j.is_array()) {
    Glyph g;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string at = path + "/" + std::to_string(i);
      const auto& v = j[i];
      if (!v.is_array() || v.size() != 3) throw ConfigError(at, "a glyph vertex is [y, z, \"flat\" | \"smooth\"]");
      g.points.push_back({number(v[0], at + "/0"), number(v[1], at + "/1")});
      if (v[2] == "flat") g.kinds.push_back(VertexKind::Flat);
      else if (v[2] == "smooth") g.kinds.push_back(VertexKind::Smooth);
      else throw ConfigError(at + "/2", "flag must be \"flat\" or \"smooth\"");
    }
    with_path(path, [&] { validate(g); return 0; });
    return g;
  }
  if (!j.is_object()) throw ConfigError(path, "a glyph is a list of [y, z, flag] or {\"shape\": ..., \"vertices\": N}");
  allow_keys(j, path, {"shape", "vertices", "a", "b", "inner", "thickness"});
  if (!j.contains("shape") || !j["shape"].is_string()) throw ConfigError(path + "/shape", "missing, or not a string");
  if (!j.contains("vertices") || !j["vertices"].is_number_integer()) throw ConfigError(path + "/vertices", "missing, or not an integer");
  const std::string shape = j["shape"];
  const std::int64_t n64 = j["vertices"].get<std::int64_t>();
  if (n64 < 3 || n64 > 4096) throw ConfigError(path + "/vertices", std::to_string(n64) + " is not in [3, 4096]");
  const int n = int(n64);
  auto opt = [&](const char* key, float fallback) { return j.contains(key) ? number(j[key], path + "/" + key) : fallback; };
  Glyph g = with_path(path, [&] {
    if (shape == "circle") return make_circle(n);
    if (shape == "ellipse") return make_ellipse(n, opt("a", 1.f), opt("b", 0.5f));
    if (shape == "triangle") return make_triangle(n);
    if (shape == "quad") return make_quad(n);
    if (shape == "star") return make_star(n, opt("inner", 0.5f));
    if (shape == "ribbon") return make_ribbon(n, opt("thickness", 1e-3f));
    throw std::invalid_argument("unknown shape '" + shape + "' (circle, ellipse, triangle, quad, star, ribbon)");
  });
  with_path(path, [&] { validate(g); return 0; });
  return g;
}

GlyphTransferFunction parse_glyph_transfer_function(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "a glyph transfer function is an object with \"stops\"");
  allow_keys(j, path, {"mode", "instant", "stops"});
  GlyphTransferFunction tf;
  if (j.contains("mode")) {
    const auto& m = j["mode"];
    if (m == "continuous") tf.mode = MorphMode::Continuous;
    else if (m == "instant") tf.mode = MorphMode::Instant;
    else if (m == "threshold") tf.mode = MorphMode::Threshold;
    else throw ConfigError(path + "/mode", "must be \"continuous\", \"instant\" or \"threshold\"");
  }
  if (j.contains("instant")) tf.instant = number(j["instant"], path + "/instant");
  if (!j.contains("stops") || !j["stops"].is_array() || j["stops"].empty()) throw ConfigError(path + "/stops", "missing, or not a non-empty list");
  for (std::size_t i = 0; i < j["stops"].size(); ++i) {
    const std::string at = path + "/stops/" + std::to_string(i);
    const auto& s = j["stops"][i];
    if (!s.is_object()) throw ConfigError(at, "a stop is {\"value\": v, \"glyph\": ...}");
    allow_keys(s, at, {"value", "glyph"});
    if (!s.contains("value")) throw ConfigError(at + "/value", "missing");
    if (!s.contains("glyph")) throw ConfigError(at + "/glyph", "missing");
    tf.stops.push_back({number(s["value"], at + "/value"), parse_glyph(s["glyph"], at + "/glyph")});
  }
  // Cross-stop checks (order, matching vertex counts) name the stop in their message.
  with_path(path, [&] { validate(tf); return 0; });
  return tf;
}

nlohmann::json to_json(const Glyph& g) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t i = 0; i < g.points.size(); ++i) {
    j.push_back({g.points[i].x, g.points[i].y, g.kinds[i] == VertexKind::Flat ? "flat" : "smooth"});
  }
  return j;
}

nlohmann::json to_json(const GlyphTransferFunction& tf) {
  nlohmann::json j;
  j["mode"] = tf.mode == MorphMode::Continuous ? "continuous" : tf.mode == MorphMode::Instant ? "instant" : "threshold";
  j["instant"] = tf.instant;
  j["stops"] = nlohmann::json::array();
  for (const GlyphStop& s : tf.stops) j["stops"].push_back({{"value", s.value}, {"glyph", to_json(s.glyph)}});
  return j;
}

}  // namespace fc
