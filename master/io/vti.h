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

enum class VtiFormat { Ascii, Binary, Appended };
struct VtiWriteOptions {
  VtiFormat format = VtiFormat::Appended;
  bool zlib = true;        // ignored for Ascii
  bool header64 = true;    // header_type UInt64 (else UInt32)
  std::size_t block_size = 32768;
  std::string array_name = "velocity";
};
void write_vti(const std::filesystem::path& path, const VectorField& field, const VtiWriteOptions& options = {});

}  // namespace fc
