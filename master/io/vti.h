#pragma once
// VTK XML ImageData (.vti): ascii, base64 binary and appended (raw or base64) arrays, with or
// without zlib-compressed blocks, UInt32 or UInt64 headers, either byte order.
#include <filesystem>
#include <string>
#include <vector>

#include "core/vector_field.h"
#include "master/io/vtk_legacy.h"  // FieldReadOptions

namespace fc {

// Throws InputError naming the file (and the XML line where there is one). A file with only
// cell data has it averaged to the points, and says so in `notes`.
VectorField read_vti(const std::filesystem::path& path, const FieldReadOptions& options = {}, std::vector<std::string>* notes = nullptr);
// The one-component point array `name`, one value a sample (x fastest), as floats; NaN is kept
// (no data there), an infinite value is an error.
std::vector<float> read_vti_point_scalar(const std::filesystem::path& path, const std::string& name);

enum class VtiFormat { Ascii, Binary, Appended };
struct VtiWriteOptions {
  VtiFormat format = VtiFormat::Appended;
  bool zlib = true;        // ignored for Ascii
  bool header64 = true;    // header_type UInt64 (else UInt32)
  std::size_t block_size = 32768;
  std::string array_name = "velocity";
};
void write_vti(const std::filesystem::path& path, const VectorField& field, const VtiWriteOptions& options = {});

// Any point arrays on a grid (the implicit flow's f, u, v, t, flag): one tuple per sample, x
// fastest. The first 3-component array is the file's active vectors. Written atomically.
enum class VtiType { UInt8, UInt16, Float32 };
struct VtiArray {
  std::string name;
  VtiType type = VtiType::Float32;
  int components = 1;
  const void* data = nullptr;
  std::size_t bytes = 0;
};
struct VtiGrid {
  glm::ivec3 dims{0};
  glm::vec3 origin{0.f}, spacing{1.f};
};
void write_vti_arrays(const std::filesystem::path& path, const VtiGrid& grid, const std::vector<VtiArray>& arrays, const VtiWriteOptions& options = {});

}  // namespace fc
