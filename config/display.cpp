#include "config/display.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "config/enum_names.h"
#include "config/json_fields.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;
using json_fields::boolean;
using json_fields::integer;
using json_fields::vec3_of;
using json_fields::number_in;

glm::vec3 Screen::right() const { return glm::normalize(bottom_right - bottom_left); }
glm::vec3 Screen::up() const { return glm::normalize(top_left - bottom_left); }
glm::vec3 Screen::normal() const { return glm::normalize(glm::cross(right(), up())); }
float Screen::width() const { return glm::length(bottom_right - bottom_left); }
float Screen::height() const { return glm::length(top_left - bottom_left); }

void validate_screen(const Screen& s, const std::string& path) {
  for (const glm::vec3* p : {&s.bottom_left, &s.bottom_right, &s.top_left})
    if (!std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->z)) throw ConfigError(path, "corners must be finite");
  const glm::vec3 r = s.bottom_right - s.bottom_left, u = s.top_left - s.bottom_left;
  if (!(glm::length(r) > 1e-6f)) throw ConfigError(path + "/bottom_right", "coincides with bottom_left: the screen has no width");
  if (!(glm::length(u) > 1e-6f)) throw ConfigError(path + "/top_left", "coincides with bottom_left: the screen has no height");
  const float cosine = glm::dot(r, u) / (glm::length(r) * glm::length(u));
  if (std::fabs(cosine) > 1e-3f) {
    throw ConfigError(path, "edges bottom_left->bottom_right and bottom_left->top_left are not orthogonal (angle " +
                                std::to_string(std::acos(std::fabs(cosine)) * 180.0 / 3.14159265358979) + " degrees off 90 by " +
                                std::to_string(90.0 - std::acos(std::fabs(cosine)) * 180.0 / 3.14159265358979) + ")");
  }
}

namespace {

glm::vec2 vec2_of(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw ConfigError(path, "expected 2 numbers");
  return {number(j[0], path + "/0"), number(j[1], path + "/1")};
}

glm::ivec2 size_of(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw ConfigError(path, "expected [width, height] in pixels");
  return {integer(j[0], path + "/0", 1, 16384), integer(j[1], path + "/1", 1, 16384)};
}

Screen parse_screen(const std::string& name, const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "a screen is {\"bottom_left\", \"bottom_right\", \"top_left\"}");
  allow_keys(j, path, {"bottom_left", "bottom_right", "top_left"});
  Screen s;
  s.name = name;
  for (const char* k : {"bottom_left", "bottom_right", "top_left"})
    if (!j.contains(k)) throw ConfigError(path + "/" + k, "missing");
  s.bottom_left = vec3_of(j["bottom_left"], path + "/bottom_left");
  s.bottom_right = vec3_of(j["bottom_right"], path + "/bottom_right");
  s.top_left = vec3_of(j["top_left"], path + "/top_left");
  validate_screen(s, path);
  return s;
}

WallLayout parse_wall(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "a wall is an object");
  allow_keys(j, path, {"rows", "columns", "tile_size", "bezel", "tile_resolution", "origin", "right", "up", "bezel_compensation", "exact_tiles", "nodes"});
  WallLayout w;
  if (j.contains("rows")) w.rows = integer(j["rows"], path + "/rows", 1, 64);
  if (j.contains("columns")) w.columns = integer(j["columns"], path + "/columns", 1, 64);
  if (j.contains("tile_size")) w.tile_size = vec2_of(j["tile_size"], path + "/tile_size");
  if (!(w.tile_size.x > 0.f && w.tile_size.y > 0.f)) throw ConfigError(path + "/tile_size", "must be positive");
  if (j.contains("bezel")) {
    const auto& b = j["bezel"];
    if (b.is_number()) {
      w.bezel = glm::vec4(number(b, path + "/bezel"));
    } else if (b.is_array() && b.size() == 4) {
      for (int k = 0; k < 4; ++k) w.bezel[k] = number(b[std::size_t(k)], path + "/bezel/" + std::to_string(k));
    } else {
      throw ConfigError(path + "/bezel", "a width in metres, or [left, right, bottom, top]");
    }
    for (int k = 0; k < 4; ++k)
      if (!(w.bezel[k] >= 0.f)) throw ConfigError(path + "/bezel", "must not be negative");
  }
  if (j.contains("tile_resolution")) w.tile_resolution = size_of(j["tile_resolution"], path + "/tile_resolution");
  if (j.contains("origin")) w.origin = vec3_of(j["origin"], path + "/origin");
  if (j.contains("right")) w.right_dir = vec3_of(j["right"], path + "/right");
  if (j.contains("up")) w.up_dir = vec3_of(j["up"], path + "/up");
  if (!(glm::length(w.right_dir) > 1e-6f)) throw ConfigError(path + "/right", "must not be zero");
  if (!(glm::length(w.up_dir) > 1e-6f)) throw ConfigError(path + "/up", "must not be zero");
  w.right_dir = glm::normalize(w.right_dir);
  w.up_dir = glm::normalize(w.up_dir);
  if (std::fabs(glm::dot(w.right_dir, w.up_dir)) > 1e-3f) throw ConfigError(path + "/up", "must be orthogonal to \"right\"");
  if (j.contains("bezel_compensation")) w.bezel_compensation = boolean(j["bezel_compensation"], path + "/bezel_compensation");
  if (j.contains("exact_tiles")) w.exact_tiles = boolean(j["exact_tiles"], path + "/exact_tiles");
  return w;
}

Eye parse_eye(const nlohmann::json& j, const std::string& path) {
  const std::string e = text(j, path);
  if (e == "mono") return Eye::Mono;
  if (e == "left") return Eye::Left;
  if (e == "right") return Eye::Right;
  throw ConfigError(path, "must be \"mono\", \"left\" or \"right\"");
}

Window parse_window(const nlohmann::json& j, const std::string& path, const std::vector<Screen>& screens) {
  if (!j.is_object()) throw ConfigError(path, "a window is an object");
  allow_keys(j, path, {"name", "node", "gpu", "position", "size", "fullscreen", "monitor", "channels"});
  Window w;
  if (j.contains("name")) w.name = text(j["name"], path + "/name");
  if (j.contains("node")) w.node = integer(j["node"], path + "/node", 0, 4095);
  if (j.contains("gpu")) w.gpu = integer(j["gpu"], path + "/gpu", -1, 63);
  if (j.contains("position")) {
    if (!j["position"].is_array() || j["position"].size() != 2) throw ConfigError(path + "/position", "expected [x, y] in pixels");
    w.position = {integer(j["position"][0], path + "/position/0", -65536, 65536), integer(j["position"][1], path + "/position/1", -65536, 65536)};
  }
  if (j.contains("size")) w.size = size_of(j["size"], path + "/size");
  if (j.contains("fullscreen")) w.fullscreen = boolean(j["fullscreen"], path + "/fullscreen");
  if (j.contains("monitor")) w.monitor = integer(j["monitor"], path + "/monitor", 0, 63);
  if (!j.contains("channels") || !j["channels"].is_array() || j["channels"].empty()) {
    throw ConfigError(path + "/channels", "a window needs a list of at least one channel");
  }
  for (std::size_t i = 0; i < j["channels"].size(); ++i) {
    const std::string at = path + "/channels/" + std::to_string(i);
    const auto& c = j["channels"][i];
    if (!c.is_object()) throw ConfigError(at, "a channel is {\"screen\", \"viewport\", \"eye\"}");
    allow_keys(c, at, {"screen", "viewport", "eye"});
    Channel ch;
    if (!c.contains("screen")) throw ConfigError(at + "/screen", "missing");
    const std::string name = text(c["screen"], at + "/screen");
    ch.screen = -1;
    for (std::size_t s = 0; s < screens.size(); ++s)
      if (screens[s].name == name) ch.screen = int(s);
    if (ch.screen < 0) {
      std::string known;
      for (const Screen& s : screens) known += (known.empty() ? "" : ", ") + s.name;
      throw ConfigError(at + "/screen", "no screen '" + name + "' (have: " + known + ")");
    }
    ch.viewport = glm::ivec4(0, 0, w.size.x, w.size.y);
    if (c.contains("viewport")) {
      const auto& v = c["viewport"];
      if (!v.is_array() || v.size() != 4) throw ConfigError(at + "/viewport", "expected [x, y, width, height] in pixels");
      for (int k = 0; k < 4; ++k) ch.viewport[k] = integer(v[std::size_t(k)], at + "/viewport/" + std::to_string(k), 0, 16384);
      if (ch.viewport[2] < 1 || ch.viewport[3] < 1 || ch.viewport.x + ch.viewport[2] > w.size.x || ch.viewport.y + ch.viewport[3] > w.size.y) {
        throw ConfigError(at + "/viewport", "must be non-empty and inside the " + std::to_string(w.size.x) + "x" + std::to_string(w.size.y) + " window");
      }
    }
    if (c.contains("eye")) ch.eye = parse_eye(c["eye"], at + "/eye");
    w.channels.push_back(ch);
  }
  return w;
}

}  // namespace

std::vector<Screen> wall_screens(const WallLayout& w) {
  std::vector<Screen> out;
  const glm::vec2 pitch = w.bezel_compensation ? w.tile_size + glm::vec2(w.bezel.x + w.bezel.y, w.bezel.z + w.bezel.w) : w.tile_size;
  const glm::vec2 inset = w.bezel_compensation ? glm::vec2(w.bezel.x, w.bezel.z) : glm::vec2(0.f);
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.columns; ++c) {
      Screen s;
      s.name = "tile_" + std::to_string(r) + "_" + std::to_string(c);
      s.bottom_left = w.origin + w.right_dir * (float(c) * pitch.x + inset.x) + w.up_dir * (float(r) * pitch.y + inset.y);
      s.bottom_right = s.bottom_left + w.right_dir * w.tile_size.x;
      s.top_left = s.bottom_left + w.up_dir * w.tile_size.y;
      out.push_back(s);
    }
  return out;
}

std::optional<WallPlane> wall_plane(const WallLayout& w) {
  const glm::vec2 per_metre = glm::vec2(w.tile_resolution) / w.tile_size;
  const glm::vec2 bezels = w.bezel_compensation ? glm::vec2(w.bezel.x + w.bezel.y, w.bezel.z + w.bezel.w) : glm::vec2(0.f);
  const glm::vec2 inset = w.bezel_compensation ? glm::vec2(w.bezel.x, w.bezel.z) : glm::vec2(0.f);
  auto whole_pixels = [&](glm::vec2 metres, glm::ivec2& out) {
    const glm::vec2 px = metres * per_metre;
    out = glm::ivec2(glm::round(px));
    return std::fabs(px.x - float(out.x)) < 1e-2f && std::fabs(px.y - float(out.y)) < 1e-2f;
  };
  const glm::vec2 pitch = w.tile_size + bezels;
  WallPlane plane;
  if (!whole_pixels(pitch * glm::vec2(float(w.columns), float(w.rows)), plane.full_size)) return std::nullopt;
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.columns; ++c) {
      glm::ivec2 offset;
      if (!whole_pixels(glm::vec2(float(c), float(r)) * pitch + inset, offset)) return std::nullopt;
      plane.tile_offsets.push_back(offset);
    }
  const glm::vec2 size = pitch * glm::vec2(float(w.columns), float(w.rows));
  plane.screen.name = "wall";
  plane.screen.bottom_left = w.origin;
  plane.screen.bottom_right = w.origin + w.right_dir * size.x;
  plane.screen.top_left = w.origin + w.up_dir * size.y;
  return plane;
}

void parse_legend(const nlohmann::json& j, const std::string& path, Display& d) {
  if (!j.is_object()) throw ConfigError(path, "an object {\"screen\": name, \"corner\": \"bottom_right\"}");
  allow_keys(j, path, {"screen", "corner"});
  if (j.contains("screen")) {
    const std::string name = text(j["screen"], path + "/screen");
    if (name == "wall") {
      if (!d.wall) throw ConfigError(path + "/screen", "\"wall\" needs a \"wall\" in the display");
      d.legend.screen = kLegendOnWall;
    } else {
      std::string known = d.wall ? "wall" : "";
      int found = -1;
      for (std::size_t s = 0; s < d.screens.size(); ++s) {
        if (d.screens[s].name == name) found = int(s);
        known += (known.empty() ? "" : ", ") + d.screens[s].name;
      }
      if (found < 0) throw ConfigError(path + "/screen", "no screen '" + name + "' (have: " + known + ")");
      d.legend.screen = found;
    }
  }
  if (j.contains("corner")) {
    const std::string name = text(j["corner"], path + "/corner");
    const std::optional<RenderStyle::Corner> c = value_of(kCornerNames, name);
    if (!c) throw ConfigError(path + "/corner", "'" + name + "' is not " + names_of(kCornerNames));
    d.legend.corner = *c;
  }
}

Display parse_display(const nlohmann::json& j) {
  if (!j.is_object()) throw ConfigError("", "a display file is a JSON object");
  allow_keys(j, "", {"comment", "screens", "wall", "windows", "stereo", "head", "input", "frame_timeout", "scene_timeout", "legend"});
  Display d;
  if (j.contains("frame_timeout")) d.frame_timeout = number_in(j["frame_timeout"], "/frame_timeout", 0.1f, 3600.f);
  if (j.contains("scene_timeout")) d.scene_timeout = number_in(j["scene_timeout"], "/scene_timeout", 1.f, 86400.f);
  if (j.contains("screens")) {
    if (!j["screens"].is_object()) throw ConfigError("/screens", "an object of named screens");
    for (const auto& [name, s] : j["screens"].items()) d.screens.push_back(parse_screen(name, s, "/screens/" + name));
  }
  int nodes = 1;
  if (j.contains("wall")) {
    WallLayout w = parse_wall(j["wall"], "/wall");
    if (j["wall"].contains("nodes")) nodes = integer(j["wall"]["nodes"], "/wall/nodes", 1, w.rows * w.columns);
    w.first_screen = int(d.screens.size());
    for (Screen& s : wall_screens(w)) d.screens.push_back(std::move(s));
    d.wall = w;
  }
  if (d.screens.empty()) throw ConfigError("/screens", "no screens: give \"screens\" or a \"wall\"");
  // The legend's default: the wall, else the screen called "front", else the first (screens are
  // read in the order of their names).
  for (std::size_t s = 0; s < d.screens.size(); ++s)
    if (d.screens[s].name == "front") d.legend.screen = int(s);
  if (d.wall && d.wall->first_screen == 0) d.legend.screen = kLegendOnWall;
  if (j.contains("legend")) parse_legend(j["legend"], "/legend", d);
  if (j.contains("windows")) {
    if (!j["windows"].is_array() || j["windows"].empty()) throw ConfigError("/windows", "a list of at least one window");
    for (std::size_t i = 0; i < j["windows"].size(); ++i)
      d.windows.push_back(parse_window(j["windows"][i], "/windows/" + std::to_string(i), d.screens));
  } else if (d.wall) {  // one window per tile, laid out as the tiles are
    const WallLayout& w = *d.wall;
    const int tiles = w.rows * w.columns;
    for (int r = 0; r < w.rows; ++r)
      for (int c = 0; c < w.columns; ++c) {
        const int index = r * w.columns + c;
        Window win;
        win.name = "tile_" + std::to_string(r) + "_" + std::to_string(c);
        win.node = index * nodes / tiles;
        win.size = w.tile_resolution;
        win.position = {c * w.tile_resolution.x, (w.rows - 1 - r) * w.tile_resolution.y};
        win.channels.push_back(Channel{w.first_screen + index, glm::ivec4(0, 0, w.tile_resolution.x, w.tile_resolution.y), Eye::Mono});
        d.windows.push_back(win);
      }
  } else {
    throw ConfigError("/windows", "missing: which window shows which screen");
  }
  // Each window is a thread with a GL context of its own: a node with hundreds would exhaust
  // the machine long before it drew a frame.
  std::map<int, int> per_node;
  for (const Window& w : d.windows) {
    if (++per_node[w.node] > kMaxWindowsPerNode) {
      throw ConfigError(j.contains("windows") ? "/windows" : "/wall/nodes",
                        "node " + std::to_string(w.node) + " drives more than " + std::to_string(kMaxWindowsPerNode) +
                            " windows; spread them over more nodes (a window's \"node\", a wall's \"nodes\")");
    }
  }
  if (j.contains("stereo")) {
    const auto& s = j["stereo"];
    if (!s.is_object()) throw ConfigError("/stereo", "an object {\"mode\", \"eye_separation\"}");
    allow_keys(s, "/stereo", {"mode", "eye_separation"});
    if (s.contains("mode")) {
      const std::string m = text(s["mode"], "/stereo/mode");
      bool known = false;
      for (const auto& [mode, name] : kStereoModeNames)
        if (m == name) d.stereo.mode = mode, known = true;
      if (!known) throw ConfigError("/stereo/mode", "must be \"mono\", \"quad\", \"side_by_side\", \"top_bottom\" or \"anaglyph\"");
    }
    if (s.contains("eye_separation")) {
      d.stereo.eye_separation = number(s["eye_separation"], "/stereo/eye_separation");
      if (!(d.stereo.eye_separation >= 0.f && d.stereo.eye_separation < 0.5f)) {
        throw ConfigError("/stereo/eye_separation", "must be in [0, 0.5) metres");
      }
    }
  }
  if (j.contains("input")) d.input = parse_input_config(j["input"], "/input");
  if (j.contains("head")) {
    const auto& h = j["head"];
    if (!h.is_object()) throw ConfigError("/head", "an object {\"position\", \"orientation\"}");
    allow_keys(h, "/head", {"position", "orientation"});
    if (h.contains("position")) d.head.position = vec3_of(h["position"], "/head/position");
    if (h.contains("orientation")) {
      const auto& q = h["orientation"];
      if (!q.is_array() || q.size() != 4) throw ConfigError("/head/orientation", "expected a quaternion [w, x, y, z]");
      glm::quat o(number(q[0], "/head/orientation/0"), number(q[1], "/head/orientation/1"), number(q[2], "/head/orientation/2"),
                  number(q[3], "/head/orientation/3"));
      if (!(glm::length(o) > 1e-6f)) throw ConfigError("/head/orientation", "must not be zero");
      d.head.orientation = glm::normalize(o);
    }
  }
  return d;
}

Display scaled_display(Display d, float factor) {
  if (!(factor > 0.f)) throw std::invalid_argument("display scale must be positive");
  auto scale = [&](int v) { return std::max(1, int(std::lround(float(v) * factor))); };
  for (Window& w : d.windows) {
    const glm::ivec2 old = w.size;
    w.size = {scale(old.x), scale(old.y)};
    w.position = glm::ivec2(glm::round(glm::vec2(w.position) * factor));
    for (Channel& c : w.channels) {
      // Edges scale, so viewports that tiled the window still do.
      const int x0 = int(std::lround(float(c.viewport.x) * factor)), y0 = int(std::lround(float(c.viewport.y) * factor));
      const int x1 = c.viewport.x + c.viewport[2] == old.x ? w.size.x : int(std::lround(float(c.viewport.x + c.viewport[2]) * factor));
      const int y1 = c.viewport.y + c.viewport[3] == old.y ? w.size.y : int(std::lround(float(c.viewport.y + c.viewport[3]) * factor));
      c.viewport = {x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)};
    }
  }
  if (d.wall) d.wall->tile_resolution = {scale(d.wall->tile_resolution.x), scale(d.wall->tile_resolution.y)};
  return d;
}

Display load_display(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError("", "cannot open the display file: not a regular file (a folder or a pipe?)", path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("", "cannot open the display file", path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range (1e999)
    throw ConfigError("", std::string("invalid JSON: ") + e.what(), path);
  }
  try {
    return parse_display(j);
  } catch (const ConfigError& e) {
    throw ConfigError(e.path, e.message, path);
  }
}

glm::vec3 eye_position(const HeadPose& head, Eye eye, float separation) {
  if (eye == Eye::Mono) return head.position;
  const glm::vec3 right = head.orientation * glm::vec3(1.f, 0.f, 0.f);
  return head.position + (eye == Eye::Left ? -0.5f : 0.5f) * separation * right;
}

float eye_distance(const Screen& s, const glm::vec3& eye) { return glm::dot(eye - s.bottom_left, s.normal()); }

glm::vec3 eye_in_front(const Screen& s, const glm::vec3& eye, float min_distance) {
  const float d = eye_distance(s, eye);
  return d >= min_distance ? eye : eye + (min_distance - d) * s.normal();
}

glm::mat4 fit_scene_to_room(const Bounds& world, const Display& display) {
  Bounds room;
  for (const Screen& s : display.screens)
    for (const glm::vec3& p : {s.bottom_left, s.bottom_right, s.top_left, s.top_right()}) room.add(p);
  const glm::vec3 extent = room.hi - room.lo;
  const float target = 0.35f * std::max({extent.x, extent.y, extent.z});
  const float radius = world.empty ? 1.f : std::max(world.radius(), 1e-6f);
  const glm::vec3 c = world.empty ? glm::vec3(0.f) : world.center();
  // World z up (the data's convention, as in VTK and ParaView) becomes room y up.
  const glm::mat4 z_up_to_y_up = glm::rotate(glm::mat4(1.f), -0.5f * 3.14159265358979f, glm::vec3(1.f, 0.f, 0.f));
  return glm::translate(glm::mat4(1.f), room.center()) * glm::scale(glm::mat4(1.f), glm::vec3(target / radius)) * z_up_to_y_up *
         glm::translate(glm::mat4(1.f), -c);
}

}  // namespace fc
