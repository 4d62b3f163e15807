// Garbled files never crash a reader: each mutation of a valid file either still reads or
// gives an InputError. (A coverage-guided fuzzer would go further; this runs in every CI.)
#include <fstream>

#include <gtest/gtest.h>

#include "gpu/seed/seeding.h"
#include "master/io/field_file.h"
#include "master/io/input_error.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void fuzz(const char* fixture, bool lines) {
  const std::string good = slurp(test::data_file(fixture));
  ASSERT_FALSE(good.empty());
  const auto path = test::scratch_dir() / fixture;
  SplitMix64 rng{42};
  int rejected = 0;
  for (int round = 0; round < 300; ++round) {
    std::string bad = good;
    const int kind = int(rng.next() % 3);
    if (kind == 0) {  // flip a few bytes
      for (int k = 0; k < 1 + int(rng.next() % 4); ++k) bad[rng.next() % bad.size()] = char(rng.next());
    } else if (kind == 1) {  // truncate
      bad.resize(rng.next() % bad.size());
    } else {  // replace a digit with something else
      const std::size_t at = bad.find_first_of("0123456789", rng.next() % bad.size());
      if (at != std::string::npos) bad[at] = "x-9.e "[rng.next() % 6];
    }
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    try {
      if (lines) read_line_file(path);
      else read_field_file(path);
    } catch (const InputError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 100) << "most garbled files should be rejected";
}

TEST(ReaderFuzz, LegacyFieldAscii) { fuzz("field_legacy_ascii.vtk", false); }
TEST(ReaderFuzz, LegacyFieldBinary) { fuzz("field_legacy_binary.vtk", false); }
TEST(ReaderFuzz, VtiBinaryZlib) { fuzz("field_binary_zlib.vti", false); }
TEST(ReaderFuzz, VtiAppendedZlib) { fuzz("field_appended_zlib64.vti", false); }
TEST(ReaderFuzz, VtiAppendedRaw) { fuzz("field_appended_raw.vti", false); }
TEST(ReaderFuzz, VtiAscii) { fuzz("field_ascii.vti", false); }
TEST(ReaderFuzz, LegacyLinesAscii) { fuzz("lines_ascii.vtk", true); }
TEST(ReaderFuzz, LegacyLinesBinary) { fuzz("lines_binary.vtk", true); }

}  // namespace
}  // namespace fc
