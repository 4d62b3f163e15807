#pragma once
// The error for a bad configuration value: names the file (when there is one), the JSON path
// (/stops/1/glyph/3) and what is wrong.
#include <stdexcept>
#include <string>

namespace fc {

struct ConfigError : std::runtime_error {
  ConfigError(const std::string& json_path, const std::string& message, const std::string& file = {})
      : std::runtime_error((file.empty() ? "" : file + ": ") + (json_path.empty() ? "/" : json_path) + ": " + message),
        path(json_path), message(message) {}
  std::string path;
  std::string message;  // without file and path
};

}  // namespace fc
