#include <gtest/gtest.h>

#include "core/serialize.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

LineSet sample_lines() {
  LineSet s;
  const glm::vec3 a[] = {{0, 0, 0}, {1, 0, 0}, {2, 0.5f, 0}};
  append_line(s, a, 3);
  append_line(s, a, 2);
  s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 0, 0}};
  s.set_vertex_attribute("speed", {1, 2, 3, 4, 5});
  s.set_line_attribute("length", {2.1f, 1});
  return s;
}

void expect_error(const std::vector<std::byte>& bytes, const std::string& fragment) {
  try {
    deserialize_line_set(bytes);
    FAIL() << "accepted bytes that should fail with '" << fragment << "'";
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Serialize, LineSetRoundTrips) {
  const LineSet s = sample_lines();
  EXPECT_EQ(deserialize_line_set(serialize(s)), s);
}

TEST(Serialize, VectorFieldRoundTrips) {
  const VectorField f = abc_field({5, 4, 3});
  EXPECT_EQ(deserialize_vector_field(serialize(f)), f);
}

TEST(Serialize, CorruptionTruncationAndWrongTypeAreErrors) {
  const std::vector<std::byte> good = serialize(sample_lines());
  std::vector<std::byte> b = good;
  b[good.size() / 2] ^= std::byte{0x40};
  expect_error(b, "checksum mismatch");
  b = good;
  b.resize(good.size() - 3);
  expect_error(b, "truncated");
  b = good;
  b[4] = std::byte{9};  // version
  expect_error(b, "format version 9");
  expect_error(serialize(abc_field({2, 2, 2})), "wrong magic");
  expect_error({}, "shorter than the header");
}

TEST(Serialize, ChecksumDependsOnEveryByte) {
  std::vector<std::byte> a(37, std::byte{1});
  const auto h = checksum64(a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = std::byte{2};
    EXPECT_NE(checksum64(a), h) << "byte " << i;
    a[i] = std::byte{1};
  }
}

}  // namespace
}  // namespace fc
