#pragma once
// Reads and writes vector-field and line-set files, choosing the format by extension:
// fields .vtk (legacy STRUCTURED_POINTS), .vti (XML ImageData), .json (raw + header);
// lines .vtk (legacy POLYDATA), .obj.
#include <filesystem>
#include <string>
#include <vector>

#include "core/line_set.h"
#include "core/vector_field.h"
#include "master/io/vtk_legacy.h"

namespace fc {

// `notes` collects what the reader did that the user should know (cell data averaged to points).
VectorField read_field_file(const std::filesystem::path& path, const FieldReadOptions& options = {},
                            std::vector<std::string>* notes = nullptr);
// A field file's one-component point array `name` on the field's grid (x fastest): .vtk and
// .vti files (a raw .json field holds only its vectors). NaN is kept, infinity is an error.
std::vector<float> read_field_scalar(const std::filesystem::path& path, const std::string& name);
void write_field_file(const std::filesystem::path& path, const VectorField& field);
LineSet read_line_file(const std::filesystem::path& path);

}  // namespace fc
