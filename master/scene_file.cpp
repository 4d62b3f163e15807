#include "master/scene_file.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

SceneFile read_scene_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t line = std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(std::min(e.byte, text.size())), '\n')) + 1;
    throw InputError(path, line, std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number out of range (1e999)
    throw InputError(path, std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(path, "/: a scene file is a JSON object with \"extrusion\" and \"render\"");
  SceneFile s;
  try {
    if (j.contains("render")) apply_render_settings(j["render"], "/render", s.render);
    // Drawn as illuminated lines, a scene needs no extrusion (its attributes are the defaults).
    if (!j.contains("extrusion") && !s.render.lines) throw InputError(path, "/extrusion: missing");
    if (j.contains("extrusion")) s.extrusion = parse_extrusion(j["extrusion"], "/extrusion");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // ConfigError with its JSON path; anything else a parser let through
    throw InputError(path, e.what());
  }
  s.extrusion_key = "extrusion " + (j.contains("extrusion") ? j["extrusion"].dump() : std::string("default"));
  return s;
}

}  // namespace fc
