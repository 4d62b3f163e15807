#include <cmath>

#include <gtest/gtest.h>

#include "core/inflow_texture.h"

namespace fc {
namespace {

// A texture with something in every texel, so a change anywhere shows.
InflowTexture busy(int w = 32, int h = 16) {
  InflowTexture t = inflow_pattern("checker", w, h, glm::vec4(0.2f, 0.4f, 0.6f, 0.5f), 4);
  for (glm::vec4& x : t.texels)
    if (x.a == 0.f) x = glm::vec4(0.9f, 0.1f, 0.1f, 0.25f);
  return t;
}

BrushStroke stroke(PaintMode mode) {
  BrushStroke s;
  s.points = {{0.2f, 0.3f}, {0.7f, 0.6f}};
  s.radius = 0.08f;
  s.colour = {0.f, 1.f, 0.f, 0.6f};
  s.mode = mode;
  s.fade = 0.5f;
  return s;
}

// Counts the texels under the brush, and checks every other one against `outside`.
template <class Outside, class Inside>
std::size_t check_texels(const InflowTexture& before, const InflowTexture& after, const BrushStroke& s, Outside outside, Inside inside) {
  std::size_t under = 0;
  for (int j = 0; j < before.height; ++j)
    for (int i = 0; i < before.width; ++i) {
      SCOPED_TRACE(std::to_string(i) + ", " + std::to_string(j));
      if (under_brush(before, s, i, j)) {
        ++under;
        inside(before.at(i, j), after.at(i, j));
      } else {
        outside(before.at(i, j), after.at(i, j));
      }
    }
  return under;
}

TEST(InflowTexture, AddChangesExactlyTheTexelsUnderTheBrushByCompositingOver) {
  const InflowTexture before = busy();
  InflowTexture after = before;
  const BrushStroke s = stroke(PaintMode::Add);
  apply_stroke(after, s);
  const std::size_t under = check_texels(
      before, after, s, [](glm::vec4 b, glm::vec4 a) { EXPECT_EQ(a, b); },
      [&](glm::vec4 b, glm::vec4 a) {
        const float alpha = 0.6f + b.a * 0.4f;
        EXPECT_FLOAT_EQ(a.a, alpha);
        EXPECT_NEAR(a.g, (1.f * 0.6f + b.g * b.a * 0.4f) / alpha, 1e-6f);
        EXPECT_NEAR(a.r, b.r * b.a * 0.4f / alpha, 1e-6f);
      });
  // The brush's capsule, radius r around a segment of length L, has the area 2 r L + pi r^2:
  // 0.1134 of the (u, v) square, 58 texels of 1/32 x 1/16.
  const double area = 2.0 * 0.08 * std::hypot(0.5, 0.3) + 3.14159265 * 0.08 * 0.08;
  EXPECT_NEAR(double(under), area * 32 * 16, 4.0);
}

TEST(InflowTexture, EraseLowersOnlyTheOpacityUnderTheBrush) {
  const InflowTexture before = busy();
  InflowTexture after = before;
  const BrushStroke s = stroke(PaintMode::Erase);
  apply_stroke(after, s);
  check_texels(
      before, after, s, [](glm::vec4 b, glm::vec4 a) { EXPECT_EQ(a, b); },
      [](glm::vec4 b, glm::vec4 a) {
        EXPECT_EQ(glm::vec3(a), glm::vec3(b));
        EXPECT_FLOAT_EQ(a.a, b.a * 0.4f);
      });
}

TEST(InflowTexture, FadeScalesEveryOpacityByItsFactorThenAdds) {
  const InflowTexture before = busy();
  InflowTexture after = before;
  const BrushStroke s = stroke(PaintMode::Fade);
  apply_stroke(after, s);
  check_texels(
      before, after, s,
      [](glm::vec4 b, glm::vec4 a) {
        EXPECT_EQ(glm::vec3(a), glm::vec3(b));
        EXPECT_FLOAT_EQ(a.a, b.a * 0.5f);
      },
      [](glm::vec4 b, glm::vec4 a) { EXPECT_FLOAT_EQ(a.a, 0.6f + b.a * 0.5f * 0.4f); });
  // Three fades, no paint: the opacity keeps a factor of 0.125.
  InflowTexture faded = before;
  BrushStroke nothing = stroke(PaintMode::Fade);
  nothing.points.clear();
  for (int k = 0; k < 3; ++k) apply_stroke(faded, nothing);
  EXPECT_FLOAT_EQ(faded.at(0, 0).a, before.at(0, 0).a * 0.125f);
}

TEST(InflowTexture, ClearAndPaintLeavesOnlyTheStroke) {
  const InflowTexture before = busy();
  InflowTexture after = before;
  const BrushStroke s = stroke(PaintMode::ClearAndPaint);
  apply_stroke(after, s);
  check_texels(
      before, after, s, [](glm::vec4, glm::vec4 a) { EXPECT_EQ(a, glm::vec4(0.f)); },
      [](glm::vec4, glm::vec4 a) { EXPECT_EQ(a, glm::vec4(0.f, 1.f, 0.f, 0.6f)); });
}

TEST(InflowTexture, AReplayedStrokeListGivesTheIdenticalTexture) {
  InflowSpec spec;
  spec.width = 64;
  spec.height = 48;
  spec.pattern = "grid";
  spec.colour = {1.f, 1.f, 1.f, 0.3f};
  for (PaintMode m : {PaintMode::Add, PaintMode::Fade, PaintMode::Erase, PaintMode::Add}) {
    BrushStroke s = stroke(m);
    s.points.push_back({0.1f + 0.2f * float(spec.strokes.size()), 0.9f});
    spec.strokes.push_back(s);
  }
  const InflowTexture a = make_inflow_texture(spec), b = make_inflow_texture(spec);
  EXPECT_TRUE(a == b);
  std::swap(spec.strokes[0], spec.strokes[2]);  // the order matters
  EXPECT_FALSE(make_inflow_texture(spec) == a);
}

TEST(InflowTexture, PatternsAreWhereTheirCellsSay) {
  const glm::vec4 c{1.f, 0.f, 0.f, 1.f};
  const InflowTexture checker = inflow_pattern("checker", 16, 16, c, 2);
  EXPECT_EQ(checker.at(0, 0), c);
  EXPECT_EQ(checker.at(8, 0), glm::vec4(0.f));
  EXPECT_EQ(checker.at(8, 8), c);
  const InflowTexture stripes = inflow_pattern("stripes_v", 4, 8, c, 4);
  EXPECT_EQ(stripes.at(3, 1), c);
  EXPECT_EQ(stripes.at(0, 2), glm::vec4(0.f));
  const InflowTexture grid = inflow_pattern("grid", 100, 100, c, 10);
  EXPECT_EQ(grid.at(0, 55), c);             // on a line
  EXPECT_EQ(grid.at(55, 55), glm::vec4(0.f));  // inside a cell
  EXPECT_THROW(inflow_pattern("plaid", 4, 4, c), std::invalid_argument);
  EXPECT_THROW(inflow_pattern("solid", 0, 4, c), std::invalid_argument);
}

}  // namespace
}  // namespace fc
