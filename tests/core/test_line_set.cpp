#include <cmath>

#include <gtest/gtest.h>

#include "core/line_set.h"

namespace fc {
namespace {

LineSet two_lines() {
  LineSet s;
  const glm::vec3 a[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const glm::vec3 b[] = {{0, 1, 0}, {0, 2, 0}};
  append_line(s, a, 3);
  append_line(s, b, 2);
  return s;
}

TEST(LineSet, AppendBuildsOffsets) {
  const LineSet s = two_lines();
  EXPECT_EQ(s.line_count(), 2u);
  EXPECT_EQ(s.vertex_count(), 5u);
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_EQ(s.line_size(1), 2u);
  EXPECT_NO_THROW(validate(s));
}

TEST(LineSet, AttributeRangeNormalizesToUnitInterval) {
  LineSet s = two_lines();
  const Attribute& a = s.set_vertex_attribute("speed", {2, 4, 6, NAN, 10});
  EXPECT_EQ(a.min, 2.f);
  EXPECT_EQ(a.max, 10.f);
  EXPECT_FLOAT_EQ(a.normalized(1), 0.25f);
  EXPECT_FLOAT_EQ(a.normalized(4), 1.f);
  EXPECT_EQ(s.find_vertex_attribute("speed"), &a);
  EXPECT_EQ(s.find_vertex_attribute("nope"), nullptr);
}

TEST(LineSet, ValidateRejectsInconsistencies) {
  LineSet s = two_lines();
  s.vertex_attributes.push_back({"short", {1, 2}});
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = two_lines();
  s.offsets[1] = 6;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = two_lines();
  s.normals.resize(4);
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = two_lines();
  s.set_line_attribute("len", {1, 2});
  s.line_attributes.push_back({"len", {1, 2}});
  try {
    validate(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos);
  }
}

}  // namespace
}  // namespace fc
