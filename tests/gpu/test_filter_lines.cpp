#include <algorithm>

#include <gtest/gtest.h>

#include "gpu/filter/filter_lines.h"

namespace fc {
namespace {

LineSet lines_of_lengths(std::initializer_list<int> sizes) {
  LineSet s;
  float x = 0;
  for (int n : sizes) {
    std::vector<glm::vec3> p;
    for (int i = 0; i < n; ++i) p.push_back({x++, 0, 0});
    append_line(s, p.data(), p.size());
  }
  std::vector<float> id(s.vertex_count()), len;
  for (std::size_t i = 0; i < id.size(); ++i) id[i] = float(i);
  for (int n : sizes) len.push_back(float(n - 1));
  s.set_vertex_attribute("id", id);
  s.set_line_attribute("length", len);
  return s;
}

TEST(FilterLines, KeepsPassingLinesDenseAndInOrder) {
  const Backend b = Backend::cpu(2);
  const LineSet in = lines_of_lengths({2, 5, 3, 6, 2});
  const FilterResult r = filter_lines(in, {parse_line_filter("length>=2"), parse_line_filter("length < 5")}, b);
  EXPECT_EQ(r.kept, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(r.lines.offsets, (std::vector<std::uint32_t>{0, 5, 8}));
  EXPECT_EQ(r.lines.find_vertex_attribute("id")->values, (std::vector<float>{2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(r.lines.find_line_attribute("length")->values, (std::vector<float>{4, 2}));
  EXPECT_EQ(r.lines.positions[5], glm::vec3(7, 0, 0));
  EXPECT_NO_THROW(validate(r.lines));
}

// Focus + context: a filter and its complement split the lines, every line on exactly one side,
// the boundary value included on one side only.
TEST(FilterLines, ComplementKeepsExactlyWhatTheFilterDrops) {
  const Backend b = Backend::cpu(1);
  const LineSet in = lines_of_lengths({2, 5, 3, 6, 2});  // lengths 1, 4, 2, 5, 1
  for (const char* text : {"length>=4", "length>4", "length<2", "length<=2"}) {
    const LineFilter f = parse_line_filter(text);
    std::vector<std::uint32_t> all = filter_lines(in, {f}, b).kept;
    const std::vector<std::uint32_t> rest = filter_lines(in, {complement(f)}, b).kept;
    all.insert(all.end(), rest.begin(), rest.end());
    std::sort(all.begin(), all.end());
    EXPECT_EQ(all, (std::vector<std::uint32_t>{0, 1, 2, 3, 4})) << text;
  }
}

TEST(FilterLines, ParsesOperatorsAndRejectsNonsense) {
  EXPECT_EQ(parse_line_filter("curvature_mean <= 0.5"), (LineFilter{"curvature_mean", Compare::LessEqual, 0.5f}));
  EXPECT_EQ(parse_line_filter("length>3"), (LineFilter{"length", Compare::Greater, 3.f}));
  EXPECT_THROW(parse_line_filter("length=3"), std::invalid_argument);
  EXPECT_THROW(parse_line_filter(">3"), std::invalid_argument);
  EXPECT_THROW(parse_line_filter("length>three"), std::invalid_argument);
}

TEST(FilterLines, UnknownAttributeNamesTheKnownOnes) {
  const Backend b = Backend::cpu(1);
  try {
    filter_lines(lines_of_lengths({2}), {parse_line_filter("torsion_max<1")}, b);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("have: length"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
