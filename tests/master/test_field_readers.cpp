#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "master/fields/analytic_fields.h"
#include "master/io/field_file.h"
#include "master/io/raw_field.h"
#include "master/io/vti.h"
#include "master/io/vtk_legacy.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

// A small field with values that are not round in binary, so text formats must round-trip
// floats exactly.
VectorField odd_field() {
  VectorField f = sample_field({4, 3, 5}, Box{{0.1f, -2, 3}, {1.3f, 0.5f, 4.7f}},
                               [](glm::vec3 p) { return glm::vec3(std::sin(p.x * 7.1f), p.y / 3.f, 1e-7f * p.z); });
  return f;
}

TEST(FieldRoundTrip, VtkLegacyAsciiAndBinary) {
  const auto dir = test::scratch_dir();
  const VectorField f = odd_field();
  for (VtkEncoding e : {VtkEncoding::Ascii, VtkEncoding::Binary}) {
    write_vtk_structured_points(dir / "f.vtk", f, e);
    EXPECT_EQ(read_vtk_structured_points(dir / "f.vtk"), f);
  }
}

TEST(FieldRoundTrip, VtiEveryEncoding) {
  const auto dir = test::scratch_dir();
  const VectorField f = odd_field();
  for (VtiFormat format : {VtiFormat::Ascii, VtiFormat::Binary, VtiFormat::Appended})
    for (bool zlib : {false, true})
      for (bool h64 : {false, true}) {
        VtiWriteOptions o;
        o.format = format;
        o.zlib = zlib;
        o.header64 = h64;
        o.block_size = 100;  // several blocks
        write_vti(dir / "f.vti", f, o);
        EXPECT_EQ(read_vti(dir / "f.vti"), f) << int(format) << zlib << h64;
      }
}

TEST(FieldRoundTrip, RawWithJsonHeader) {
  const auto dir = test::scratch_dir();
  const VectorField f = odd_field();
  write_raw_field(dir / "f.json", f);
  EXPECT_TRUE(std::filesystem::exists(dir / "f.raw"));
  EXPECT_EQ(read_raw_field(dir / "f.json"), f);
  EXPECT_EQ(read_field_file(dir / "f.json"), f);
}

// The fixtures were written by VTK 9.1 (tests/data/make_vtk_fixtures.py).
void expect_fixture_field(const VectorField& f) {
  EXPECT_EQ(f.dims, glm::ivec3(4, 3, 2));
  EXPECT_EQ(f.origin, glm::vec3(1, 2, 3));
  EXPECT_EQ(f.spacing, glm::vec3(0.5f, 0.25f, 2));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        ASSERT_EQ(f.samples[std::size_t(i + 4 * (j + 3 * k))], glm::vec3(float(i + 10 * j + 100 * k), float(-i), 0.5f * float(k)));
}

TEST(VtkFixtures, FilesWrittenByVtkRead) {
  for (const char* name : {"field_legacy_ascii.vtk", "field_legacy_binary.vtk", "field_ascii.vti", "field_binary.vti",
                           "field_binary_zlib.vti", "field_appended_zlib64.vti", "field_appended_raw.vti"}) {
    SCOPED_TRACE(name);
    expect_fixture_field(read_field_file(test::data_file(name)));
  }
}

TEST(VtkFixtures, ArrayCanBeChosenByName) {
  FieldReadOptions o;
  o.array = "pressure";
  try {
    read_field_file(test::data_file("field_binary_zlib.vti"), o);
    FAIL() << "a 1-component array was accepted as a vector field";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 components"), std::string::npos) << e.what();
  }
  o.array = "velocity";
  expect_fixture_field(read_field_file(test::data_file("field_legacy_binary.vtk"), o));
}

// A field file's one-component point array, for the implicit flow's mean along paths: VTK's
// fixtures hold "pressure" = 7 beside the velocity; every encoding of .vti gives the values
// written; a wrong name lists the arrays, a vector array and a raw field are refused.
TEST(FieldScalars, APointArrayIsReadByName) {
  for (const char* name : {"field_legacy_ascii.vtk", "field_legacy_binary.vtk", "field_ascii.vti", "field_binary.vti",
                           "field_binary_zlib.vti", "field_appended_zlib64.vti", "field_appended_raw.vti"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(read_field_scalar(test::data_file(name), "pressure"), std::vector<float>(24, 7.f));
    auto error_of = [&](const char* array) {
      try {
        read_field_scalar(test::data_file(name), array);
      } catch (const std::runtime_error& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    EXPECT_NE(error_of("density").find("no point array named 'density' (found: "), std::string::npos) << error_of("density");
    EXPECT_NE(error_of("density").find("pressure"), std::string::npos);
    EXPECT_NE(error_of("velocity").find("array 'velocity' has 3 components; a scalar has 1"), std::string::npos) << error_of("velocity");
  }
  const auto dir = test::scratch_dir();
  const VectorField f = odd_field();
  std::vector<float> density(f.samples.size());
  for (std::size_t i = 0; i < density.size(); ++i) density[i] = 0.1f * float(i) - 1.3f;
  for (VtiFormat format : {VtiFormat::Ascii, VtiFormat::Binary, VtiFormat::Appended}) {
    VtiWriteOptions o;
    o.format = format;
    write_vti_arrays(dir / "scalar.vti", {f.dims, f.origin, f.spacing},
                     {{"velocity", VtiType::Float32, 3, f.samples.data(), f.samples.size() * sizeof(glm::vec3)},
                      {"density", VtiType::Float32, 1, density.data(), density.size() * sizeof(float)}},
                     o);
    EXPECT_EQ(read_field_scalar(dir / "scalar.vti", "density"), density);
  }
  write_raw_field(dir / "raw.json", f);
  try {
    read_field_scalar(dir / "raw.json", "density");
    FAIL() << "a raw field gave a scalar";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a raw field holds one vector array"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
