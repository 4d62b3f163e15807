#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/distance/traveled_distance.h"

namespace fc {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

glm::vec2 on_circle(float r, float a) { return r * glm::vec2(std::cos(a), std::sin(a)); }

TEST(DistanceTable, CircleMatchesTheChordWithinTheInscribedPolygonBounds) {
  // A polygon inscribed in the bounding circle: its chord lies between the chord of the
  // circle at the polygon's inner radius and that of the circle itself, at the same distance
  // from the centre. Away from grazing rays both are within 1e-3 R of 2R|sin((out - in)/2)|.
  const int n = 512;
  const DistanceTable t = build_distance_table(make_circle(n), 128, cpu());
  const float R = t.radius, inner = R * std::cos(kPi / float(n));
  EXPECT_NEAR(R, 1.f, 1e-6f);
  for (int j = 0; j < t.size; ++j)
    for (int i = 0; i < t.size; ++i) {
      const float half = 0.5f * (t.angle(j) - t.angle(i));
      const float chord = 2.f * R * std::fabs(std::sin(half));
      const float d = R * std::fabs(std::cos(half));  // distance of the chord from the centre
      const float lower = d < inner ? 2.f * std::sqrt(inner * inner - d * d) : 0.f;
      const float got = t.at(0, i, j);
      ASSERT_LE(got, chord + 1e-4f) << i << "," << j;
      ASSERT_GE(got, lower - 1e-4f) << i << "," << j;
      if (d < 0.9f * R) {
        ASSERT_NEAR(got, chord, 1e-3f * R) << i << "," << j;
      }
    }
}

// The square [-1,1]^2: the chord clipped to it (Liang-Barsky).
float clipped_length(glm::vec2 a, glm::vec2 b) {
  float t0 = 0.f, t1 = 1.f;
  const glm::vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    for (float side : {-1.f, 1.f}) {
      const float p = side * d[k], q = 1.f - side * a[k];  // side * (a + t d) <= 1
      if (p == 0.f) {
        if (q < 0.f) return 0.f;
      } else if (p < 0.f) {
        t0 = std::max(t0, q / p);
      } else {
        t1 = std::min(t1, q / p);
      }
    }
  }
  return t1 > t0 ? (t1 - t0) * glm::length(d) : 0.f;
}

TEST(DistanceTable, SquareMatchesTheClippedChord) {
  const DistanceTable t = build_distance_table(make_quad(8), 96, cpu());
  const float R = std::sqrt(2.f);
  EXPECT_NEAR(t.radius, R, 1e-6f);
  for (int j = 0; j < t.size; ++j)
    for (int i = 0; i < t.size; ++i) {
      const float expect = clipped_length(on_circle(R, t.angle(i)), on_circle(R, t.angle(j)));
      ASSERT_NEAR(t.at(0, i, j), expect, 2e-5f) << i << "," << j;
    }
}

TEST(DistanceTable, RaysThatMissGiveZero) {
  // A small triangle near the +y side: chords near the -y side never meet it.
  Glyph g{{{0.5f, 0.8f}, {0.6f, 0.8f}, {0.55f, 0.9f}}, std::vector<VertexKind>(3, VertexKind::Flat)};
  EXPECT_FLOAT_EQ(chord_inside(g, {-1, -0.5f}, {1, -0.5f}), 0.f);
  EXPECT_NEAR(chord_inside(g, {0, 0.85f}, {1, 0.85f}), 0.05f, 1e-5f);
  const DistanceTable t = build_distance_table(g, 64, cpu());
  EXPECT_FLOAT_EQ(t.at(0, 10, 10), 0.f);  // entry == exit
  const float R = t.radius;
  EXPECT_FLOAT_EQ(chord_inside(g, on_circle(R, -2.5f), on_circle(R, -0.6f)), 0.f);
}

TEST(DistanceTable, ConcaveStarCountsOnlyThePiecesInside) {
  // Along the x axis the star's arms point at 0 and pi: the chord through the centre is
  // inside the whole way (2 outer radii).
  const Glyph star = make_star(8, 0.4f);
  EXPECT_NEAR(chord_inside(star, {-1.5f, 0}, {1.5f, 0}), 2.f, 1e-5f);
  // A chord at y = 0.35 crosses two arms and leaves the star between them.
  const float through_arms = chord_inside(star, {-1.5f, 0.35f}, {1.5f, 0.35f});
  EXPECT_GT(through_arms, 0.f);
  EXPECT_LT(through_arms, 3.f);
}

TEST(DistanceTable, MorphStackInterpolatesBetweenStops) {
  const GlyphTransferFunction tf{{{0.f, make_circle(32)}, {1.f, make_quad(32)}}, MorphMode::Continuous, 0.f};
  const DistanceTable t = build_distance_table(tf, 64, 16, cpu());
  EXPECT_EQ(t.layers, 16);
  EXPECT_FLOAT_EQ(t.layer_values.front(), 0.f);
  EXPECT_FLOAT_EQ(t.layer_values.back(), 1.f);
  // The outer layers equal the single-glyph tables (on the stack's shared bounding circle).
  const DistanceTable q = build_distance_table(make_quad(32), 64, cpu());
  for (int i = 0; i < 64; i += 7) EXPECT_NEAR(t.at(15, i, (i * 5 + 3) % 64), q.at(0, i, (i * 5 + 3) % 64), 1e-5f);
  // Lookups at entry centres return the entries; between layers they blend linearly.
  const float a = lookup(t, t.angle(3), t.angle(40), 0.f), b = lookup(t, t.angle(3), t.angle(40), 1.f / 15.f);
  EXPECT_NEAR(a, t.at(0, 3, 40), 1e-6f);
  EXPECT_NEAR(b, t.at(1, 3, 40), 1e-6f);
  EXPECT_NEAR(lookup(t, t.angle(3), t.angle(40), 0.5f / 15.f), 0.5f * (a + b), 1e-6f);
}

TEST(DistanceTable, RejectsBadInput) {
  EXPECT_THROW(build_distance_table(make_circle(8), 1, cpu()), std::invalid_argument);
  EXPECT_THROW(build_distance_table(make_circle(kMaxTableGlyphVertices + 1), 8, cpu()), std::invalid_argument);
  Glyph bow{{{0, 0}, {2, 2}, {2, 0}, {0, 1}}, std::vector<VertexKind>(4, VertexKind::Flat)};
  EXPECT_THROW(build_distance_table(bow, 8, cpu()), std::invalid_argument);
}

}  // namespace
}  // namespace fc
