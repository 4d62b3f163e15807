#include "master/io/image_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <png.h>

namespace fc {

namespace {

float from_srgb(float s) { return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f); }

void check_size(const std::filesystem::path& path, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide || (long long)width * height > kMaxImagePixels)
    throw std::runtime_error(path.string() + ": an image of " + std::to_string(width) + " x " + std::to_string(height) +
                             " pixels (each side 1.." + std::to_string(kMaxImageSide) + ", at most " + std::to_string(kMaxImagePixels) + " pixels)");
}

}  // namespace

Image read_exr(const std::filesystem::path& path) {
  try {
    Imf::InputFile in(path.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    Image img;
    img.width = dw.max.x - dw.min.x + 1;
    img.height = dw.max.y - dw.min.y + 1;
    check_size(path, img.width, img.height);
    const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
    std::vector<float> rgba(4 * n);
    Imf::FrameBuffer fb;
    const char* names[] = {"R", "G", "B", "A"};
    const std::size_t x_stride = 4 * sizeof(float), y_stride = x_stride * std::size_t(img.width);
    char* origin = reinterpret_cast<char*>(rgba.data()) - std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(x_stride) -
                   std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(y_stride);
    const float fill[] = {0.f, 0.f, 0.f, 1.f};
    for (int c = 0; c < 4; ++c) fb.insert(names[c], Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), x_stride, y_stride, 1, 1, fill[c]));
    const bool has_depth = in.header().channels().findChannel("Z") != nullptr;
    if (has_depth) {
      img.depth.resize(n);
      char* d = reinterpret_cast<char*>(img.depth.data()) - std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(sizeof(float)) -
                std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(sizeof(float) * std::size_t(img.width));
      fb.insert("Z", Imf::Slice(Imf::FLOAT, d, sizeof(float), sizeof(float) * std::size_t(img.width)));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    img.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) img.pixels[i] = glm::vec4(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]);
    return img;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": cannot read EXR: " + e.what());
  }
}

Image read_png(const std::filesystem::path& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) throw std::runtime_error(path.string() + ": cannot read PNG: " + img.message);
  try {
    check_size(path, int(std::min<png_uint_32>(img.width, 1u << 30)), int(std::min<png_uint_32>(img.height, 1u << 30)));
  } catch (...) {
    png_image_free(&img);
    throw;
  }
  img.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> buf(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) throw std::runtime_error(path.string() + ": cannot read PNG: " + img.message);
  Image out;
  out.width = int(img.width);
  out.height = int(img.height);
  out.pixels.resize(std::size_t(out.width) * std::size_t(out.height));
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    out.pixels[i] = glm::vec4(from_srgb(buf[4 * i] / 255.f), from_srgb(buf[4 * i + 1] / 255.f), from_srgb(buf[4 * i + 2] / 255.f), buf[4 * i + 3] / 255.f);
  }
  return out;
}

Image read_image(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".exr" ? read_exr(path) : read_png(path);
}

}  // namespace fc
