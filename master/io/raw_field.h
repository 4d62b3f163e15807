#pragma once
// Raw float32 vector fields described by a small JSON header:
//   {"dims": [nx, ny, nz], "origin": [x, y, z], "spacing": [sx, sy, sz],
//    "data": "field.raw", "byte_order": "little", "components": 3}
// "data" is relative to the header's folder; samples are xyz interleaved, x fastest.
#include <filesystem>

#include "core/vector_field.h"
#include "master/io/vtk_legacy.h"  // FieldReadOptions

namespace fc {

// Throws InputError naming the header (and the JSON path of a bad value) or the data file.
VectorField read_raw_field(const std::filesystem::path& header, const FieldReadOptions& options = {});
// Writes header and data (data file: header's name with .raw).
void write_raw_field(const std::filesystem::path& header, const VectorField& field);

}  // namespace fc
