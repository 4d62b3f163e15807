#include "config/input_config.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "config/json_fields.h"

namespace fc {

using json_fields::allow_keys;
using json_fields::number;
using json_fields::text;
using json_fields::boolean;
using json_fields::integer;
using json_fields::number_in;
using json_fields::vec3_of;

namespace {

std::uint16_t device_id(const nlohmann::json& j, const std::string& path) {
  long value = -1;
  if (j.is_number_integer()) {
    value = j.get<long>();
  } else if (j.is_string()) {
    const std::string s = j.get<std::string>();
    char* end = nullptr;
    value = std::strtol(s.c_str(), &end, 0);
    if (s.empty() || *end) value = -1;
  }
  if (value < 0 || value > 0xffff) throw ConfigError(path, "must be a USB id: a number or \"0x...\" in 0..0xffff");
  return std::uint16_t(value);
}

int axis_role(const std::string& name, const std::string& path) {
  static const char* names[6] = {"tx", "ty", "tz", "rx", "ry", "rz"};
  for (int k = 0; k < 6; ++k)
    if (name == names[k]) return k;
  throw ConfigError(path, "'" + name + "' is not an axis: tx, ty, tz, rx, ry or rz");
}

InputAction action_of(const std::string& name, const std::string& path) {
  if (name == "grab") return InputAction::Grab;
  if (name == "reset") return InputAction::Reset;
  if (name == "next_mode") return InputAction::NextMode;
  if (name == "pick") return InputAction::Pick;
  throw ConfigError(path, "'" + name + "' is not an action: grab, reset, next_mode or pick");
}

SpaceMouseConfig parse_spacemouse(const nlohmann::json& j, const std::string& path) {
  SpaceMouseConfig c;
  if (j.is_boolean()) {
    if (!j.get<bool>()) throw ConfigError(path, "true (auto-detect) or an object; leave it out for none");
    return c;
  }
  if (!j.is_object()) throw ConfigError(path, "true (auto-detect) or an object");
  allow_keys(j, path, {"vendor", "product", "serial", "dead_zone", "full_scale", "translation_sensitivity", "rotation_sensitivity", "invert", "buttons"});
  if (j.contains("vendor")) c.vendor = device_id(j["vendor"], path + "/vendor");
  if (j.contains("product")) c.product = device_id(j["product"], path + "/product");
  if (j.contains("serial")) c.serial = text(j["serial"], path + "/serial");
  if (j.contains("dead_zone")) c.dead_zone = number_in(j["dead_zone"], path + "/dead_zone", 0.f, 0.9f);
  if (j.contains("full_scale")) c.full_scale = number_in(j["full_scale"], path + "/full_scale", 1.f, 32767.f);
  if (j.contains("translation_sensitivity")) c.translation_sensitivity = vec3_of(j["translation_sensitivity"], path + "/translation_sensitivity");
  if (j.contains("rotation_sensitivity")) c.rotation_sensitivity = vec3_of(j["rotation_sensitivity"], path + "/rotation_sensitivity");
  if (j.contains("invert")) {
    const auto& inv = j["invert"];
    if (!inv.is_array()) throw ConfigError(path + "/invert", "a list of axes: tx, ty, tz, rx, ry, rz");
    for (std::size_t i = 0; i < inv.size(); ++i) c.invert[std::size_t(axis_role(text(inv[i], path + "/invert/" + std::to_string(i)), path + "/invert/" + std::to_string(i)))] = true;
  }
  if (j.contains("buttons")) {
    const auto& b = j["buttons"];
    if (!b.is_object()) throw ConfigError(path + "/buttons", "an object of action: button number");
    c.buttons.clear();
    for (const auto& [name, index] : b.items())
      c.buttons.push_back({integer(index, path + "/buttons/" + name, 0, 31), action_of(name, path + "/buttons/" + name)});
  }
  return c;
}

GamepadConfig parse_gamepad(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "an object with \"vendor\", \"product\", \"axes\", \"buttons\"");
  allow_keys(j, path, {"vendor", "product", "serial", "report_size", "axes", "buttons", "dead_zone"});
  GamepadConfig c;
  if (!j.contains("vendor") || !j.contains("product")) throw ConfigError(path, "a gamepad needs \"vendor\" and \"product\"");
  c.vendor = device_id(j["vendor"], path + "/vendor");
  c.product = device_id(j["product"], path + "/product");
  if (j.contains("serial")) c.serial = text(j["serial"], path + "/serial");
  if (j.contains("report_size")) c.report_size = integer(j["report_size"], path + "/report_size", 1, 64);
  if (j.contains("dead_zone")) c.dead_zone = number_in(j["dead_zone"], path + "/dead_zone", 0.f, 0.9f);
  if (j.contains("axes")) {
    if (!j["axes"].is_array()) throw ConfigError(path + "/axes", "a list of axes");
    for (std::size_t i = 0; i < j["axes"].size(); ++i) {
      const auto& a = j["axes"][i];
      const std::string at = path + "/axes/" + std::to_string(i);
      if (!a.is_object()) throw ConfigError(at, "an object with \"byte\" and \"role\"");
      allow_keys(a, at, {"byte", "bits", "signed", "min", "max", "role"});
      GamepadAxis x;
      if (!a.contains("byte") || !a.contains("role")) throw ConfigError(at, "an axis needs \"byte\" and \"role\"");
      x.byte = integer(a["byte"], at + "/byte", 0, c.report_size - 1);
      if (a.contains("bits")) {
        x.bits = integer(a["bits"], at + "/bits", 8, 16);
        if (x.bits != 8 && x.bits != 16) throw ConfigError(at + "/bits", "must be 8 or 16");
      }
      if (x.byte + x.bits / 8 > c.report_size) throw ConfigError(at + "/byte", "the axis runs past the report's " + std::to_string(c.report_size) + " bytes");
      if (a.contains("signed")) x.is_signed = boolean(a["signed"], at + "/signed");
      x.min = x.is_signed ? (x.bits == 8 ? -128.f : -32768.f) : 0.f;
      x.max = x.is_signed ? (x.bits == 8 ? 127.f : 32767.f) : (x.bits == 8 ? 255.f : 65535.f);
      if (a.contains("min")) x.min = number(a["min"], at + "/min");
      if (a.contains("max")) x.max = number(a["max"], at + "/max");
      if (!(x.max > x.min)) throw ConfigError(at + "/max", "must be above min");
      x.role = axis_role(text(a["role"], at + "/role"), at + "/role");
      c.axes.push_back(x);
    }
  }
  if (j.contains("buttons")) {
    if (!j["buttons"].is_array()) throw ConfigError(path + "/buttons", "a list of buttons");
    // Button states travel as one 32-bit mask.
    if (j["buttons"].size() > 32) throw ConfigError(path + "/buttons", std::to_string(j["buttons"].size()) + " buttons; at most 32");
    for (std::size_t i = 0; i < j["buttons"].size(); ++i) {
      const auto& b = j["buttons"][i];
      const std::string at = path + "/buttons/" + std::to_string(i);
      if (!b.is_object()) throw ConfigError(at, "an object with \"byte\", \"bit\" and \"role\"");
      allow_keys(b, at, {"byte", "bit", "role"});
      if (!b.contains("byte") || !b.contains("bit") || !b.contains("role")) throw ConfigError(at, "a button needs \"byte\", \"bit\" and \"role\"");
      c.buttons.push_back({integer(b["byte"], at + "/byte", 0, c.report_size - 1), integer(b["bit"], at + "/bit", 0, 7), action_of(text(b["role"], at + "/role"), at + "/role")});
    }
  }
  return c;
}

DTrackConfig parse_dtrack(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "an object with \"port\"");
  allow_keys(j, path, {"port", "head_body", "wand_flystick", "wand_body", "timeout", "calibration", "grab_button", "reset_button", "pick_button"});
  DTrackConfig c;
  if (j.contains("port")) c.port = integer(j["port"], path + "/port", 1, 65535);
  if (j.contains("head_body")) c.head_body = integer(j["head_body"], path + "/head_body", -1, 1023);
  if (j.contains("wand_flystick")) c.wand_flystick = integer(j["wand_flystick"], path + "/wand_flystick", -1, 1023);
  if (j.contains("wand_body")) c.wand_body = integer(j["wand_body"], path + "/wand_body", -1, 1023);
  if (j.contains("timeout")) c.timeout = number_in(j["timeout"], path + "/timeout", 0.01f, 60.f);
  if (j.contains("grab_button")) c.grab_button = integer(j["grab_button"], path + "/grab_button", 0, 31);
  if (j.contains("reset_button")) c.reset_button = integer(j["reset_button"], path + "/reset_button", 0, 31);
  if (j.contains("pick_button")) c.pick_button = integer(j["pick_button"], path + "/pick_button", 0, 31);
  if (j.contains("calibration")) {
    const auto& k = j["calibration"];
    const std::string at = path + "/calibration";
    if (!k.is_object()) throw ConfigError(at, "an object with \"offset\", \"rotation\", \"unit\"");
    allow_keys(k, at, {"offset", "rotation", "unit"});
    if (k.contains("offset")) c.calibration.offset = vec3_of(k["offset"], at + "/offset");
    if (k.contains("unit")) c.calibration.unit = number_in(k["unit"], at + "/unit", 1e-6f, 1e3f);
    if (k.contains("rotation")) {
      const auto& q = k["rotation"];
      if (!q.is_array() || q.size() != 4) throw ConfigError(at + "/rotation", "a quaternion [w, x, y, z]");
      const glm::quat r(number(q[0], at + "/rotation/0"), number(q[1], at + "/rotation/1"), number(q[2], at + "/rotation/2"), number(q[3], at + "/rotation/3"));
      const float n = glm::length(r);
      if (!(n > 1e-6f) || !std::isfinite(n)) throw ConfigError(at + "/rotation", "must not be zero");
      c.calibration.rotation = r / n;
    }
  }
  return c;
}

}  // namespace

NavigationMode parse_navigation_mode(const std::string& name, const std::string& path) {
  if (name == "orbit") return NavigationMode::Orbit;
  if (name == "fly") return NavigationMode::Fly;
  if (name == "walk") return NavigationMode::Walk;
  throw ConfigError(path, "'" + name + "' is not a navigation mode: orbit, fly or walk");
}

const char* navigation_mode_name(NavigationMode m) {
  return m == NavigationMode::Orbit ? "orbit" : m == NavigationMode::Fly ? "fly" : "walk";
}

InputConfig parse_input_config(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, "an object: {\"navigation\", \"spacemouse\", \"gamepad\", \"dtrack\"}");
  allow_keys(j, path, {"navigation", "speed", "spacemouse", "gamepad", "dtrack"});
  InputConfig c;
  if (j.contains("navigation")) c.navigation = parse_navigation_mode(text(j["navigation"], path + "/navigation"), path + "/navigation");
  if (j.contains("speed")) c.speed = number_in(j["speed"], path + "/speed", 1e-4f, 1e4f);
  if (j.contains("spacemouse")) c.spacemouse = parse_spacemouse(j["spacemouse"], path + "/spacemouse");
  if (j.contains("gamepad")) c.gamepad = parse_gamepad(j["gamepad"], path + "/gamepad");
  if (j.contains("dtrack")) c.dtrack = parse_dtrack(j["dtrack"], path + "/dtrack");
  return c;
}

}  // namespace fc
