#pragma once
// An image: linear RGBA floats, rows top to bottom, optionally a depth per pixel (a capture,
// or an image file read as an inflow texture).
#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

namespace fc {

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec4> pixels;  // width * height, row-major, top row first
  std::vector<float> depth;       // empty, or per pixel the distance from the eye (EXR "Z")
  glm::vec4 at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

}  // namespace fc
