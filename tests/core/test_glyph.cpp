#include <cmath>

#include <gtest/gtest.h>

#include "core/glyph.h"

namespace fc {
namespace {

void expect_invalid(const Glyph& g, const std::string& fragment) {
  try {
    validate(g);
    FAIL() << "accepted; expected '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Glyph, BuiltInShapesAreValidCounterClockwiseAndSized) {
  for (const Glyph& g : {make_circle(32), make_ellipse(20, 1, 0.25f), make_triangle(12), make_quad(16), make_star(10),
                         make_ribbon(32)}) {
    EXPECT_NO_THROW(validate(g));
    EXPECT_GT(signed_area2(g), 0.f);
  }
  EXPECT_EQ(make_circle(32).points.size(), 32u);
  EXPECT_EQ(make_quad(17).points.size(), 17u);
  EXPECT_NEAR(signed_area2(make_quad(4)), 8.f, 1e-6f);     // 2 x 2 square, doubled
  EXPECT_NEAR(bounding_radius(make_quad(4)), std::sqrt(2.f), 1e-6f);
  EXPECT_NEAR(signed_area2(make_circle(512)) / 2.f, 3.14159f, 1e-3f);
}

TEST(Glyph, FlagsFollowTheShape) {
  for (VertexKind k : make_circle(8).kinds) EXPECT_EQ(k, VertexKind::Smooth);
  for (VertexKind k : make_quad(12).kinds) EXPECT_EQ(k, VertexKind::Flat);
  const Glyph r = make_ribbon(16);
  int flat = 0;
  for (VertexKind k : r.kinds) flat += k == VertexKind::Flat;
  EXPECT_EQ(flat, 2) << "only the ribbon's two edge vertices are flat";
  EXPECT_EQ(r.kinds[0], VertexKind::Flat);
  EXPECT_EQ(r.points[0], glm::vec2(1, 0));
  EXPECT_EQ(r.kinds[8], VertexKind::Flat);
  EXPECT_EQ(r.points[8], glm::vec2(-1, 0));
}

TEST(Glyph, CircleToRibbonMorphsWithoutCrossing) {
  // Laid out alike, the circle flattens into the ribbon through simple polygons.
  for (float u = 0.f; u <= 1.f; u += 0.125f) EXPECT_NO_THROW(validate(morph(make_circle(32), make_ribbon(32), u))) << u;
}

TEST(Glyph, InvalidGlyphsAreRejected) {
  expect_invalid(Glyph{{{0, 0}, {1, 0}}, {VertexKind::Flat, VertexKind::Flat}}, "at least 3");
  expect_invalid(Glyph{{{0, 0}, {1, 0}, {2, 0}}, {VertexKind::Flat, VertexKind::Flat, VertexKind::Flat}}, "zero area");
  // A bow tie: edges 0 and 2 cross.
  expect_invalid(Glyph{{{0, 0}, {2, 2}, {2, 0}, {0, 1}}, std::vector<VertexKind>(4, VertexKind::Flat)}, "self-intersecting");
  expect_invalid(Glyph{{{0, 0}, {1, 0}, {0, 1}}, {VertexKind::Flat}}, "flags");
  expect_invalid(Glyph{{{0, 0}, {NAN, 0}, {0, 1}}, std::vector<VertexKind>(3, VertexKind::Flat)}, "not finite");
}

TEST(Glyph, MorphMergesFlagsAsFlat) {
  const Glyph a = make_circle(16), b = make_quad(16);
  const Glyph m = morph(a, b, 0.25f);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(m.kinds[i], VertexKind::Flat);
    EXPECT_NEAR(m.points[i].x, 0.75f * a.points[i].x + 0.25f * b.points[i].x, 1e-6f);
  }
  EXPECT_THROW(morph(a, make_quad(12), 0.5f), std::invalid_argument);
}

GlyphTransferFunction circle_quad_ribbon(MorphMode mode) {
  return {{{0.f, make_circle(16)}, {0.5f, make_quad(16)}, {1.f, make_ribbon(16)}}, mode, 0.75f};
}

TEST(GlyphTransferFunction, MorphingAtAStopReproducesThatGlyph) {
  const auto tf = circle_quad_ribbon(MorphMode::Continuous);
  EXPECT_NO_THROW(validate(tf));
  EXPECT_EQ(glyph_at(tf, 0.f), make_circle(16));
  EXPECT_EQ(glyph_at(tf, 0.5f), make_quad(16));
  EXPECT_EQ(glyph_at(tf, 1.f), make_ribbon(16));
  EXPECT_EQ(glyph_at(tf, -3.f), make_circle(16));
  EXPECT_EQ(glyph_at(tf, 0.75f), morph(make_quad(16), make_ribbon(16), 0.5f));
}

TEST(GlyphTransferFunction, ThresholdSwitchesExactlyAtTheStop) {
  const auto tf = circle_quad_ribbon(MorphMode::Threshold);
  EXPECT_EQ(glyph_at(tf, std::nextafter(0.5f, 0.f)), make_circle(16));
  EXPECT_EQ(glyph_at(tf, 0.5f), make_quad(16));
  EXPECT_EQ(glyph_at(tf, 0.99f), make_quad(16));
  EXPECT_EQ(glyph_at(tf, 1.f), make_ribbon(16));
}

TEST(GlyphTransferFunction, InstantModeGivesOneShapeForEveryValue) {
  const auto tf = circle_quad_ribbon(MorphMode::Instant);
  const Glyph expect = morph(make_quad(16), make_ribbon(16), 0.5f);
  for (float x : {0.f, 0.3f, 0.9f}) EXPECT_EQ(glyph_at(tf, x), expect);
}

TEST(GlyphTransferFunction, BadStopsAreRejected) {
  auto tf = circle_quad_ribbon(MorphMode::Continuous);
  tf.stops[1].glyph = make_quad(12);
  EXPECT_THROW(validate(tf), std::invalid_argument);
  tf = circle_quad_ribbon(MorphMode::Continuous);
  tf.stops[2].value = 0.4f;
  EXPECT_THROW(validate(tf), std::invalid_argument);
  EXPECT_THROW(validate(GlyphTransferFunction{}), std::invalid_argument);
}

}  // namespace
}  // namespace fc
