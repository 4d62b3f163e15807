#include "renderer/image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <half.h>
#include <png.h>

namespace fc {

namespace {

std::filesystem::path temp_beside(const std::filesystem::path& p) {
  std::filesystem::path t = p;
  t += ".tmp";
  return t;
}

float to_srgb(float linear) {
  const float c = linear <= 0.f ? 0.f : (linear >= 1.f ? 1.f : linear);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.f / 2.4f) - 0.055f;
}

}  // namespace

void write_exr(const std::filesystem::path& path, const Image& image) {
  const auto tmp = temp_beside(path);
  const std::size_t n = image.pixels.size();
  if (!image.depth.empty() && image.depth.size() != n) throw std::invalid_argument(path.string() + ": depth and colour sizes differ");
  try {
    std::vector<half> rgba(4 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) rgba[4 * i + std::size_t(c)] = half(image.pixels[i][c]);
    Imf::Header header(image.width, image.height);
    Imf::FrameBuffer fb;
    const char* names[] = {"R", "G", "B", "A"};
    const std::size_t x_stride = 4 * sizeof(half), y_stride = x_stride * std::size_t(image.width);
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      fb.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(rgba.data() + c), x_stride, y_stride));
    }
    if (!image.depth.empty()) {
      header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
      fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.depth.data())), sizeof(float),
                                sizeof(float) * std::size_t(image.width)));
    }
    Imf::OutputFile out(tmp.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(image.height);
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(path.string() + ": cannot write EXR: " + e.what());
  }
  std::filesystem::rename(tmp, path);
}

void write_png(const std::filesystem::path& path, const Image& image) {
  const auto tmp = temp_beside(path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(tmp.c_str(), "wb"), &std::fclose);
  if (!f) throw std::runtime_error(tmp.string() + ": cannot create");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_byte> row(std::size_t(image.width) * 4);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    f.reset();
    std::filesystem::remove(tmp);
    throw std::runtime_error(path.string() + ": PNG write failed");
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4 c = image.at(x, y);
      row[std::size_t(4 * x)] = png_byte(std::lround(255.f * to_srgb(c.r)));
      row[std::size_t(4 * x + 1)] = png_byte(std::lround(255.f * to_srgb(c.g)));
      row[std::size_t(4 * x + 2)] = png_byte(std::lround(255.f * to_srgb(c.b)));
      row[std::size_t(4 * x + 3)] = png_byte(std::lround(255.f * std::clamp(c.a, 0.f, 1.f)));
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0) throw std::runtime_error(path.string() + ": write failed");
  f.reset();
  std::filesystem::rename(tmp, path);
}

}  // namespace fc
