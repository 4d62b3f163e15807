#pragma once
// VTK legacy files (the "# vtk DataFile Version" format), ASCII and BINARY (big-endian, as VTK
// writes it): STRUCTURED_POINTS vector fields and POLYDATA line sets.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/line_set.h"
#include "core/vector_field.h"

namespace fc {

struct FieldReadOptions {
  std::string array;  // point array to read; empty: the VECTORS array, else the first 3-component one
  bool allow_non_finite = false;  // NaN/Inf samples are an error unless allowed
};

// Throws InputError (file, line, what) for anything malformed.
VectorField read_vtk_structured_points(const std::filesystem::path& path, const FieldReadOptions& options = {});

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
