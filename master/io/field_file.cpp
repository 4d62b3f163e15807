#include "master/io/field_file.h"

#include "master/io/input_error.h"
#include "master/io/obj_lines.h"
#include "master/io/raw_field.h"
#include "master/io/vti.h"

namespace fc {

namespace {
std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}
}  // namespace

VectorField read_field_file(const std::filesystem::path& path, const FieldReadOptions& options, std::vector<std::string>* notes) {
  const std::string e = lower_extension(path);
  if (e == ".vtk") return read_vtk_structured_points(path, options, notes);
  if (e == ".vti") return read_vti(path, options, notes);
  if (e == ".json") return read_raw_field(path, options);
  throw InputError(path, "unknown vector-field format '" + e + "' (use .vtk, .vti or a .json raw header)");
}

std::vector<float> read_field_scalar(const std::filesystem::path& path, const std::string& name) {
  const std::string e = lower_extension(path);
  if (e == ".vtk") return read_vtk_point_scalar(path, name);
  if (e == ".vti") return read_vti_point_scalar(path, name);
  if (e == ".json") throw InputError(path, "a raw field holds one vector array: no point array named '" + name + "' (use a .vti or .vtk file for scalars)");
  throw InputError(path, "unknown vector-field format '" + e + "' (use .vtk, .vti or a .json raw header)");
}

void write_field_file(const std::filesystem::path& path, const VectorField& field) {
  const std::string e = lower_extension(path);
  if (e == ".vtk") return write_vtk_structured_points(path, field, VtkEncoding::Binary);
  if (e == ".vti") return write_vti(path, field);
  if (e == ".json") return write_raw_field(path, field);
  throw std::invalid_argument(path.string() + ": unknown vector-field format '" + e + "' (use .vtk, .vti or .json)");
}

LineSet read_line_file(const std::filesystem::path& path) {
  const std::string e = lower_extension(path);
  if (e == ".vtk") return read_vtk_polydata(path);
  if (e == ".obj") return read_obj_lines(path);
  throw InputError(path, "unknown line-set format '" + e + "' (use .vtk or .obj)");
}

}  // namespace fc
