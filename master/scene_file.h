#pragma once
// A scene file (config/scenes/): its "extrusion" and "render" objects, read, parsed and
// validated in one place for every command that takes --scene.
#include <filesystem>
#include <optional>
#include <string>

#include "master/extrusion_json.h"
#include "master/render_json.h"

namespace fc {

struct SceneFile {
  std::optional<ExtrusionConfig> extrusion;  // absent: the defaults (drawn lines need none)
  std::string extrusion_key;                 // canonical text of "extrusion" ("default" when absent)
  RenderSettings render;                     // the defaults, changed by "render"
};

// Throws InputError naming the file, and the line or JSON path: invalid JSON, a value of the
// wrong type or out of range, or a scene that neither extrudes nor draws lines.
SceneFile read_scene_file(const std::filesystem::path& path);

}  // namespace fc
