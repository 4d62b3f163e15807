// Inputs that once crashed, exhausted memory or were silently accepted: each now ends in a
// clear error naming the file (and line or JSON path), or reads correctly.
#include <cmath>
#include <fstream>
#include <functional>
#include <thread>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/display.h"
#include "config/input_config.h"
#include "gpu/seed/seeding.h"
#include "master/io/field_file.h"
#include "master/io/field_samples.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/io/raw_field.h"
#include "master/io/vti.h"
#include "master/scene_file.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

std::filesystem::path write(const std::string& name, const std::string& content) { return test::scratch_file(name, content); }

// The error names the file and holds `fragment`.
template <class Error = InputError>
void expect_error(const std::function<void()>& read, const std::string& file, const std::string& fragment) {
  try {
    read();
    FAIL() << "accepted; expected an error containing '" << fragment << "'";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << "error does not name " << file << ": " << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
  }
}

const std::string kPoints = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n";

// --- Non-finite grid geometry -------------------------------------------------------------

TEST(HostileInputs, NonFiniteOriginOrSpacingIsRefused) {
  const std::string data = "POINT_DATA 8\nVECTORS v float\n" + std::string(24 * 2, ' ') + "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
  const auto p = write("o.vtk", kPoints + "DIMENSIONS 2 2 2\nORIGIN nan 0 0\n" + data);
  expect_error([&] { read_field_file(p); }, "o.vtk", "ORIGIN: 'nan' is not finite");
  const auto q = write("s.vtk", kPoints + "DIMENSIONS 2 2 2\nSPACING 1 inf 1\n" + data);
  expect_error([&] { read_field_file(q); }, "s.vtk", "SPACING: 'inf' is not finite");
  const auto r = write("o.vti",
                       "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 nan 0\" Spacing=\"1 1 1\">"
                       "<Piece Extent=\"0 1 0 1 0 1\"><PointData/></Piece></ImageData></VTKFile>");
  expect_error([&] { read_field_file(r); }, "o.vti", "Origin must be finite");
  const auto j = write("o.json", "{\"dims\": [2, 2, 2], \"data\": \"o.raw\", \"origin\": [0, 1e39, 0]}");
  expect_error([&] { read_raw_field(j); }, "o.json", "/origin/1: must be finite");
}

// --- Sizes that overflow ------------------------------------------------------------------

TEST(HostileInputs, DimensionsWhoseProductWrapsAreRefused) {
  // (2^62 + 5) * 2 * 2 = 2^64 + 20: wraps to 20 in 64 bits.
  const auto p = write("w.vtk", kPoints + "DIMENSIONS 4611686018427387909 2 2\nPOINT_DATA 20\nVECTORS v float\n");
  expect_error([&] { read_field_file(p); }, "w.vtk", "DIMENSIONS 4611686018427387909 2 2 is absurdly large (over 2^64 samples");
  // 2^32 * 2^32 * 2 wraps to 0.
  const auto q = write("z.vtk", kPoints + "DIMENSIONS 4294967296 4294967296 2\nPOINT_DATA 0\n");
  expect_error([&] { read_field_file(q); }, "z.vtk", "is absurdly large");
  // Fits in 64 bits but not in the kernels' 32-bit sample index.
  const auto r = write("b.vtk", kPoints + "DIMENSIONS 65536 65536 2\n");
  expect_error([&] { read_field_file(r); }, "b.vtk", "(8589934592 samples; at most 2147483647)");
}

TEST(HostileInputs, VtiExtentNearIntMaxIsRefused) {
  auto vti = [](const std::string& extent) {
    return "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"" + extent + "\" Spacing=\"1 1 1\"><Piece Extent=\"" + extent +
           "\"><PointData/></Piece></ImageData></VTKFile>";
  };
  const auto p = write("e.vti", vti("-2147483648 2147483647 0 1 0 1"));
  expect_error([&] { read_field_file(p); }, "e.vti", "extent 4294967296x2x2 is absurdly large");
  const auto q = write("f.vti", vti("0 2147483647 0 2147483647 0 1"));
  expect_error([&] { read_field_file(q); }, "f.vti", "is absurdly large");
}

std::string le64(std::uint64_t v) { return std::string(reinterpret_cast<const char*>(&v), 8); }

TEST(HostileInputs, ZlibBlocksClaimingMoreThanTheyCanHoldAreRefusedBeforeAllocating) {
  // 1024 x 1024 x 342 samples x 12 bytes = 4.3 GB, claimed by one block of 10 bytes.
  const std::uint64_t total = 1024ull * 1024 * 342 * 12;
  const std::string appended = le64(1) + le64(total) + le64(0) + le64(10) + std::string(10, 'x');
  const std::string head =
      "<VTKFile type=\"ImageData\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"><ImageData WholeExtent=\"0 1023 0 1023 0 341\">"
      "<Piece Extent=\"0 1023 0 1023 0 341\"><PointData><DataArray type=\"Float32\" Name=\"v\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>"
      "</PointData></Piece></ImageData><AppendedData encoding=\"raw\">_";
  const auto p = write("z.vti", head + appended + "</AppendedData></VTKFile>");
  expect_error([&] { read_field_file(p); }, "z.vti", "10 compressed bytes cannot hold the 4303355904 bytes");
  // A short ascii array for a huge extent: counted, not reserved.
  const auto q = write("a.vti",
                       "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1023 0 1023 0 341\"><Piece Extent=\"0 1023 0 1023 0 341\"><PointData>"
                       "<DataArray type=\"Float32\" Name=\"v\" NumberOfComponents=\"3\" format=\"ascii\">1 2 3</DataArray></PointData></Piece></ImageData></VTKFile>");
  expect_error([&] { read_field_file(q); }, "a.vti", "array 'v' has 3 values, the extent needs 358612992 tuples");
}

// --- VTK 5 line cells ---------------------------------------------------------------------

const std::string kPolydata5 = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 1 1 0\n";

TEST(HostileInputs, Vtk5OffsetsMustStartAtZeroAndNeverDecrease) {
  const auto ok = write("ok.vtk", kPolydata5 + "LINES 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  const LineSet s = read_line_file(ok);
  ASSERT_EQ(s.line_count(), 1u);
  EXPECT_EQ(s.positions[2], glm::vec3(1, 1, 0));
  const auto neg = write("neg.vtk", kPolydata5 + "LINES 2 3\nOFFSETS vtktypeint64\n-5 3\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  expect_error([&] { read_line_file(neg); }, "neg.vtk", "LINES OFFSETS[0]: -5 is not a point index");
  const auto down = write("down.vtk", kPolydata5 + "LINES 3 3\nOFFSETS vtktypeint64\n0 3 1\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  expect_error([&] { read_line_file(down); }, "down.vtk", "LINES OFFSETS[2] = 1 is below the offset before it");
  const auto past = write("past.vtk", kPolydata5 + "LINES 2 3\nOFFSETS vtktypeint64\n0 9\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  expect_error([&] { read_line_file(past); }, "past.vtk", "LINES OFFSETS[1] = 9 lies beyond the 3 CONNECTIVITY entries");
}

TEST(HostileInputs, PointIndicesMustBeWholeAndInRange) {
  const std::string v3 = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 1 1 0\n";
  const auto big = write("big.vtk", v3 + "LINES 1 3\n2 0 1e20\n");
  expect_error([&] { read_line_file(big); }, "big.vtk", "LINES: cell 0 point 1: 1e+20 is not a point index");
  const auto frac = write("frac.vtk", v3 + "LINES 1 3\n2 0 2.7\n");
  expect_error([&] { read_line_file(frac); }, "frac.vtk", "2.7 is not a point index");
  const auto count = write("count.vtk", v3 + "LINES 1 3\n-2 0 1\n");
  expect_error([&] { read_line_file(count); }, "count.vtk", "the point count of cell 0: -2 is not a point index");
  const auto v5 = write("v5.vtk", kPolydata5 + "LINES 2 2\nOFFSETS vtktypeint64\n0 2\nCONNECTIVITY vtktypeint64\n0 2.5\n");
  expect_error([&] { read_line_file(v5); }, "v5.vtk", "LINES CONNECTIVITY[1]: 2.5 is not a point index");
}

// --- Files that are not files ------------------------------------------------------------

TEST(HostileInputs, AFolderOrAPipeIsRefusedWithoutHangingOrAllocating) {
  const auto dir = test::scratch_dir() / "a_folder.vtk";
  std::filesystem::create_directories(dir);
  expect_error([&] { read_field_file(dir); }, "a_folder.vtk", "is a folder, not a file");
  const auto j = write("d.json", "{\"dims\": [2, 2, 2], \"data\": \"raw_folder\"}");
  std::filesystem::create_directories(test::scratch_dir() / "raw_folder");
  expect_error([&] { read_raw_field(j); }, "raw_folder", "is a folder, not a file");
  const auto fifo = test::scratch_dir() / "fifo.vti";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error([&] { read_file(fifo); }, "fifo.vti", "is not a regular file");
}

TEST(HostileInputs, JsonNumbersOutOfRangeNameTheFile) {
  const auto p = write("big.json", "{\"dims\": [2, 2, 2], \"data\": \"big.raw\", \"spacing\": [1e999, 1, 1]}");
  expect_error([&] { read_raw_field(p); }, "big.json", "invalid JSON");
  const auto s = write("big_scene.json", "{\"render\": {\"sigma\": 1e999}}");
  expect_error([&] { read_scene_file(s); }, "big_scene.json", "invalid JSON");
  const auto d = write("big_display.json", "{\"screens\": {\"s\": {\"bottom_left\": [1e999, 0, 0]}}}");
  expect_error<ConfigError>([&] { load_display(d.string()); }, "big_display.json", "invalid JSON");
}

// --- NaN is a mask ------------------------------------------------------------------------

TEST(HostileInputs, NanVectorsAreMaskedOrZeroAndCounted) {
  const auto p = write("n.vtk", kPoints + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nVECTORS v float\n0 0 0 1 0 0 nan 0 0 1 0 0\n1 0 0 1 0 0 1 0 0 0 0 nan\n");
  const VectorField f = read_field_file(p);
  EXPECT_EQ(nan_sample_count(f), 2u);
  EXPECT_TRUE(std::isnan(f.samples[2].y) && std::isnan(f.samples[2].z)) << "a sample with one NaN component is masked whole";
  EXPECT_EQ(f.samples[1], glm::vec3(1, 0, 0));
  FieldReadOptions zero;
  zero.nan_as_zero = true;
  const VectorField g = read_field_file(p, zero);
  EXPECT_EQ(nan_sample_count(g), 0u);
  EXPECT_EQ(g.samples[2], glm::vec3(0));
  EXPECT_EQ(g.samples[7], glm::vec3(0));
  // The same in raw files.
  const auto h = write("n.json", "{\"dims\": [2, 2, 2], \"data\": \"n.raw\"}");
  std::vector<float> v(24, 1.f);
  v[7] = NAN;
  write("n.raw", std::string(reinterpret_cast<const char*>(v.data()), 96));
  EXPECT_EQ(nan_sample_count(read_raw_field(h)), 1u);
}

// --- Cell data ----------------------------------------------------------------------------

TEST(HostileInputs, CellDataIsAveragedToThePoints) {
  // A 3 x 2 x 2 grid has two cells along x: (1, 0, 0) and (3, 0, 0).
  const auto p = write("c.vti",
                       "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 1\" Spacing=\"1 1 1\"><Piece Extent=\"0 2 0 1 0 1\">"
                       "<CellData Vectors=\"u\"><DataArray type=\"Float32\" Name=\"u\" NumberOfComponents=\"3\" format=\"ascii\">1 0 0 3 0 0</DataArray>"
                       "</CellData></Piece></ImageData></VTKFile>");
  std::vector<std::string> notes;
  const VectorField f = read_vti(p, {}, &notes);
  ASSERT_EQ(f.samples.size(), 12u);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y) {
      const std::size_t row = std::size_t(3 * (y + 2 * z));
      EXPECT_EQ(f.samples[row + 0], glm::vec3(1, 0, 0));
      EXPECT_EQ(f.samples[row + 1], glm::vec3(2, 0, 0)) << "the middle point is the mean of both cells";
      EXPECT_EQ(f.samples[row + 2], glm::vec3(3, 0, 0));
    }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cell array 'u' converted to point data"), std::string::npos) << notes[0];
  // The legacy format the same way; a cell count that does not fit the grid is an error.
  const auto q = write("c.vtk", kPoints + "DIMENSIONS 3 2 2\nCELL_DATA 2\nVECTORS u float\n1 0 0 3 0 0\n");
  const VectorField g = read_field_file(q);
  EXPECT_EQ(g.samples[1], glm::vec3(2, 0, 0));
  const auto r = write("bad_cells.vtk", kPoints + "DIMENSIONS 3 2 2\nCELL_DATA 3\nVECTORS u float\n1 0 0 3 0 0 5 0 0\n");
  expect_error([&] { read_field_file(r); }, "bad_cells.vtk", "CELL_DATA 3 does not match DIMENSIONS (2 cells)");
  // A file with only scalars says what it holds.
  const auto s = write("s.vti",
                       "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 1 0 1\"><Piece Extent=\"0 2 0 1 0 1\">"
                       "<CellData><DataArray type=\"Float32\" Name=\"p\" format=\"ascii\">1 2</DataArray></CellData></Piece></ImageData></VTKFile>");
  expect_error([&] { read_vti(s); }, "s.vti", "no 3-component point array (found: no point arrays; cell arrays: p(1))");
}

// --- Seeding ------------------------------------------------------------------------------

void expect_seeds_inside(const Box& box, std::size_t n) {
  const std::vector<glm::vec3> seeds = seed_stratified(box, n, 5);
  ASSERT_EQ(seeds.size(), n);
  for (const glm::vec3& p : seeds) {
    ASSERT_TRUE(glm::all(glm::greaterThanEqual(p, box.lower)) && glm::all(glm::lessThanEqual(p, box.upper)))
        << p.x << " " << p.y << " " << p.z << " outside the box";
  }
}

TEST(HostileInputs, SeedingWorksInThinFlatAndPointBoxes) {
  expect_seeds_inside(Box{{0, 0, 0}, {0.01f, 1, 0.01f}}, 1000);   // --seed-box 0,0,0,0.01,1,0.01
  expect_seeds_inside(Box{{0, 0, 0}, {1, 99, 1}}, 1000);          // SPACING 1 100 1 on a 2x2x2 grid
  expect_seeds_inside(Box{{0, 0, 0.5f}, {1, 1, 0.5f}}, 500);      // a plane region
  expect_seeds_inside(Box{{2, 2, 2}, {2, 2, 2}}, 10);              // a point
  expect_seeds_inside(Box{{0, 0, 0}, {1e-7f, 1e-7f, 1e4f}}, 333);  // a needle
  // Spread evenly over the strata there are: no stratum gets more than one more than another.
  const Box flat{{0, 0, 0}, {1, 1, 0}};
  const glm::ivec3 k = stratified_grid(flat, 100);
  EXPECT_EQ(k.z, 1);
  EXPECT_EQ(k.x * k.y, 100);
  EXPECT_THROW(seed_stratified(Box{{NAN, 0, 0}, {1, 1, 1}}, 10, 1), std::invalid_argument);
}

// --- Display files ------------------------------------------------------------------------

TEST(HostileInputs, DisplaysRefuseTooManyWindowsPerNodeAndTooManyButtons) {
  nlohmann::json wall = {{"wall", {{"rows", 10}, {"columns", 10}, {"tile_resolution", {64, 36}}}}};
  try {
    parse_display(wall);
    FAIL() << "100 windows on one node accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/wall/nodes");
    EXPECT_NE(std::string(e.what()).find("node 0 drives more than 64 windows"), std::string::npos) << e.what();
  }
  wall["wall"]["nodes"] = 2;
  EXPECT_EQ(parse_display(wall).windows.size(), 100u);
  // The watchdog's timeouts: the first frame waits longer; out-of-range values name their path.
  wall["frame_timeout"] = 2.5;
  const Display timed = parse_display(wall);
  EXPECT_FLOAT_EQ(timed.frame_timeout, 2.5f);
  EXPECT_FLOAT_EQ(timed.first_frame_timeout(), 120.f);
  EXPECT_TRUE(timed.wall->exact_tiles);
  wall["frame_timeout"] = 0;
  try {
    parse_display(wall);
    FAIL() << "a frame timeout of 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/frame_timeout");
  }
  wall.erase("frame_timeout");
  nlohmann::json pad = {{"vendor", 1}, {"product", 2}, {"report_size", 8}, {"buttons", nlohmann::json::array()}};
  for (int b = 0; b < 40; ++b) pad["buttons"].push_back({{"byte", b % 8}, {"bit", b % 8}, {"role", "grab"}});
  try {
    parse_input_config({{"gamepad", pad}}, "/input");
    FAIL() << "40 buttons accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/input/gamepad/buttons");
  }
  nlohmann::json axis = {{"vendor", 1}, {"product", 2}, {"axes", {{{"byte", 0}, {"bits", 40}, {"role", "tx"}}}}};
  try {
    parse_input_config({{"gamepad", axis}}, "/input");
    FAIL() << "a 40-bit axis accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/input/gamepad/axes/0/bits");
  }
  nlohmann::json far = {{"screens", {{"s", {{"bottom_left", {0, 0, 0}}, {"bottom_right", {1, 0, 0}}, {"top_left", {0, 1, 0}}}}}},
                        {"windows", {{{"position", {1e30, 0}}, {"channels", {{{"screen", "s"}}}}}}}};
  try {
    parse_display(far);
    FAIL() << "a window at 1e30 pixels accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/windows/0/position/0");
  }
}

}  // namespace
}  // namespace fc
