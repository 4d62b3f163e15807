#pragma once
// Captures written as OpenEXR (RGBA half, the linear values, plus a float Z channel when there
// is depth) or PNG (8-bit sRGB), both through a temporary file and a rename. Reading them is
// the master's (master/io/image_file.h).
#include <filesystem>

#include "core/image.h"

namespace fc {

void write_exr(const std::filesystem::path& path, const Image& image);
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace fc
