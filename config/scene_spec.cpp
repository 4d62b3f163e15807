#include "config/scene_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/glyph_json.h"
#include "config/implicit_spec.h"
#include "config/json_fields.h"
#include "core/colormap.h"
#include "core/line_filter.h"

namespace fc {

using json = nlohmann::json;
using json_fields::allow_keys;
using json_fields::boolean;
using json_fields::integer;
using json_fields::number;
using json_fields::number_in;
using json_fields::text;

json merge_diff(const json& from, const json& to) {
  if (!from.is_object() || !to.is_object()) return to;
  json patch = json::object();
  for (auto it = from.begin(); it != from.end(); ++it)
    if (!to.contains(it.key())) patch[it.key()] = nullptr;
  for (auto it = to.begin(); it != to.end(); ++it) {
    if (!from.contains(it.key())) {
      patch[it.key()] = it.value();
    } else if (from[it.key()] != it.value()) {
      patch[it.key()] = from[it.key()].is_object() && it.value().is_object() ? merge_diff(from[it.key()], it.value()) : it.value();
    }
  }
  return patch;
}

json spec_patch(const SceneSpec& from, const SceneSpec& to) { return merge_diff(to_json(from), to_json(to)); }

json float_json(float x) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return json(std::strtod(std::string(b, r.ptr).c_str(), nullptr));
}

namespace {

template <class E, std::size_t N>
E enum_at(const json& j, const std::string& path, const NameTable<E, N>& table) {
  const std::string name = text(j, path);
  if (const std::optional<E> e = value_of(table, name)) return *e;
  throw ConfigError(path, "'" + name + "' is not " + names_of(table));
}

// Runs `read` on j[key] when the key is there.
template <class F>
void optional_key(const json& j, const char* key, const std::string& path, F&& read) {
  if (j.contains(key)) read(j[key], path + "/" + key);
}

const json& object_at(const json& j, const std::string& path, const char* what) {
  if (!j.is_object()) throw ConfigError(path, std::string("must be an object: ") + what);
  return j;
}

template <std::size_t N>
std::array<float, N> finite_numbers(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != N) throw ConfigError(path, "must be a list of " + std::to_string(N) + " numbers");
  std::array<float, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = number(j[i], path + "/" + std::to_string(i));
  return a;
}

std::vector<float> unit_numbers(const json& j, const std::string& path, std::size_t least, std::size_t most, const char* what) {
  if (!j.is_array() || j.size() < least || j.size() > most) throw ConfigError(path, std::string("must be ") + what);
  std::vector<float> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number_in(j[i], path + "/" + std::to_string(i), 0.f, 1.f));
  return v;
}

glm::vec3 rgb_of(const json& c, const std::string& path) {
  if (!c.is_array() || c.size() != 3) throw ConfigError(path, "must be [r, g, b]");
  glm::vec3 rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = number_in(c[std::size_t(k)], path + "/" + std::to_string(k), 0.f, 1.f);
  return rgb;
}

template <class V>
json floats_json(const V& v) {
  json a = json::array();
  for (float x : v) a.push_back(float_json(x));
  return a;
}
json vec3_json(const glm::vec3& v) { return json::array({float_json(v.x), float_json(v.y), float_json(v.z)}); }

// --- data, seeding, tracing ---------------------------------------------------------------

DataSpec parse_data(const json& j, const std::string& path) {
  object_at(j, path, "{\"field\", \"dims\", ...}");
  allow_keys(j, path, {"field", "dims", "time", "array", "nan_as_zero", "lines"});
  DataSpec d;
  optional_key(j, "field", path, [&](const json& v, const std::string& at) {
    d.field = text(v, at);
    if (d.field.empty()) throw ConfigError(at, "must name a built-in field or a file");
  });
  optional_key(j, "dims", path, [&](const json& v, const std::string& at) {
    if (v.is_number()) {
      d.dims = glm::ivec3(integer(v, at, 2, 2048));
      return;
    }
    if (!v.is_array() || v.size() != 3) throw ConfigError(at, "must be N or [NX, NY, NZ]");
    for (int k = 0; k < 3; ++k) d.dims[k] = integer(v[std::size_t(k)], at + "/" + std::to_string(k), 2, 2048);
  });
  optional_key(j, "time", path, [&](const json& v, const std::string& at) { d.time = number(v, at); });
  optional_key(j, "array", path, [&](const json& v, const std::string& at) { d.array = text(v, at); });
  optional_key(j, "nan_as_zero", path, [&](const json& v, const std::string& at) { d.nan_as_zero = boolean(v, at); });
  optional_key(j, "lines", path, [&](const json& v, const std::string& at) { d.lines = text(v, at); });
  return d;
}

std::uint64_t count_at(const json& j, const std::string& path, std::uint64_t most) {
  if (!j.is_number_integer() || (!j.is_number_unsigned() && j.get<std::int64_t>() < 0)) {
    throw ConfigError(path, "must be a whole number from 0");
  }
  const std::uint64_t n = j.get<std::uint64_t>();
  if (n > most) throw ConfigError(path, "must be at most " + std::to_string(most));
  return n;
}

SeedingSpec parse_seeding(const json& j, const std::string& path) {
  object_at(j, path, "{\"placement\", \"count\", ...}");
  allow_keys(j, path, {"placement", "count", "random_seed", "box", "rake", "plane", "plane_resolution", "file"});
  SeedingSpec s;
  optional_key(j, "placement", path, [&](const json& v, const std::string& at) { s.placement = enum_at(v, at, kSeedPlacementNames); });
  optional_key(j, "count", path, [&](const json& v, const std::string& at) { s.count = count_at(v, at, 100'000'000); });
  optional_key(j, "random_seed", path, [&](const json& v, const std::string& at) { s.random_seed = count_at(v, at, ~std::uint64_t(0)); });
  optional_key(j, "box", path, [&](const json& v, const std::string& at) {
    s.box = finite_numbers<6>(v, at);
    const auto& b = *s.box;
    // A flat box is fine (seeds on a plane region); an inverted one is a mistake.
    if (!(b[0] <= b[3] && b[1] <= b[4] && b[2] <= b[5])) throw ConfigError(at, "the lower corner must not be above the upper corner on any axis");
  });
  optional_key(j, "rake", path, [&](const json& v, const std::string& at) { s.rake = finite_numbers<6>(v, at); });
  optional_key(j, "plane", path, [&](const json& v, const std::string& at) { s.plane = finite_numbers<9>(v, at); });
  optional_key(j, "plane_resolution", path, [&](const json& v, const std::string& at) {
    if (!v.is_array() || v.size() != 2) throw ConfigError(at, "must be [NU, NV]");
    s.plane_resolution = {integer(v[0], at + "/0", 1, 100000), integer(v[1], at + "/1", 1, 100000)};
    if (std::int64_t(s.plane_resolution.x) * s.plane_resolution.y > 100'000'000) throw ConfigError(at, "more than 100 million seeds is absurd");
  });
  optional_key(j, "file", path, [&](const json& v, const std::string& at) { s.file = text(v, at); });
  return s;
}

TraceParams parse_tracing(const json& j, const std::string& path) {
  object_at(j, path, "{\"integrator\", \"step\", ...}");
  allow_keys(j, path, {"integrator", "direction", "step", "step_unit", "tolerance", "min_step", "max_step", "max_steps", "max_length", "min_speed",
                       "frame", "frame_offset"});
  TraceParams t;
  auto positive = [&](const char* key, float& into) {
    optional_key(j, key, path, [&](const json& v, const std::string& at) {
      into = number(v, at);
      if (!(into > 0.f)) throw ConfigError(at, "must be positive");
    });
  };
  optional_key(j, "integrator", path, [&](const json& v, const std::string& at) { t.integrator = enum_at(v, at, kIntegratorNames); });
  optional_key(j, "direction", path, [&](const json& v, const std::string& at) { t.direction = enum_at(v, at, kDirectionNames); });
  optional_key(j, "step_unit", path, [&](const json& v, const std::string& at) { t.step_unit = enum_at(v, at, kStepUnitNames); });
  optional_key(j, "frame", path, [&](const json& v, const std::string& at) { t.frame = enum_at(v, at, kFrameModeNames); });
  positive("step", t.step);
  positive("tolerance", t.tolerance);
  positive("min_step", t.min_step);
  positive("max_step", t.max_step);
  positive("max_length", t.max_length);
  positive("frame_offset", t.frame_offset);
  optional_key(j, "max_steps", path, [&](const json& v, const std::string& at) { t.max_steps = integer(v, at, 1, 100'000'000); });
  optional_key(j, "min_speed", path, [&](const json& v, const std::string& at) {
    t.min_speed = number(v, at);
    if (!(t.min_speed >= 0.f)) throw ConfigError(at, "must not be negative");
  });
  return t;
}

json seeding_json(const SeedingSpec& s) {
  json j{{"placement", name_of(kSeedPlacementNames, s.placement)}, {"count", s.count}, {"random_seed", s.random_seed},
         {"plane_resolution", {s.plane_resolution.x, s.plane_resolution.y}}, {"file", s.file}};
  if (s.box) j["box"] = floats_json(*s.box);
  if (s.rake) j["rake"] = floats_json(*s.rake);
  if (s.plane) j["plane"] = floats_json(*s.plane);
  return j;
}

json tracing_json(const TraceParams& t) {
  return json{{"integrator", name_of(kIntegratorNames, t.integrator)}, {"direction", name_of(kDirectionNames, t.direction)},
              {"step", float_json(t.step)}, {"step_unit", name_of(kStepUnitNames, t.step_unit)}, {"tolerance", float_json(t.tolerance)},
              {"min_step", float_json(t.min_step)}, {"max_step", float_json(t.max_step)}, {"max_steps", t.max_steps},
              {"max_length", float_json(t.max_length)}, {"min_speed", float_json(t.min_speed)}, {"frame", name_of(kFrameModeNames, t.frame)},
              {"frame_offset", float_json(t.frame_offset)}};
}

// --- extrusion ----------------------------------------------------------------------------

LongitudinalKernel parse_kernel(const json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "a kernel is {\"shape\": ...} or {\"table\": [...]}");
  allow_keys(j, path, {"shape", "ramps", "table", "floor"});
  LongitudinalKernel k;
  if (j.contains("table")) {
    if (!j["table"].is_array()) throw ConfigError(path + "/table", "must be a list of numbers");
    k.shape = KernelShape::Table;
    for (std::size_t i = 0; i < j["table"].size(); ++i) k.table.push_back(number(j["table"][i], path + "/table/" + std::to_string(i)));
  } else if (j.contains("shape")) {
    k.shape = enum_at(j["shape"], path + "/shape", kKernelShapeNames);
    if (k.shape == KernelShape::Table) throw ConfigError(path + "/shape", "a table kernel is given by its \"table\"");
  }
  optional_key(j, "ramps", path, [&](const json& v, const std::string& at) { k.ramps = integer(v, at, 1, 1 << 20); });
  optional_key(j, "floor", path, [&](const json& v, const std::string& at) { k.floor = number(v, at); });
  try {
    validate(k);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path, e.what());
  }
  return k;
}

json kernel_json(const LongitudinalKernel& k) {
  json j{{"floor", float_json(k.floor)}};
  if (k.shape == KernelShape::Table) j["table"] = floats_json(k.table);
  else j["shape"] = name_of(kKernelShapeNames, k.shape), j["ramps"] = k.ramps;
  return j;
}

ExtrusionSpec parse_extrusion(const json& j, const std::string& path) {
  object_at(j, path, "{\"glyphs\", \"radius\", ...}");
  allow_keys(j, path, {"glyphs", "glyph_attribute", "color_attribute", "radius", "radius_kernel", "kernel_attribute", "opacity_kernel",
                       "radius_attribute", "radius_scale", "frames", "ribbons"});
  ExtrusionSpec c;
  ExtrudeParams& p = c.params;
  optional_key(j, "glyphs", path, [&](const json& v, const std::string& at) { p.glyphs = parse_glyph_transfer_function(v, at); });
  optional_key(j, "glyph_attribute", path, [&](const json& v, const std::string& at) { p.glyph_attribute = text(v, at); });
  optional_key(j, "color_attribute", path, [&](const json& v, const std::string& at) { p.color_attribute = text(v, at); });
  optional_key(j, "radius", path, [&](const json& v, const std::string& at) {
    p.radius = number(v, at);
    if (!(p.radius > 0.f)) throw ConfigError(at, "must be positive");
  });
  optional_key(j, "radius_kernel", path, [&](const json& v, const std::string& at) { p.radius_kernel = parse_kernel(v, at); });
  optional_key(j, "kernel_attribute", path, [&](const json& v, const std::string& at) { p.kernel_attribute = text(v, at); });
  optional_key(j, "opacity_kernel", path, [&](const json& v, const std::string& at) { p.opacity_kernel = parse_kernel(v, at); });
  optional_key(j, "radius_attribute", path, [&](const json& v, const std::string& at) { p.radius_attribute = text(v, at); });
  optional_key(j, "radius_scale", path, [&](const json& v, const std::string& at) {
    if (!v.is_array() || v.size() != 2) throw ConfigError(at, "must be [min, max]");
    p.radius_min_scale = number(v[0], at + "/0");
    p.radius_max_scale = number(v[1], at + "/1");
  });
  optional_key(j, "frames", path, [&](const json& v, const std::string& at) { p.frames = enum_at(v, at, kFrameSourceNames); });
  optional_key(j, "ribbons", path, [&](const json& v, const std::string& at) { c.ribbons = boolean(v, at); });
  return c;
}

json extrusion_json(const ExtrusionSpec& c) {
  const ExtrudeParams& p = c.params;
  return json{{"glyphs", to_json(p.glyphs)},
              {"glyph_attribute", p.glyph_attribute},
              {"color_attribute", p.color_attribute},
              {"radius", float_json(p.radius)},
              {"radius_kernel", kernel_json(p.radius_kernel)},
              {"kernel_attribute", p.kernel_attribute},
              {"opacity_kernel", kernel_json(p.opacity_kernel)},
              {"radius_attribute", p.radius_attribute},
              {"radius_scale", {float_json(p.radius_min_scale), float_json(p.radius_max_scale)}},
              {"frames", name_of(kFrameSourceNames, p.frames)},
              {"ribbons", c.ribbons}};
}

// --- render -------------------------------------------------------------------------------

void parse_lights(const json& j, const std::string& path, Lighting& lighting) {
  optional_key(j, "headlight", path, [&](const json& v, const std::string& at) { lighting.headlight = boolean(v, at); });
  if (!j.contains("lights")) return;
  const json& list = j["lights"];
  if (!list.is_array()) throw ConfigError(path + "/lights", "must be a list of point lights");
  if (list.size() > std::size_t(kMaxPointLights)) throw ConfigError(path + "/lights", "at most " + std::to_string(kMaxPointLights) + " lights");
  lighting.lights.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = path + "/lights/" + std::to_string(i);
    const json& l = list[i];
    if (!l.is_object()) throw ConfigError(at, "must be an object with \"position\"");
    allow_keys(l, at, {"position", "color", "intensity"});
    if (!l.contains("position")) throw ConfigError(at + "/position", "missing");
    PointLight light;
    const std::array<float, 3> p = finite_numbers<3>(l["position"], at + "/position");
    light.position = {p[0], p[1], p[2]};
    optional_key(l, "color", at, [&](const json& v, const std::string& a) { light.color = rgb_of(v, a); });
    optional_key(l, "intensity", at, [&](const json& v, const std::string& a) {
      light.intensity = number(v, a);
      if (!(light.intensity >= 0.f)) throw ConfigError(a, "must not be negative");
    });
    lighting.lights.push_back(light);
  }
}

void parse_lines(const json& j, const std::string& path, RenderSpec& r) {
  object_at(j, path, "{\"width\", \"halo\", ...}");
  allow_keys(j, path, {"width", "world_width", "halo", "halo_ratio", "halo_color", "halo_depth", "shading", "color_attribute", "opacity_attribute",
                       "pulse_per_segment"});
  LineDrawing d;
  LineStyle& y = d.style;
  optional_key(j, "world_width", path, [&](const json& v, const std::string& at) { y.world_width = boolean(v, at); });
  optional_key(j, "width", path, [&](const json& v, const std::string& at) { y.width = number_in(v, at, 1e-6f, y.world_width ? 1e6f : 256.f); });
  optional_key(j, "halo", path, [&](const json& v, const std::string& at) { y.halo = enum_at(v, at, kHaloModeNames); });
  optional_key(j, "halo_ratio", path, [&](const json& v, const std::string& at) { y.halo_ratio = number_in(v, at, 1.f, 16.f); });
  optional_key(j, "halo_color", path, [&](const json& v, const std::string& at) { y.halo_color = rgb_of(v, at); });
  optional_key(j, "halo_depth", path, [&](const json& v, const std::string& at) { y.halo_depth = number_in(v, at, 0.f, 1.f); });
  optional_key(j, "shading", path, [&](const json& k, const std::string& at) {
    object_at(k, at, "{\"ambient\", \"diffuse\", ...}");
    allow_keys(k, at, {"ambient", "diffuse", "diffuse_exponent", "specular", "shininess", "texture_size"});
    LineShading& c = y.shading;
    optional_key(k, "ambient", at, [&](const json& v, const std::string& a) { c.ambient = number_in(v, a, 0.f, 1.f); });
    optional_key(k, "diffuse", at, [&](const json& v, const std::string& a) { c.diffuse = number_in(v, a, 0.f, 4.f); });
    optional_key(k, "diffuse_exponent", at, [&](const json& v, const std::string& a) { c.diffuse_exponent = number_in(v, a, 0.f, 64.f); });
    optional_key(k, "specular", at, [&](const json& v, const std::string& a) { c.specular = number_in(v, a, 0.f, 4.f); });
    optional_key(k, "shininess", at, [&](const json& v, const std::string& a) { c.shininess = number_in(v, a, 1.f, 1024.f); });
    optional_key(k, "texture_size", at, [&](const json& v, const std::string& a) { c.texture_size = integer(v, a, 2, 4096); });
  });
  optional_key(j, "color_attribute", path, [&](const json& v, const std::string& at) { d.color_attribute = text(v, at); });
  optional_key(j, "opacity_attribute", path, [&](const json& v, const std::string& at) { d.opacity_attribute = text(v, at); });
  optional_key(j, "pulse_per_segment", path, [&](const json& v, const std::string& at) { r.pulse_per_segment = boolean(v, at); });
  r.lines = d;
}

void parse_ao(const json& a, const std::string& at, RenderSpec& r) {
  object_at(a, at, "{\"voxels\", \"distance\", \"subdivisions\", \"strength\"}");
  allow_keys(a, at, {"voxels", "distance", "subdivisions", "coarsen", "strength", "opacity"});
  LineAoParams p;
  optional_key(a, "voxels", at, [&](const json& v, const std::string& k) { p.voxels = integer(v, k, 2, 1024); });
  optional_key(a, "distance", at, [&](const json& v, const std::string& k) { p.max_distance = number_in(v, k, 1.f, 128.f); });
  optional_key(a, "subdivisions", at, [&](const json& v, const std::string& k) { p.subdivisions = integer(v, k, 0, 5); });
  optional_key(a, "coarsen", at, [&](const json& v, const std::string& k) { p.coarsen = integer(v, k, 1, 16); });
  optional_key(a, "strength", at, [&](const json& v, const std::string& k) { r.material.ao_strength = number_in(v, k, 0.f, 1.f); });
  optional_key(a, "opacity", at, [&](const json& v, const std::string& k) {  // density peeling: opacity over the occlusion
    r.material.ao_opacity_map = unit_numbers(v, k, 2, 4096, "a list of at least 2 opacities over occlusion 0..1");
  });
  r.ao = p;
}

void parse_pulse(const json& q, const std::string& at, RenderSpec& r) {
  object_at(q, at, "{\"mode\", \"length\", \"spacing\", \"modulate\"}");
  allow_keys(q, at, {"mode", "length", "spacing", "modulate"});
  Pulse p;
  optional_key(q, "mode", at, [&](const json& v, const std::string& k) { p.mode = enum_at(v, k, kPulseModeNames); });
  optional_key(q, "length", at, [&](const json& v, const std::string& k) {
    p.length = number(v, k);
    if (!(p.length > 0.f)) throw ConfigError(k, "must be positive");
  });
  optional_key(q, "spacing", at, [&](const json& v, const std::string& k) {
    p.spacing = number(v, k);
    if (!(p.spacing >= 0.f)) throw ConfigError(k, "must not be negative");
  });
  optional_key(q, "modulate", at, [&](const json& v, const std::string& k) {
    const std::string m = text(v, k);
    if (m != "opacity" && m != "width") throw ConfigError(k, "must be \"opacity\" or \"width\"");
    r.pulse_width = m == "width";
  });
  r.pulse = p;
}

RenderSpec parse_render(const json& j, const std::string& path) {
  object_at(j, path, "{\"transparency\", \"colormap\", ...}");
  allow_keys(j, path, {"transparency", "moments", "trigonometric", "sigma", "alpha", "colormap", "colormap_points", "colormap_space", "color", "roughness", "background", "outlines",
                       "guard_band", "opacity", "focus", "headlight", "lights", "ao", "pulse", "depth_cutoff", "depth_opacity", "color_by_depth", "lines",
                       "range", "opacity_range", "legend"});
  RenderSpec r;
  Material& m = r.material;
  optional_key(j, "transparency", path, [&](const json& v, const std::string& at) { r.transparency = enum_at(v, at, kTransparencyNames); });
  optional_key(j, "moments", path, [&](const json& v, const std::string& at) {
    const float n = number(v, at);
    if (n != 4.f && n != 6.f && n != 8.f) throw ConfigError(at, "must be 4, 6 or 8");
    r.moments = int(n);
  });
  optional_key(j, "trigonometric", path, [&](const json& v, const std::string& at) { r.trigonometric = boolean(v, at); });
  optional_key(j, "sigma", path, [&](const json& v, const std::string& at) {
    m.sigma = number(v, at);
    if (!(m.sigma >= 0.f)) throw ConfigError(at, "must not be negative");
  });
  optional_key(j, "alpha", path, [&](const json& v, const std::string& at) { m.alpha = number_in(v, at, 0.f, 1.f); });
  optional_key(j, "colormap", path, [&](const json& v, const std::string& at) { m.colormap = text(v, at); });
  optional_key(j, "colormap_points", path, [&](const json& v, const std::string& at) {
    if (!v.is_array() || v.size() > 4 * 4096) throw ConfigError(at, "must be a list of x, r, g, b numbers (at most 4096 points)");
    m.colormap_points.clear();
    for (std::size_t i = 0; i < v.size(); ++i) m.colormap_points.push_back(number(v[i], at + "/" + std::to_string(i)));
    if (const std::string why = colormap_points_error(m.colormap_points); !why.empty()) throw ConfigError(at, why);
  });
  optional_key(j, "colormap_space", path, [&](const json& v, const std::string& at) { m.colormap_space = enum_at(v, at, kColormapSpaceNames); });
  optional_key(j, "color", path, [&](const json& v, const std::string& at) { m.color = rgb_of(v, at); });
  optional_key(j, "roughness", path, [&](const json& v, const std::string& at) {
    m.roughness = number(v, at);
    if (!(m.roughness > 0.f && m.roughness <= 1.f)) throw ConfigError(at, "must be in (0, 1]");
  });
  optional_key(j, "background", path, [&](const json& v, const std::string& at) {
    const std::array<float, 4> b = finite_numbers<4>(v, at);
    r.background = {b[0], b[1], b[2], b[3]};
  });
  optional_key(j, "outlines", path, [&](const json& v, const std::string& at) { r.outlines = boolean(v, at); });
  optional_key(j, "guard_band", path, [&](const json& v, const std::string& at) { r.guard_band = integer(v, at, 0, 256); });
  optional_key(j, "opacity", path, [&](const json& v, const std::string& at) {
    m.opacity_map = unit_numbers(v, at, 2, 4096, "a list of at least 2 opacities over [0, 1]");
  });
  optional_key(j, "focus", path, [&](const json& v, const std::string& at) { r.focus = text(v, at); });
  parse_lights(j, path, r.lighting);
  optional_key(j, "ao", path, [&](const json& v, const std::string& at) { parse_ao(v, at, r); });
  optional_key(j, "pulse", path, [&](const json& v, const std::string& at) { parse_pulse(v, at, r); });
  optional_key(j, "depth_cutoff", path, [&](const json& v, const std::string& at) {
    r.depth_cutoff = number(v, at);
    if (!(r.depth_cutoff >= 0.f)) throw ConfigError(at, "must not be negative");
  });
  optional_key(j, "depth_opacity", path, [&](const json& v, const std::string& at) {
    r.depth_opacity = unit_numbers(v, at, 2, 4, "a list of 2 to 4 opacities, near to far");
  });
  optional_key(j, "color_by_depth", path, [&](const json& v, const std::string& at) { r.color_by_depth = boolean(v, at); });
  optional_key(j, "lines", path, [&](const json& v, const std::string& at) { parse_lines(v, at, r); });
  for (auto [key, range] : {std::pair{"range", &r.range}, std::pair{"opacity_range", &r.opacity_range}}) {
    optional_key(j, key, path, [&, range = range](const json& v, const std::string& at) {
      const std::array<float, 2> lh = finite_numbers<2>(v, at);
      if (!(lh[0] < lh[1])) throw ConfigError(at, "must be [lo, hi] with lo < hi");
      *range = glm::vec2(lh[0], lh[1]);
    });
  }
  optional_key(j, "legend", path, [&](const json& v, const std::string& at) { r.legend = boolean(v, at); });
  return r;
}

json render_json(const RenderSpec& r) {
  const Material& m = r.material;
  json j{{"transparency", name_of(kTransparencyNames, r.transparency)},
         {"moments", r.moments},
         {"trigonometric", r.trigonometric},
         {"sigma", float_json(m.sigma)},
         {"alpha", float_json(m.alpha)},
         {"colormap", m.colormap},
         {"colormap_space", name_of(kColormapSpaceNames, m.colormap_space)},
         {"roughness", float_json(m.roughness)},
         {"background", floats_json(std::array<float, 4>{r.background.r, r.background.g, r.background.b, r.background.a})},
         {"outlines", r.outlines},
         {"focus", r.focus},
         {"headlight", r.lighting.headlight},
         {"lights", json::array()},
         {"depth_cutoff", float_json(r.depth_cutoff)},
         {"color_by_depth", r.color_by_depth},
         {"legend", r.legend}};
  if (m.color) j["color"] = vec3_json(*m.color);
  if (r.range) j["range"] = floats_json(std::array<float, 2>{r.range->x, r.range->y});
  if (r.opacity_range) j["opacity_range"] = floats_json(std::array<float, 2>{r.opacity_range->x, r.opacity_range->y});
  if (!m.colormap_points.empty()) j["colormap_points"] = floats_json(m.colormap_points);
  if (r.guard_band >= 0) j["guard_band"] = r.guard_band;
  if (!m.opacity_map.empty()) j["opacity"] = floats_json(m.opacity_map);
  for (const PointLight& l : r.lighting.lights)
    j["lights"].push_back({{"position", vec3_json(l.position)}, {"color", vec3_json(l.color)}, {"intensity", float_json(l.intensity)}});
  if (r.ao) {
    const LineAoParams& p = *r.ao;
    j["ao"] = {{"voxels", p.voxels}, {"distance", float_json(p.max_distance)}, {"subdivisions", p.subdivisions}, {"coarsen", p.coarsen},
               {"strength", float_json(m.ao_strength)}};
    if (!m.ao_opacity_map.empty()) j["ao"]["opacity"] = floats_json(m.ao_opacity_map);
  }
  if (r.pulse) {
    j["pulse"] = {{"mode", name_of(kPulseModeNames, r.pulse->mode)}, {"length", float_json(r.pulse->length)},
                  {"spacing", float_json(r.pulse->spacing)}, {"modulate", r.pulse_width ? "width" : "opacity"}};
  }
  if (!r.depth_opacity.empty()) j["depth_opacity"] = floats_json(r.depth_opacity);
  if (r.lines) {
    const LineStyle& y = r.lines->style;
    const LineShading& c = y.shading;
    j["lines"] = {{"width", float_json(y.width)},
                  {"world_width", y.world_width},
                  {"halo", name_of(kHaloModeNames, y.halo)},
                  {"halo_ratio", float_json(y.halo_ratio)},
                  {"halo_color", vec3_json(y.halo_color)},
                  {"halo_depth", float_json(y.halo_depth)},
                  {"shading",
                   {{"ambient", float_json(c.ambient)},
                    {"diffuse", float_json(c.diffuse)},
                    {"diffuse_exponent", float_json(c.diffuse_exponent)},
                    {"specular", float_json(c.specular)},
                    {"shininess", float_json(c.shininess)},
                    {"texture_size", c.texture_size}}},
                  {"color_attribute", r.lines->color_attribute},
                  {"opacity_attribute", r.lines->opacity_attribute},
                  {"pulse_per_segment", r.pulse_per_segment}};
  }
  return j;
}

}  // namespace

SceneSpec scene_spec_from_json(const json& j) {
  if (!j.is_object()) throw ConfigError("/", "a scene is a JSON object with \"data\", \"seeding\", \"tracing\", \"filters\", \"extrusion\" and \"render\"");
  allow_keys(j, "", {"comment", "data", "seeding", "tracing", "filters", "extrusion", "render", "implicit"});
  SceneSpec s;
  optional_key(j, "comment", "", [&](const json& v, const std::string& at) { s.comment = text(v, at); });
  optional_key(j, "data", "", [&](const json& v, const std::string& at) { s.data = parse_data(v, at); });
  optional_key(j, "seeding", "", [&](const json& v, const std::string& at) { s.seeding = parse_seeding(v, at); });
  optional_key(j, "tracing", "", [&](const json& v, const std::string& at) { s.tracing = parse_tracing(v, at); });
  optional_key(j, "filters", "", [&](const json& v, const std::string& at) {
    if (!v.is_array()) throw ConfigError(at, "must be a list of line filters such as \"length>=0.2\"");
    for (std::size_t i = 0; i < v.size(); ++i) s.filters.push_back(text(v[i], at + "/" + std::to_string(i)));
  });
  optional_key(j, "extrusion", "", [&](const json& v, const std::string& at) { s.extrusion = parse_extrusion(v, at); });
  optional_key(j, "render", "", [&](const json& v, const std::string& at) { s.render = parse_render(v, at); });
  optional_key(j, "implicit", "", [&](const json& v, const std::string& at) {
    if (!v.is_null()) s.implicit = parse_implicit(v, at);
  });
  validate(s);
  return s;
}

SceneSpec patched_spec(const SceneSpec& spec, const json& patch) {
  if (!patch.is_object()) throw ConfigError("/", "an edit is a JSON object: a merge patch on the scene, e.g. {\"render\": {\"colormap\": \"magma\"}}");
  json j = to_json(spec);
  j.merge_patch(patch);
  return scene_spec_from_json(j);
}

json to_json(const SceneSpec& s) {
  const DataSpec& d = s.data;
  json filters = json::array();
  for (const std::string& f : s.filters) filters.push_back(f);
  json j{{"data",
               {{"field", d.field}, {"dims", {d.dims.x, d.dims.y, d.dims.z}}, {"time", float_json(d.time)}, {"array", d.array},
                {"nan_as_zero", d.nan_as_zero}, {"lines", d.lines}}},
              {"seeding", seeding_json(s.seeding)},
              {"tracing", tracing_json(s.tracing)},
              {"filters", filters},
              {"extrusion", extrusion_json(s.extrusion)},
              {"render", render_json(s.render)}};
  if (!s.comment.empty()) j["comment"] = s.comment;
  if (s.implicit) j["implicit"] = implicit_json(*s.implicit);
  return j;
}

void validate(const SceneSpec& s) {
  const SeedingSpec& g = s.seeding;
  if (s.data.lines.empty()) {
    if (g.placement == SeedPlacement::LineRake && !g.rake) throw ConfigError("/seeding/rake", "line seeding needs a rake [x0, y0, z0, x1, y1, z1]");
    if (g.placement == SeedPlacement::PlaneRake && !g.plane) throw ConfigError("/seeding/plane", "plane seeding needs a plane [origin, u, v]");
    if (g.placement == SeedPlacement::File && g.file.empty()) throw ConfigError("/seeding/file", "file seeding needs a seed file");
    // No lines is allowed next to an implicit flow: its surfaces alone.
    if ((g.placement == SeedPlacement::Random || g.placement == SeedPlacement::LineRake) && g.count == 0 && !s.implicit) {
      throw ConfigError("/seeding/count", "must be at least 1 (0 only beside an implicit flow)");
    }
  }
  for (std::size_t i = 0; i < s.filters.size(); ++i) {
    try {
      parse_line_filter(s.filters[i]);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("/filters/" + std::to_string(i), e.what());
    }
  }
  const RenderSpec& r = s.render;
  if (!r.focus.empty()) {
    try {
      parse_line_filter(r.focus);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("/render/focus", e.what());
    }
  }
  try {  // with points of its own, the name is the map's label
    if (r.material.colormap_points.empty()) colormap_table(r.material.colormap, 2);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("/render/colormap", e.what());
  }
  try {
    validate(s.extrusion.params.glyphs);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("/extrusion/glyphs", e.what());
  }
  for (const auto& [kernel, at] : {std::pair{&s.extrusion.params.radius_kernel, "/extrusion/radius_kernel"},
                                   std::pair{&s.extrusion.params.opacity_kernel, "/extrusion/opacity_kernel"}}) {
    try {
      validate(*kernel);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at, e.what());
    }
  }
}

RenderStyle render_style(const RenderSpec& r) {
  RenderStyle y;
  // An opaque scene draws no transparent surface; MBOIT is then what a transparent edit starts from.
  y.transparency = r.transparency == RenderStyle::Transparency::Opaque ? RenderStyle::Transparency::Mboit : r.transparency;
  y.moments = r.moments;
  y.trigonometric_moments = r.trigonometric;
  y.background = r.background;
  y.outlines = r.outlines;
  y.guard_band = r.guard_band >= 0 ? r.guard_band : (r.outlines ? int(std::ceil(y.outline_width)) : 0);
  y.pulse_enabled = r.pulse.has_value();
  if (r.pulse) y.pulse = *r.pulse;
  y.pulse_width = r.pulse_width;
  y.pulse_per_segment = r.pulse_per_segment;
  y.color_by_depth = r.color_by_depth;
  y.legend = r.legend;
  y.depth_cutoff = r.depth_cutoff;
  y.depth_opacity_enabled = !r.depth_opacity.empty();
  if (const std::vector<float>& o = r.depth_opacity; !o.empty()) {  // resampled to the 4 the shader takes
    for (int k = 0; k < 4; ++k) {
      const float x = float(k) / 3.f * float(o.size() - 1);
      const std::size_t i = std::min(std::size_t(x), o.size() - 2);
      y.depth_opacity[std::size_t(k)] = o[i] + (o[i + 1] - o[i]) * (x - float(i));
    }
  }
  return y;
}

Material surface_material(const RenderSpec& r) {
  Material m = r.material;
  m.transparent = r.transparency != RenderStyle::Transparency::Opaque;
  return m;
}

}  // namespace fc
