#include "master/scene_file.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

nlohmann::json parse_json_text(const std::string& text, const std::filesystem::path& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t line = std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(std::min(e.byte, text.size())), '\n')) + 1;
    throw InputError(source, line, std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number out of range (1e999)
    throw InputError(source, std::string("invalid JSON: ") + e.what());
  }
}

SceneSpec read_scene_file(const std::filesystem::path& path) {
  const nlohmann::json j = parse_json_text(read_file(path), path);
  try {
    return scene_spec_from_json(j);
  } catch (const ConfigError& e) {
    throw InputError(path, e.what());
  }
}

}  // namespace fc
