#pragma once
// Image files read back: OpenEXR (any of R, G, B, A as floats; a missing channel is 0, alpha 1;
// a Z channel as the depth) and PNG (8-bit sRGB, to linear [0, 1]). Used for inflow textures
// and for comparing captures. Sizes are checked before anything is allocated.
#include <filesystem>

#include "core/image.h"

namespace fc {

inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 1ll << 27;

// Both throw std::runtime_error naming the file.
Image read_exr(const std::filesystem::path& path);
Image read_png(const std::filesystem::path& path);
// By the name's extension: .exr, else PNG.
Image read_image(const std::filesystem::path& path);

}  // namespace fc
