#pragma once
// A captured image: linear RGBA floats, rows top to bottom, optionally a depth per pixel.
// Written as OpenEXR (RGBA half, the linear values, plus a float Z channel when there is depth)
// or PNG (8-bit sRGB), both through a temporary file and a rename.
#include <filesystem>
#include <vector>

#include <glm/vec4.hpp>

namespace fc {

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec4> pixels;  // width * height, row-major, top row first
  std::vector<float> depth;       // empty, or per pixel the distance from the eye (EXR "Z")
  glm::vec4 at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

void write_exr(const std::filesystem::path& path, const Image& image);
Image read_exr(const std::filesystem::path& path);  // throws std::runtime_error naming the file
void write_png(const std::filesystem::path& path, const Image& image);
Image read_png(const std::filesystem::path& path);  // values back in linear [0,1]

}  // namespace fc
