#pragma once
// Reading JSON values with errors that name their JSON path (ConfigError).
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "config/config_error.h"

namespace fc::json_fields {

inline float number(const nlohmann::json& j, const std::string& path) {
  // Finite as a float too: 1e300 is a finite double but an infinite float.
  if (!j.is_number() || !std::isfinite(j.get<double>()) || !std::isfinite(j.get<float>())) throw ConfigError(path, "must be a finite number");
  return j.get<float>();
}

inline std::string text(const nlohmann::json& j, const std::string& path) {
  if (!j.is_string()) throw ConfigError(path, "must be a string");
  return j.get<std::string>();
}

inline float number_in(const nlohmann::json& j, const std::string& path, float lo, float hi) {
  const float x = number(j, path);
  auto show = [](float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", double(v));
    return std::string(b);
  };
  if (!(x >= lo && x <= hi)) throw ConfigError(path, "must be in [" + show(lo) + ", " + show(hi) + "]");
  return x;
}

inline int integer(const nlohmann::json& j, const std::string& path, int lo, int hi) {
  if (!j.is_number_integer()) throw ConfigError(path, "must be an integer");
  const long long v = j.get<long long>();
  if (v < lo || v > hi) throw ConfigError(path, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return int(v);
}

inline bool boolean(const nlohmann::json& j, const std::string& path) {
  if (!j.is_boolean()) throw ConfigError(path, "must be true or false");
  return j.get<bool>();
}

inline glm::vec3 vec3_of(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) throw ConfigError(path, "expected 3 numbers");
  return {number(j[0], path + "/0"), number(j[1], path + "/1"), number(j[2], path + "/2")};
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
