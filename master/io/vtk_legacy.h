#pragma once
// VTK legacy files (the "# vtk DataFile Version" format), ASCII and BINARY (big-endian, as VTK
// writes it): STRUCTURED_POINTS vector fields and POLYDATA line sets.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/line_set.h"
#include "core/vector_field.h"

namespace fc {

struct FieldReadOptions {
  std::string array;  // point array to read; empty: the VECTORS array, else the first 3-component one
  // NaN vectors are masked samples (lines stop there); with this they read as zero. Infinite
  // values are always an error.
  bool nan_as_zero = false;
};

// Throws InputError (file, line, what) for anything malformed. A file with only cell data has
// it averaged to the points, and says so in `notes`.
VectorField read_vtk_structured_points(const std::filesystem::path& path, const FieldReadOptions& options = {},
                                       std::vector<std::string>* notes = nullptr);

// The one-component point array `name` of a STRUCTURED_POINTS file, one value a sample (x
// fastest); NaN is kept (no data there), an infinite value is an error.
std::vector<float> read_vtk_point_scalar(const std::filesystem::path& path, const std::string& name);

// Point data arrays become vertex attributes (3-component ones named normals/ribbon_normal
// become LineSet::normals, others one attribute per component: name_x, name_y, name_z); cell
// data on LINES becomes line attributes.
LineSet read_vtk_polydata(const std::filesystem::path& path);

enum class VtkEncoding { Ascii, Binary };

struct Mesh;

void write_vtk_structured_points(const std::filesystem::path& path, const VectorField& field,
                                 VtkEncoding encoding, const std::string& array_name = "velocity");
// Every attribute is written, so the lines open in ParaView with all their data. `progress`
// counts arrays written.
void write_vtk_polydata(const std::filesystem::path& path, const LineSet& lines, VtkEncoding encoding,
                        const std::function<void(std::int64_t, std::int64_t)>& progress = {});

// An extruded mesh as POLYDATA triangles with normals and, per point, its ring's t, value,
// radius, opacity, AO and line id: opens in ParaView.
void write_vtk_mesh(const std::filesystem::path& path, const Mesh& mesh, VtkEncoding encoding);

}  // namespace fc
