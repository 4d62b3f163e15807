#pragma once
// A scene file (config/scenes/): the JSON of a SceneSpec (config/scene_spec.h), read, parsed
// and validated in one place for every command that takes --scene.
#include <filesystem>

#include "config/scene_spec.h"

namespace fc {

// Throws InputError naming the file, and the line or JSON path: invalid JSON, or what
// scene_spec_from_json refuses.
SceneSpec read_scene_file(const std::filesystem::path& path);

// Parses `text` (one JSON document); errors name `source` and the line.
nlohmann::json parse_json_text(const std::string& text, const std::filesystem::path& source);

}  // namespace fc
