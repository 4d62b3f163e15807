#include "config/implicit_spec.h"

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

}  // namespace

ImplicitParams parse_implicit(const json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "must be an object: grid, surfaces, max_time, ...");
  allow_keys(j, path, {"grid", "surfaces", "max_time", "max_steps", "step", "min_step", "max_step", "tolerance", "min_speed", "max_speed"});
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
         {"max_speed", p.max_speed}};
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
