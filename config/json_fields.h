#pragma once
// Reading JSON values with errors that name their JSON path (ConfigError).
#include <cmath>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config_error.h"

namespace fc::json_fields {

inline float number(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) throw ConfigError(path, "must be a finite number");
  return j.get<float>();
}

inline std::string text(const nlohmann::json& j, const std::string& path) {
  if (!j.is_string()) throw ConfigError(path, "must be a string");
  return j.get<std::string>();
}

// Rejects keys outside `keys` (typos would otherwise be ignored silently).
inline void allow_keys(const nlohmann::json& j, const std::string& path, std::initializer_list<const char*> keys) {
  for (const auto& [k, v] : j.items()) {
    (void)v;
    bool known = false;
    for (const char* key : keys) known |= k == key;
    if (!known) {
      std::string list;
      for (const char* key : keys) list += (list.empty() ? "" : ", ") + std::string(key);
      throw ConfigError(path + "/" + k, "unknown key (known: " + list + ")");
    }
  }
}

}  // namespace fc::json_fields
