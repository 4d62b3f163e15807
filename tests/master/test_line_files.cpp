#include <fstream>

#include <gtest/gtest.h>

#include "master/io/field_file.h"
#include "master/io/obj_lines.h"
#include "master/io/seed_file.h"
#include "master/io/vtk_legacy.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

LineSet sample_lines() {
  LineSet s;
  const glm::vec3 a[] = {{0, 0, 0}, {1, 0.1f, 0}, {2, 0.5f, 1e-3f}};
  append_line(s, a, 3);
  append_line(s, a + 1, 2);
  s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 0, 0}};
  s.set_vertex_attribute("speed", {1, 2.5f, 3, 4, 5});
  s.set_vertex_attribute("t", {0, 0.5f, 1, 0, 1});
  s.set_line_attribute("length", {2.1f, 1.f / 3});
  return s;
}

TEST(LineRoundTrip, VtkPolydataAsciiAndBinaryKeepEveryAttribute) {
  const auto dir = test::scratch_dir();
  const LineSet s = sample_lines();
  for (VtkEncoding e : {VtkEncoding::Ascii, VtkEncoding::Binary}) {
    write_vtk_polydata(dir / "l.vtk", s, e);
    EXPECT_EQ(read_vtk_polydata(dir / "l.vtk"), s);
  }
}

TEST(LineFixtures, PolydataWrittenByVtkReads) {
  for (const char* name : {"lines_ascii.vtk", "lines_binary.vtk"}) {
    SCOPED_TRACE(name);
    const LineSet s = read_line_file(test::data_file(name));
    EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
    EXPECT_EQ(s.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(s.positions[4], glm::vec3(6, 5, 5));
    EXPECT_EQ(s.find_vertex_attribute("speed")->values, (std::vector<float>{0.5f, 1.5f, 2.5f, 3.5f, 4.5f}));
    EXPECT_EQ(s.find_line_attribute("id")->values, (std::vector<float>{10, 20}));
  }
}

TEST(LineFiles, ObjLinesWithRelativeIndices) {
  const auto dir = test::scratch_dir();
  std::ofstream(dir / "l.obj") << "# lines\nv 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\nv 5 5 5\nl -2 -1\nf 1 2 3\n";
  const LineSet s = read_line_file(dir / "l.obj");
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_EQ(s.positions[3], glm::vec3(1, 1, 0));
  EXPECT_EQ(s.positions[4], glm::vec3(5, 5, 5));
}

TEST(SeedFiles, RoundTrip) {
  const auto dir = test::scratch_dir();
  const std::vector<glm::vec3> seeds{{0.1f, 0.2f, 0.3f}, {-1e-5f, 3, 1.f / 3}};
  write_seed_file(dir / "s.txt", seeds);
  EXPECT_EQ(read_seed_file(dir / "s.txt"), seeds);
}

TEST(AtomicWrites, AFailedWriteLeavesTheOldFile) {
  const auto dir = test::scratch_dir();
  write_vtk_polydata(dir / "l.vtk", sample_lines(), VtkEncoding::Ascii);
  LineSet bad = sample_lines();
  bad.offsets[1] = 99;  // invalid: the writer refuses before touching the file
  EXPECT_THROW(write_vtk_polydata(dir / "l.vtk", bad, VtkEncoding::Ascii), std::invalid_argument);
  EXPECT_EQ(read_vtk_polydata(dir / "l.vtk"), sample_lines());
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "l.vtk");
}

}  // namespace
}  // namespace fc
