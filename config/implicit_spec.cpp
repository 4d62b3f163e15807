#include "config/implicit_spec.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "config/json_fields.h"
#include "config/scene_spec.h"  // float_json

namespace fc {

using nlohmann::json;
using namespace json_fields;

namespace {

float positive(const json& j, const std::string& path) {
  const float x = number(j, path);
  if (!(x > 0.f)) throw ConfigError(path, "must be positive");
  return x;
}

glm::vec3 nonzero(const json& j, const std::string& path) {
  const glm::vec3 v = vec3_of(j, path);
  if (v == glm::vec3(0.f)) throw ConfigError(path, "must not be zero");
  return v;
}

const json& member(const json& j, const char* key, const std::string& path) {
  if (!j.contains(key)) throw ConfigError(path + "/" + key, "missing");
  return j[key];
}

TerminationSurface parse_surface(const json& j, const std::string& at) {
  if (!j.is_object()) throw ConfigError(at, "a termination surface is an object with an id and one of face, rectangle, disc, sphere, cylinder");
  allow_keys(j, at, {"id", "face", "rectangle", "disc", "sphere", "cylinder"});
  TerminationSurface s;
  s.id = std::uint8_t(integer(member(j, "id", at), at + "/id", 0, 254));
  int kinds = 0;
  if (j.contains("face")) {
    ++kinds;
    const std::string name = text(j["face"], at + "/face");
    bool known = false;
    for (std::uint8_t f = 0; f < 6; ++f)
      if (name == kBoxFaceNames[f]) s.face = f, known = true;
    if (!known) throw ConfigError(at + "/face", "'" + name + "' is not a face: x-, x+, y-, y+, z- or z+");
  }
  // A kind's object, checked for its keys: null when the surface is not of this kind.
  auto part = [&](const char* kind, std::initializer_list<const char*> keys, const char* list, SurfaceKind k) -> const json* {
    if (!j.contains(kind)) return nullptr;
    ++kinds;
    const std::string p = at + "/" + kind;
    if (!j[kind].is_object()) throw ConfigError(p, std::string("must be an object: ") + list);
    allow_keys(j[kind], p, keys);
    s.kind = k;
    return &j[kind];
  };
  if (const json* r = part("rectangle", {"origin", "u", "v"}, "origin, u, v", SurfaceKind::Rectangle)) {
    const std::string p = at + "/rectangle";
    s.origin = vec3_of(member(*r, "origin", p), p + "/origin");
    s.edge_u = nonzero(member(*r, "u", p), p + "/u");
    s.edge_v = nonzero(member(*r, "v", p), p + "/v");
    if (glm::length(glm::cross(s.edge_u, s.edge_v)) <= 1e-6f * glm::length(s.edge_u) * glm::length(s.edge_v))
      throw ConfigError(p + "/v", "is parallel to u: the rectangle has no area");
  }
  if (const json* d = part("disc", {"centre", "normal", "radius"}, "centre, normal, radius", SurfaceKind::Disc)) {
    const std::string p = at + "/disc";
    s.centre = vec3_of(member(*d, "centre", p), p + "/centre");
    s.normal = nonzero(member(*d, "normal", p), p + "/normal");
    s.radius = positive(member(*d, "radius", p), p + "/radius");
  }
  if (const json* d = part("sphere", {"centre", "radius"}, "centre, radius", SurfaceKind::Sphere)) {
    const std::string p = at + "/sphere";
    s.centre = vec3_of(member(*d, "centre", p), p + "/centre");
    s.radius = positive(member(*d, "radius", p), p + "/radius");
  }
  if (const json* d = part("cylinder", {"base", "axis", "radius"}, "base, axis, radius", SurfaceKind::Cylinder)) {
    const std::string p = at + "/cylinder";
    s.centre = vec3_of(member(*d, "base", p), p + "/base");
    s.axis = nonzero(member(*d, "axis", p), p + "/axis");
    s.radius = positive(member(*d, "radius", p), p + "/radius");
  }
  if (kinds != 1) throw ConfigError(at, "needs exactly one of face, rectangle, disc, sphere, cylinder");
  return s;
}

json vec(glm::vec3 v) { return json::array({float_json(v.x), float_json(v.y), float_json(v.z)}); }

json rgba(glm::vec4 c) { return json::array({float_json(c.r), float_json(c.g), float_json(c.b), float_json(c.a)}); }

glm::vec4 colour_of(const json& j, const std::string& path) {
  if (!j.is_array() || (j.size() != 3 && j.size() != 4)) throw ConfigError(path, "must be [r, g, b] or [r, g, b, opacity], each 0..1");
  glm::vec4 c{1.f};
  for (std::size_t i = 0; i < j.size(); ++i) c[int(i)] = number_in(j[i], path + "/" + std::to_string(i), 0.f, 1.f);
  return c;
}

BrushStroke parse_stroke(const json& j, const std::string& at, std::uint8_t surface) {
  if (!j.is_object()) throw ConfigError(at, "a stroke is an object: points, radius, color, mode, fade");
  allow_keys(j, at, {"points", "radius", "color", "mode", "fade"});
  BrushStroke s;
  s.surface = surface;
  const json& points = member(j, "points", at);
  if (!points.is_array() || points.empty()) throw ConfigError(at + "/points", "must be a list of [u, v] points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string p = at + "/points/" + std::to_string(i);
    if (!points[i].is_array() || points[i].size() != 2) throw ConfigError(p, "must be [u, v]");
    s.points.push_back({number(points[i][0], p + "/0"), number(points[i][1], p + "/1")});
  }
  if (j.contains("radius")) s.radius = number_in(j["radius"], at + "/radius", 1e-4f, 1.f);
  if (j.contains("color")) s.colour = colour_of(j["color"], at + "/color");
  if (j.contains("mode")) {
    const std::string m = text(j["mode"], at + "/mode");
    bool known = false;
    for (int k = 0; k < 4; ++k)
      if (m == kPaintModeNames[k]) s.mode = PaintMode(k), known = true;
    if (!known) throw ConfigError(at + "/mode", "'" + m + "' is not a painting mode: clear, add, erase or fade");
  }
  if (j.contains("fade")) s.fade = number_in(j["fade"], at + "/fade", 0.f, 1.f);
  return s;
}

InflowSpec parse_inflow(const json& j, const std::string& at) {
  if (!j.is_object()) throw ConfigError(at, "an inflow texture is an object: surface, size, pattern, color, cells, strokes");
  allow_keys(j, at, {"surface", "size", "pattern", "image", "color", "cells", "strokes"});
  InflowSpec s;
  s.surface = std::uint8_t(integer(member(j, "surface", at), at + "/surface", 0, 254));
  if (j.contains("size")) {
    const json& z = j["size"];
    if (z.is_number()) s.width = s.height = integer(z, at + "/size", 1, 4096);
    else if (z.is_array() && z.size() == 2) s.width = integer(z[0], at + "/size/0", 1, 4096), s.height = integer(z[1], at + "/size/1", 1, 4096);
    else throw ConfigError(at + "/size", "must be N or [width, height]");
  }
  if (j.contains("pattern")) {
    s.pattern = text(j["pattern"], at + "/pattern");
    const std::vector<std::string>& names = inflow_pattern_names();
    if (std::find(names.begin(), names.end(), s.pattern) == names.end()) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      throw ConfigError(at + "/pattern", "'" + s.pattern + "' is not an inflow pattern (" + known + ")");
    }
  }
  if (j.contains("image")) {
    if (j.contains("pattern")) throw ConfigError(at + "/image", "an inflow texture has a pattern or an image, not both");
    s.image = text(j["image"], at + "/image");
    if (s.image.empty()) throw ConfigError(at + "/image", "must name a PNG or EXR file");
  }
  if (j.contains("color")) s.colour = colour_of(j["color"], at + "/color");
  if (j.contains("cells")) s.cells = integer(j["cells"], at + "/cells", 1, 1024);
  if (j.contains("strokes")) {
    const json& list = j["strokes"];
    if (!list.is_array()) throw ConfigError(at + "/strokes", "must be a list of strokes");
    for (std::size_t i = 0; i < list.size(); ++i) s.strokes.push_back(parse_stroke(list[i], at + "/strokes/" + std::to_string(i), s.surface));
  }
  return s;
}

std::vector<float> numbers_of(const json& j, const std::string& path) {
  if (!j.is_array()) throw ConfigError(path, "must be a list of numbers");
  std::vector<float> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], path + "/" + std::to_string(i)));
  return out;
}

std::string one_of(const json& j, const std::string& at, const std::vector<std::string>& names, const char* what) {
  const std::string s = text(j, at);
  if (std::find(names.begin(), names.end(), s) != names.end()) return s;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError(at, "'" + s + "' is not " + what + " (" + known + ")");
}

OpacityTableSpec parse_table(const json& j, const std::string& at) {
  if (!j.is_object()) throw ConfigError(at, "must be an object: table, period, cycles");
  allow_keys(j, at, {"table", "period", "cycles"});
  OpacityTableSpec t;
  if (j.contains("table")) {
    const json& v = j["table"];
    if (v.is_array()) {
      if (v.size() < 2 || v.size() > 4096) throw ConfigError(at + "/table", "must hold 2..4096 opacities");
      for (std::size_t i = 0; i < v.size(); ++i) t.values.push_back(number_in(v[i], at + "/table/" + std::to_string(i), 0.f, 1.f));
    } else {
      t.name = one_of(v, at + "/table", opacity_table_names(), "an opacity table");
    }
  }
  if (j.contains("period")) t.period = positive(j["period"], at + "/period");
  if (j.contains("cycles")) t.cycles = number_in(j["cycles"], at + "/cycles", -1000.f, 1000.f);
  return t;
}

json table_json(const OpacityTableSpec& t) {
  json values = json::array();
  for (float v : t.values) values.push_back(float_json(v));
  return {{"table", t.values.empty() ? json(t.name) : values}, {"period", float_json(t.period)}, {"cycles", float_json(t.cycles)}};
}

DetailSpec parse_detail(const json& j, const std::string& at) {
  if (!j.is_object()) throw ConfigError(at, "must be an object: pattern, size, cells, color, tiles, mode, animation");
  allow_keys(j, at, {"pattern", "size", "cells", "color", "tiles", "mode", "animation"});
  DetailSpec d;
  if (j.contains("pattern")) d.pattern = one_of(j["pattern"], at + "/pattern", detail_pattern_names(), "a detail pattern");
  if (j.contains("size")) d.size = integer(j["size"], at + "/size", 4, 2048);
  if (j.contains("cells")) d.cells = integer(j["cells"], at + "/cells", 1, d.size / 2);
  if (j.contains("color")) d.colour = colour_of(j["color"], at + "/color");
  if (j.contains("tiles")) {
    const json& t = j["tiles"];
    if (t.is_number()) d.tiles = glm::vec2(number_in(t, at + "/tiles", 1e-3f, 1e4f));
    else if (t.is_array() && t.size() == 2) d.tiles = {number_in(t[0], at + "/tiles/0", 1e-3f, 1e4f), number_in(t[1], at + "/tiles/1", 1e-3f, 1e4f)};
    else throw ConfigError(at + "/tiles", "must be N or [along u, along v]");
  }
  if (j.contains("mode")) {
    const std::vector<std::string> modes{kDetailModeNames[0], kDetailModeNames[1]};
    d.mode = one_of(j["mode"], at + "/mode", modes, "a detail mode") == "over" ? DetailMode::Over : DetailMode::Replace;
  }
  if (j.contains("animation") && !j["animation"].is_null()) d.animation = parse_table(j["animation"], at + "/animation");
  return d;
}

IntervalSpec parse_interval(const json& j, const std::string& at, const ImplicitParams& p) {
  if (!j.is_object()) throw ConfigError(at, "must be an object: phi, range, iso, times");
  allow_keys(j, at, {"phi", "range", "iso", "times", "stripes"});
  IntervalSpec s;
  if (j.contains("phi")) {
    const std::string pa = at + "/phi";
    const json& f = j["phi"];
    if (!f.is_object()) throw ConfigError(pa, "must be an object: kind, surface, centre, radius, stripes, along");
    allow_keys(f, pa, {"kind", "surface", "centre", "radius", "stripes", "along"});
    ImplicitScalar& phi = s.phi;
    if (f.contains("kind")) {
      const std::string k = text(f["kind"], pa + "/kind");
      bool known = false;
      for (int i = 0; i < 6; ++i)
        if (k == kPhiKindNames[i]) phi.kind = PhiKind(i), known = true;
      if (!known) throw ConfigError(pa + "/kind", "'" + k + "' is not u, v, t, disc, stripes or texture");
    }
    if (f.contains("surface")) phi.surface = std::uint8_t(integer(f["surface"], pa + "/surface", 0, 254));
    if (phi.kind != PhiKind::Time && !std::any_of(p.surfaces.begin(), p.surfaces.end(), [&](const TerminationSurface& m) { return m.id == phi.surface; }))
      throw ConfigError(pa + "/surface", std::to_string(phi.surface) + " is not the id of a termination surface");
    if (phi.kind == PhiKind::Texture && !std::any_of(p.inflow.begin(), p.inflow.end(), [&](const InflowSpec& t) { return t.surface == phi.surface; }))
      throw ConfigError(pa + "/surface", "surface " + std::to_string(phi.surface) + " has no inflow texture to take the grey level of");
    if (f.contains("centre")) {
      const json& c = f["centre"];
      if (!c.is_array() || c.size() != 2) throw ConfigError(pa + "/centre", "must be [u, v]");
      phi.centre = {number(c[0], pa + "/centre/0"), number(c[1], pa + "/centre/1")};
    }
    if (f.contains("radius")) phi.radius = positive(f["radius"], pa + "/radius");
    if (f.contains("stripes")) phi.stripes = integer(f["stripes"], pa + "/stripes", 1, 1000);
    if (f.contains("along")) {
      const std::string a = text(f["along"], pa + "/along");
      if (a != "u" && a != "v") throw ConfigError(pa + "/along", "must be u or v");
      phi.along_v = a == "v";
    }
  }
  if (j.contains("range")) {
    const std::vector<float> r = numbers_of(j["range"], at + "/range");
    if (r.size() != 2 || !(r[0] < r[1])) throw ConfigError(at + "/range", "must be [lo, hi] with lo < hi");
    s.lo = r[0], s.hi = r[1];
  }
  if (j.contains("iso")) s.iso = numbers_of(j["iso"], at + "/iso");
  if (j.contains("stripes")) {
    const std::string sa = at + "/stripes";
    const json& st = j["stripes"];
    if (!st.is_object()) throw ConfigError(sa, "must be an object: streamlines, time, width");
    allow_keys(st, sa, {"streamlines", "time", "width"});
    if (st.contains("streamlines")) {
      s.stripes = integer(st["streamlines"], sa + "/streamlines", 0, 1024);
      if (s.stripes & (s.stripes - 1)) throw ConfigError(sa + "/streamlines", "must be a power of two (each coarser mip level has half as many)");
    }
    if (st.contains("time")) s.time_stripes = integer(st["time"], sa + "/time", 0, 1024);
    if (st.contains("width")) s.stripe_width = number_in(st["width"], sa + "/width", 0.01f, 0.9f);
  }
  if (j.contains("times")) {
    s.times = numbers_of(j["times"], at + "/times");
    for (std::size_t i = 0; i < s.times.size(); ++i)
      if (!(s.times[i] > 0.f)) throw ConfigError(at + "/times/" + std::to_string(i), "must be positive (an advection time)");
  }
  return s;
}

json interval_json(const IntervalSpec& s) {
  const ImplicitScalar& f = s.phi;
  json iso = json::array(), times = json::array();
  for (float x : s.iso) iso.push_back(float_json(x));
  for (float x : s.times) times.push_back(float_json(x));
  json j{{"phi",
          {{"kind", kPhiKindNames[int(f.kind)]},
           {"surface", f.surface},
           {"centre", {float_json(f.centre.x), float_json(f.centre.y)}},
           {"radius", float_json(f.radius)},
           {"stripes", f.stripes},
           {"along", f.along_v ? "v" : "u"}}},
         {"iso", iso},
         {"times", times},
         {"stripes", {{"streamlines", s.stripes}, {"time", s.time_stripes}, {"width", float_json(s.stripe_width)}}}};
  if (s.lo < s.hi) j["range"] = {float_json(s.lo), float_json(s.hi)};
  return j;
}

}  // namespace

ImplicitParams parse_implicit(const json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "must be an object: grid, surfaces, max_time, ...");
  allow_keys(j, path, {"grid", "surfaces", "max_time", "max_steps", "step", "min_step", "max_step", "tolerance", "min_speed", "max_speed", "mean", "inflow", "interval", "density", "animation", "age", "detail"});
  ImplicitParams p;
  if (j.contains("grid")) {
    const std::string at = path + "/grid";
    const json& g = j["grid"];
    if (!g.is_object()) throw ConfigError(at, "must be an object: dims, box");
    allow_keys(g, at, {"dims", "box"});
    if (g.contains("dims")) {
      const json& d = g["dims"];
      if (d.is_number()) {
        const int n = integer(d, at + "/dims", 2, 1024);
        p.dims = glm::ivec3(n);
      } else if (d.is_array() && d.size() == 3) {
        for (int a = 0; a < 3; ++a) p.dims[a] = integer(d[a], at + "/dims/" + std::to_string(a), 2, 1024);
      } else {
        throw ConfigError(at + "/dims", "must be N or [nx, ny, nz]");
      }
    }
    if (g.contains("box")) {
      const json& b = g["box"];
      if (!b.is_array() || b.size() != 6) throw ConfigError(at + "/box", "must be 6 numbers: lower and upper corner");
      std::array<float, 6> box{};
      for (int i = 0; i < 6; ++i) box[i] = number(b[i], at + "/box/" + std::to_string(i));
      for (int a = 0; a < 3; ++a)
        if (!(box[a] < box[a + 3])) throw ConfigError(at + "/box", "the lower corner must be below the upper one on every axis");
      if (p.dims == glm::ivec3(0)) throw ConfigError(at + "/box", "a grid box needs its dims");
      p.box = box;
    }
  }
  if (j.contains("surfaces")) {
    const json& list = j["surfaces"];
    const std::string at = path + "/surfaces";
    if (!list.is_array()) throw ConfigError(at, "must be a list of termination surfaces");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string si = at + "/" + std::to_string(i);
      if (list[i].is_object() && list[i].contains("box")) {
        allow_keys(list[i], si, {"box"});
        if (!boolean(list[i]["box"], si + "/box")) continue;
        for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
      } else {
        p.surfaces.push_back(parse_surface(list[i], si));
      }
      for (std::size_t a = 0; a + 1 < p.surfaces.size(); ++a)
        for (std::size_t b = a + 1; b < p.surfaces.size(); ++b)
          if (p.surfaces[a].id == p.surfaces[b].id)
            throw ConfigError(si + "/id", std::to_string(p.surfaces[b].id) + " is already another surface's id (ids are unique)");
    }
  }
  if (j.contains("max_time")) {
    p.max_time = number(j["max_time"], path + "/max_time");
    if (p.max_time < 0.f) throw ConfigError(path + "/max_time", "must not be negative (0: the default)");
  }
  if (j.contains("max_steps")) p.max_steps = integer(j["max_steps"], path + "/max_steps", 1, 1'000'000);
  if (j.contains("step")) p.step = positive(j["step"], path + "/step");
  if (j.contains("min_step")) p.min_step = positive(j["min_step"], path + "/min_step");
  if (j.contains("max_step")) p.max_step = positive(j["max_step"], path + "/max_step");
  if (p.min_step > p.max_step) throw ConfigError(path + "/min_step", "must not exceed max_step");
  if (j.contains("tolerance")) p.tolerance = positive(j["tolerance"], path + "/tolerance");
  if (j.contains("min_speed")) {
    p.min_speed = number(j["min_speed"], path + "/min_speed");
    if (p.min_speed < 0.f) throw ConfigError(path + "/min_speed", "must not be negative");
  }
  if (j.contains("max_speed")) p.max_speed = boolean(j["max_speed"], path + "/max_speed");
  if (j.contains("mean") && !j["mean"].is_null()) {
    const std::string at = path + "/mean";
    const char* names = "a scalar's name: velocity_magnitude, vorticity_magnitude, normalized_helicity or a point array of the field file";
    if (!j["mean"].is_string() || j["mean"].get<std::string>().empty()) throw ConfigError(at, std::string("must be ") + names);
    p.mean = j["mean"].get<std::string>();  // a file's array is looked for when the field is read
  }
  if (j.contains("density")) p.density = number_in(j["density"], path + "/density", 0.f, 1e6f);
  if (j.contains("inflow")) {
    const json& list = j["inflow"];
    const std::string at = path + "/inflow";
    if (!list.is_array()) throw ConfigError(at, "must be a list of inflow textures, one per surface");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string si = at + "/" + std::to_string(i);
      InflowSpec t = parse_inflow(list[i], si);
      const bool named = std::any_of(p.surfaces.begin(), p.surfaces.end(), [&](const TerminationSurface& m) { return m.id == t.surface; });
      if (!named) throw ConfigError(si + "/surface", std::to_string(t.surface) + " is not the id of a termination surface");
      for (const InflowSpec& other : p.inflow)
        if (other.surface == t.surface) throw ConfigError(si + "/surface", "surface " + std::to_string(t.surface) + " already has an inflow texture");
      p.inflow.push_back(std::move(t));
    }
  }
  if (j.contains("interval") && !j["interval"].is_null()) p.interval = parse_interval(j["interval"], path + "/interval", p);
  if (j.contains("animation") && !j["animation"].is_null()) p.animation = parse_table(j["animation"], path + "/animation");
  if (j.contains("age") && !j["age"].is_null()) {
    const json& a = j["age"];
    const std::string at = path + "/age";
    if (a.is_number()) p.age = glm::vec2(number_in(a, at, 0.f, 1e9f));
    else if (a.is_array() && a.size() == 2) p.age = glm::vec2(number_in(a[0], at + "/0", 0.f, 1e9f), number_in(a[1], at + "/1", 0.f, 1e9f));
    else throw ConfigError(at, "must be an advection time, or [from, to] swept over each animation period");
  }
  if (j.contains("detail") && !j["detail"].is_null()) p.detail = parse_detail(j["detail"], path + "/detail");
  return p;
}

json implicit_json(const ImplicitParams& p) {
  json surfaces = json::array();
  for (const TerminationSurface& s : p.surfaces) {
    json j{{"id", s.id}};
    switch (s.kind) {
      case SurfaceKind::Face: j["face"] = kBoxFaceNames[s.face]; break;
      case SurfaceKind::Rectangle: j["rectangle"] = {{"origin", vec(s.origin)}, {"u", vec(s.edge_u)}, {"v", vec(s.edge_v)}}; break;
      case SurfaceKind::Disc: j["disc"] = {{"centre", vec(s.centre)}, {"normal", vec(s.normal)}, {"radius", float_json(s.radius)}}; break;
      case SurfaceKind::Sphere: j["sphere"] = {{"centre", vec(s.centre)}, {"radius", float_json(s.radius)}}; break;
      case SurfaceKind::Cylinder: j["cylinder"] = {{"base", vec(s.centre)}, {"axis", vec(s.axis)}, {"radius", float_json(s.radius)}}; break;
    }
    surfaces.push_back(j);
  }
  json j{{"surfaces", surfaces},
         {"max_time", float_json(p.max_time)},
         {"max_steps", p.max_steps},
         {"step", float_json(p.step)},
         {"min_step", float_json(p.min_step)},
         {"max_step", float_json(p.max_step)},
         {"tolerance", float_json(p.tolerance)},
         {"min_speed", float_json(p.min_speed)},
         {"max_speed", p.max_speed},
         {"density", float_json(p.density)}};
  if (!p.mean.empty()) j["mean"] = p.mean;
  if (!p.inflow.empty()) {
    json list = json::array();
    for (const InflowSpec& t : p.inflow) {
      json strokes = json::array();
      for (const BrushStroke& s : t.strokes) {
        json points = json::array();
        for (const glm::vec2& q : s.points) points.push_back({float_json(q.x), float_json(q.y)});
        strokes.push_back({{"points", points}, {"radius", float_json(s.radius)}, {"color", rgba(s.colour)}, {"mode", kPaintModeNames[int(s.mode)]}, {"fade", float_json(s.fade)}});
      }
      json one{{"surface", t.surface}, {"size", {t.width, t.height}}, {"color", rgba(t.colour)}, {"cells", t.cells}, {"strokes", strokes}};
      if (t.image.empty()) one["pattern"] = t.pattern;
      else one["image"] = t.image;
      list.push_back(one);
    }
    j["inflow"] = list;
  }
  if (p.interval) j["interval"] = interval_json(*p.interval);
  if (p.animation) j["animation"] = table_json(*p.animation);
  if (p.age) j["age"] = {float_json(p.age->x), float_json(p.age->y)};
  if (p.detail) {
    const DetailSpec& d = *p.detail;
    j["detail"] = {{"pattern", d.pattern}, {"size", d.size}, {"cells", d.cells}, {"color", rgba(d.colour)}, {"tiles", {float_json(d.tiles.x), float_json(d.tiles.y)}},
                   {"mode", kDetailModeNames[int(d.mode)]}};
    if (d.animation) j["detail"]["animation"] = table_json(*d.animation);
  }
  if (p.dims != glm::ivec3(0)) {
    j["grid"] = {{"dims", {p.dims.x, p.dims.y, p.dims.z}}};
    if (p.box) {
      json b = json::array();
      for (float x : *p.box) b.push_back(float_json(x));
      j["grid"]["box"] = b;
    }
  }
  return j;
}

}  // namespace fc
