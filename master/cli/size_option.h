#pragma once
// A "WxH" size option (--tile-resolution, --simulator-size), checked at the edge.
#include <cstdio>
#include <stdexcept>
#include <string>

#include <glm/vec2.hpp>

namespace fc {

// Throws std::runtime_error naming the option when `text` is not WxH with both in [lo, hi].
inline glm::ivec2 parse_size_option(const std::string& text, const std::string& option, int lo, int hi) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < lo || h < lo || w > hi || h > hi) {
    throw std::runtime_error(option + ": expected WxH with both in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not '" + text + "'");
  }
  return {w, h};
}

}  // namespace fc
