#include "master/session/edit_script.h"

#include <sstream>

#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

std::vector<ScriptedEdit> read_edit_script(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::vector<ScriptedEdit> edits;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) throw InputError(path, line, "not JSON (one {\"frame\": N, \"patch\": {...}} per line)");
    if (!j.is_object()) throw InputError(path, line, "/: an edit is {\"frame\": N, \"patch\": {...}}");
    for (const auto& [key, value] : j.items()) {
      (void)value;
      if (key != "frame" && key != "patch") throw InputError(path, line, "/" + key + ": unknown key (known: frame, patch)");
    }
    if (!j.contains("frame") || !j["frame"].is_number_unsigned()) throw InputError(path, line, "/frame: missing, or not a frame number");
    if (!j.contains("patch") || !j["patch"].is_object()) throw InputError(path, line, "/patch: missing, or not an object (a merge patch on the scene)");
    ScriptedEdit e{j["frame"].get<std::uint64_t>(), j["patch"], line};
    if (!edits.empty() && e.frame < edits.back().frame) {
      throw InputError(path, line, "/frame: " + std::to_string(e.frame) + " comes after frame " + std::to_string(edits.back().frame));
    }
    edits.push_back(std::move(e));
  }
  return edits;
}

}  // namespace fc
