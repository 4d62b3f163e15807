#pragma once
// A scripted session's edits (--edits FILE): JSON lines, each an edit of the scene (a JSON
// merge patch on its spec, config/scene_spec.h) and the frame it is applied at:
//   {"frame": 5, "patch": {"render": {"colormap": "magma"}}}
//   {"frame": 10, "patch": {"filters": ["length>=0.4"]}}
// Blank lines and lines starting with # are skipped. The whole file is read and checked up
// front (frames in order, every line an object with a frame number and an object patch);
// whether a patch makes a valid scene is the session's to say when it applies it.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

namespace fc {

struct ScriptedEdit {
  std::uint64_t frame = 0;
  nlohmann::json patch;
  std::size_t line = 0;  // in the file, for messages
};

// Throws InputError naming the file and line.
std::vector<ScriptedEdit> read_edit_script(const std::filesystem::path& path);

}  // namespace fc
