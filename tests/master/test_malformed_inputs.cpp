// Each malformed input gets its own clear error naming the file (and line for text formats).
#include <fstream>
#include <functional>

#include <cmath>

#include <gtest/gtest.h>

#include "master/fields/analytic_fields.h"
#include "master/io/field_file.h"
#include "master/io/input_error.h"
#include "master/io/raw_field.h"
#include "master/io/seed_file.h"
#include "master/io/vti.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

std::filesystem::path write(const std::string& name, const std::string& content) { return test::scratch_file(name, content); }

void expect_input_error(const std::function<void()>& read, const std::filesystem::path& file,
                        const std::string& fragment) {
  try {
    read();
    FAIL() << "accepted; expected an error containing '" << fragment << "'";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.filename().string()), std::string::npos) << "error does not name the file: " << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
  }
}

const std::string kHeader = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n";

TEST(MalformedVtk, NonNumericTokenNamesTheLine) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nVECTORS v float\n0 0 0 0 0 0 0 0 0 0 0 0\n0 abc 0 0 0 0 0 0 0 0 0 0\n");
  expect_input_error([&] { read_field_file(p); }, p, ":9: expected v, got 'abc'");
}

TEST(MalformedVtk, WrongDims) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 2 2 2\nPOINT_DATA 9\nVECTORS v float\n");
  expect_input_error([&] { read_field_file(p); }, p, "POINT_DATA 9 does not match DIMENSIONS (8 points)");
  const auto q = write("g.vtk", kHeader + "DIMENSIONS 1 4 4\n");
  expect_input_error([&] { read_field_file(q); }, q, "at least 2 samples along each axis");
}

TEST(MalformedVtk, AbsurdSize) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 100000 100000 100000\n");
  expect_input_error([&] { read_field_file(p); }, p, "absurdly large");
}

TEST(MalformedVtk, TruncatedAsciiAndBinary) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nVECTORS v float\n1 2 3\n");
  expect_input_error([&] { read_field_file(p); }, p, ":8: file is truncated: v declares 24 values, the file has only 6 bytes left");
  std::string bin = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\nVECTORS v float\n";
  bin += std::string(50, '\0');
  const auto q = write("b.vtk", bin);
  expect_input_error([&] { read_field_file(q); }, q, "file is truncated: v declares 24 float values (96 bytes), only 50 left");
}

TEST(MalformedVtk, InfiniteSampleNamesTheTuple) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nVECTORS v float\n" + "0 0 0 0 0 0 0 inf 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0\n");
  expect_input_error([&] { read_field_file(p); }, p, ":7: array 'v' has an infinite value at tuple 2 (grid index 0,1,0)");
}

TEST(MalformedVtk, MissingVectorArray) {
  const auto p = write("f.vtk", kHeader + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3 4 5 6 7 8\n");
  expect_input_error([&] { read_field_file(p); }, p, "no 3-component point array (found: s(1))");
}

TEST(MalformedVtk, NotAVtkFileOrWrongDataset) {
  const auto p = write("f.vtk", "hello\n");
  expect_input_error([&] { read_field_file(p); }, p, ":1: not a VTK legacy file");
  const auto q = write("l.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n");
  expect_input_error([&] { read_field_file(q); }, q, "must be STRUCTURED_POINTS");
  expect_input_error([&] { read_field_file(test::scratch_dir() / "missing.vtk"); }, "missing.vtk", "cannot open");
}

TEST(MalformedVtk, PolydataIndexOutOfRange) {
  const auto p = write("l.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nLINES 1 3\n2 0 7\n");
  expect_input_error([&] { read_line_file(p); }, p, "LINES cell 0 refers to point 7, there are only 2");
}

std::string vti_with(const std::string& array) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 1 0 1 0 1\">\n"
         "<PointData Vectors=\"v\">\n" + array + "\n</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
}

TEST(MalformedVti, BadXmlNamesTheLine) {
  const auto p = write("f.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData>\n</VTKFile>\n");
  expect_input_error([&] { read_field_file(p); }, p, ":4: XML error");
}

TEST(MalformedVti, WrongValueCountAndNonNumbers) {
  const auto p = write("f.vti", vti_with("<DataArray type=\"Float32\" Name=\"v\" NumberOfComponents=\"3\" format=\"ascii\">1 2 3</DataArray>"));
  expect_input_error([&] { read_field_file(p); }, p, "array 'v' has 3 values, the extent needs 8 tuples x 3 = 24");
  const auto q = write("g.vti", vti_with("<DataArray type=\"Float32\" Name=\"v\" NumberOfComponents=\"3\" format=\"ascii\">1 x 3</DataArray>"));
  expect_input_error([&] { read_field_file(q); }, q, ":6: array 'v': 'x' is not a number");
}

TEST(MalformedVti, TruncatedAndCorruptBinary) {
  const auto dir = test::scratch_dir();
  VtiWriteOptions o;
  o.format = VtiFormat::Appended;
  write_vti(dir / "good.vti", uniform_field({3, 3, 3}), o);
  std::string text;
  {
    std::ifstream in(dir / "good.vti", std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t mark = text.find('_', text.find("<AppendedData"));
  std::string truncated = text.substr(0, mark + 40);
  const auto p = write("t.vti", truncated);
  expect_input_error([&] { read_field_file(p); }, p, "data is truncated");
  std::string corrupt = text;
  for (std::size_t i = mark + 1 + 32; i < mark + 60; ++i) corrupt[i] = char(0x5a);  // inside the zlib stream
  const auto q = write("c.vti", corrupt);
  expect_input_error([&] { read_field_file(q); }, q, "zlib block 0 is corrupt");
}

TEST(MalformedVti, WrongTypeAndMissingArray) {
  const auto p = write("f.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"></VTKFile>\n");
  expect_input_error([&] { read_field_file(p); }, p, "expected ImageData");
  FieldReadOptions o;
  o.array = "w";
  expect_input_error([&] { read_field_file(test::data_file("field_ascii.vti"), o); }, "field_ascii.vti",
                     "no point array named 'w' (found: pressure(1), velocity(3))");
}

TEST(MalformedRaw, JsonPathsAndDataSize) {
  const auto p = write("f.json", "{\"dims\": [2, 2], \"data\": \"f.raw\"}");
  expect_input_error([&] { read_raw_field(p); }, p, "/dims: must be an array of 3 integers");
  const auto q = write("g.json", "{\"dims\": [2, 2, 2], \"data\": \"g.raw\", \"spacing\": [1, 0, 1]}");
  expect_input_error([&] { read_raw_field(q); }, q, "/spacing/1: must be positive");
  const auto r = write("h.json", "{\"dims\": [2, 2, 2],\n \"data\": \"h.raw\",\n oops}");
  expect_input_error([&] { read_raw_field(r); }, r, ":3: invalid JSON");
  const auto s = write("k.json", "{\"dims\": [2, 2, 2], \"data\": \"k.raw\"}");
  write("k.raw", std::string(95, '\0'));
  expect_input_error([&] { read_raw_field(s); }, "k.raw", "95 bytes, but dims 2x2x2 of float32 x 3 need 96 (truncated?)");
  const auto u = write("u.json", "{\"dims\": [2, 2, 2], \"data\": \"u.raw\", \"colour\": 1}");
  expect_input_error([&] { read_raw_field(u); }, u, "/colour: unknown key");
}

TEST(MalformedRaw, InfiniteSample) {
  const auto s = write("n.json", "{\"dims\": [2, 2, 2], \"data\": \"n.raw\"}");
  std::vector<float> v(24, 0.f);
  v[7] = INFINITY;
  write("n.raw", std::string(reinterpret_cast<const char*>(v.data()), 96));
  expect_input_error([&] { read_raw_field(s); }, "n.raw", "has an infinite value at tuple 2");
}

TEST(MalformedText, ObjAndSeedFilesNameTheLine) {
  const auto p = write("l.obj", "v 0 0 0\nv 1 0 0\nl 1 2\nl 1 9\n");
  expect_input_error([&] { read_line_file(p); }, p, ":4: vertex index 9 is out of range (2 vertices)");
  const auto q = write("l2.obj", "v 0 zero 0\n");
  expect_input_error([&] { read_line_file(q); }, q, ":1: 'zero' is not a number");
  const auto s = write("s.txt", "# seeds\n0 0 0\n1, 2, x\n");
  expect_input_error([&] { read_seed_file(s); }, s, ":3: 'x' is not a number");
  const auto t = write("t.txt", "0 0\n");
  expect_input_error([&] { read_seed_file(t); }, t, ":1: a seed needs 3 coordinates, got 2");
  expect_input_error([&] { read_field_file(write("f.nc", "")); }, "f.nc", "unknown vector-field format '.nc'");
}

}  // namespace
}  // namespace fc
