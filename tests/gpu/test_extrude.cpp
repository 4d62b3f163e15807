#include <cmath>
#include <cstring>
#include <map>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/extrude/extrude.h"

namespace fc {
namespace {

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

LineSet with_attributes(std::vector<std::vector<glm::vec3>> polylines) {
  LineSet s;
  for (const auto& p : polylines) append_line(s, p.data(), p.size());
  compute_curve_attributes(s, cpu());
  std::vector<float> v(s.vertex_count());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = s.find_vertex_attribute("t")->values[i];
  s.set_vertex_attribute("velocity_magnitude", v);  // 0 -> 1 along each line
  return s;
}

std::vector<glm::vec3> helix_points(int n) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) {
    const float u = 0.15f * float(i);
    p.push_back({std::cos(u), std::sin(u), 0.1f * u});
  }
  return p;
}

struct Key {
  std::uint32_t x, y, z;
  bool operator<(const Key& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};

// Welds vertices at identical positions, then checks that every edge has exactly two triangles,
// used once in each direction (a closed, consistently oriented surface). Returns the signed
// volume (positive: normals point out).
double expect_closed_and_oriented(const Mesh& m) {
  std::map<Key, std::uint32_t> ids;
  std::vector<std::uint32_t> weld(m.vertex_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    Key k;
    std::memcpy(&k, &m.positions[i], sizeof k);
    weld[i] = ids.emplace(k, std::uint32_t(ids.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  double volume = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const std::uint32_t a = weld[m.indices[3 * t]], b = weld[m.indices[3 * t + 1]], c = weld[m.indices[3 * t + 2]];
    if (a == b || b == c || a == c) continue;  // zero-area triangle (collinear cap ear): no edges
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
    const glm::dvec3 p0(m.positions[m.indices[3 * t]]), p1(m.positions[m.indices[3 * t + 1]]), p2(m.positions[m.indices[3 * t + 2]]);
    volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
  }
  int bad = 0;
  for (const auto& [e, count] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two opposite triangles";
  return volume;
}

TEST(Extrude, StraightCircleTubeIsClosedWithTheRightVolumeAndCounts) {
  ExtrudeParams p;
  p.radius = 0.1f;
  p.glyphs = {{{0.f, make_circle(16)}}, MorphMode::Continuous, 0.f};
  const LineSet s = with_attributes({{{0, 0, 0}, {0.5f, 0, 0}, {1, 0, 0}, {2, 0, 0}}});
  const Mesh m = extrude_lines(s, p, cpu());
  const int n = 4, k = 16;
  EXPECT_EQ(m.triangle_count(), std::size_t(2 * k * (n - 1) + 2 * (k - 2)));  // sides + two caps
  EXPECT_EQ(m.vertex_count(), std::size_t(n * k + 2 * k));
  EXPECT_EQ(m.ring_count(), std::size_t(n));
  const double volume = expect_closed_and_oriented(m);
  EXPECT_NEAR(volume, 0.5 * signed_area2(make_circle(16)) * 0.01 * 2.0, 1e-5);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) EXPECT_NEAR(glm::length(m.normals[i]), 1.f, 1e-5f);
}

// Side triangles whose winding disagrees with their vertices' normals: a folded tube.
int folded_triangles(const Mesh& m) {
  int folded = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const std::uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
    const glm::vec3 face = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::length(face) < 1e-12f) continue;
    folded += glm::dot(face, m.normals[a] + m.normals[b] + m.normals[c]) < 0.f;
  }
  return folded;
}

// A boundary hit a hair past the last vertex (here 1e-6, sideways) gives a tangent of noise;
// the vertex before gives way, so the rings do not fold and the line still ends there.
TEST(Extrude, ATinyLastSegmentDoesNotFoldTheTube) {
  std::vector<glm::vec3> line;
  for (int i = 0; i <= 10; ++i) line.push_back({0.1f * float(i), 0, 0});
  line.push_back(line.back() + glm::vec3(0, 1e-6f, 0));
  std::vector<glm::vec3> inner = line;  // and one in the middle of a line
  inner.insert(inner.begin() + 5, inner[4] + glm::vec3(0, 0, 2e-6f));
  for (const auto& points : {line, inner}) {
    const LineSet s = with_attributes({points});
    ExtrudeParams p;
    p.radius = 0.02f;
    p.glyphs = {{{0.f, make_circle(16)}}, MorphMode::Continuous, 0.f};
    const Mesh m = extrude_lines(s, p, cpu());
    EXPECT_EQ(folded_triangles(m), 0);
    EXPECT_EQ(m.ring_count(), 11u) << "one vertex of the tiny segment merged away";
    EXPECT_GT(expect_closed_and_oriented(m), 0.0);
    float end = 0.f;
    for (const glm::vec3& c : m.ring_center) end = std::max(end, c.x);
    EXPECT_FLOAT_EQ(end, 1.f) << "the line still ends where it ended";
  }
}

TEST(Extrude, EveryGlyphGivesClosedOutwardSegments) {
  const LineSet s = with_attributes({helix_points(40), {{0, 0, 3}, {0.3f, 0.1f, 3}, {0.6f, 0, 3.2f}}});
  for (const Glyph& g : {make_circle(12), make_quad(12), make_star(12), make_triangle(12), make_ellipse(12, 1, 0.3f)}) {
    ExtrudeParams p;
    p.radius = 0.05f;
    p.glyphs = {{{0.f, g}}, MorphMode::Continuous, 0.f};
    const Mesh m = extrude_lines(s, p, cpu());
    EXPECT_GT(expect_closed_and_oriented(m), 0.0);
  }
}

TEST(Extrude, MorphingAndThresholdSplitsStayClosed) {
  const LineSet s = with_attributes({helix_points(30)});
  for (MorphMode mode : {MorphMode::Continuous, MorphMode::Threshold, MorphMode::Instant}) {
    ExtrudeParams p;
    p.radius = 0.05f;
    p.glyphs = {{{0.f, make_circle(16)}, {0.5f, make_quad(16)}, {1.f, make_star(16)}}, mode, 0.3f};
    const Mesh m = extrude_lines(s, p, cpu());
    EXPECT_GT(expect_closed_and_oriented(m), 0.0) << int(mode);
    // Threshold mode splits the tube where the class changes at t = 0.5: two more caps (the
    // last vertex, t = 1, only ends the line).
    const std::size_t caps = (m.triangle_count() - 2 * 16 * 29) / 14;
    EXPECT_EQ(caps, mode == MorphMode::Threshold ? 4u : 2u) << int(mode);
  }
}

TEST(Extrude, UserGlyphClockwiseIsOrientedOutward) {
  Glyph cw = make_quad(8);
  std::reverse(cw.points.begin(), cw.points.end());
  ExtrudeParams p;
  p.glyphs = {{{0.f, cw}}, MorphMode::Continuous, 0.f};
  EXPECT_GT(expect_closed_and_oriented(extrude_lines(with_attributes({helix_points(10)}), p, cpu())), 0.0);
  p.glyphs = {{{0.f, make_quad(8)}, {1.f, cw}}, MorphMode::Continuous, 0.f};
  EXPECT_THROW(extrude_lines(with_attributes({helix_points(10)}), p, cpu()), std::invalid_argument);
}

TEST(Extrude, DegenerateLinesGiveFiniteFrames) {
  // Repeated points, a zero-length segment and a 180-degree turn.
  const LineSet s = with_attributes({{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}}});
  const LineFrames f = compute_frames(s, FrameSource::RotationMinimizing, cpu());
  for (std::size_t i = 0; i < s.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(f.tangents[i]), 1.f, 1e-5f) << i;
    EXPECT_NEAR(glm::length(f.normals[i]), 1.f, 1e-5f) << i;
    EXPECT_NEAR(glm::dot(f.tangents[i], f.normals[i]), 0.f, 1e-5f) << i;
  }
  ExtrudeParams p;
  const Mesh m = extrude_lines(s, p, cpu());
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    ASSERT_TRUE(std::isfinite(m.positions[i].x + m.positions[i].y + m.positions[i].z)) << i;
    ASSERT_TRUE(std::isfinite(m.normals[i].x + m.normals[i].y + m.normals[i].z)) << i;
  }
}

TEST(Frames, RotationMinimizingFramesDoNotTwist) {
  const LineSet s = with_attributes({helix_points(200)});
  const LineFrames f = compute_frames(s, FrameSource::RotationMinimizing, cpu());
  for (std::size_t i = 0; i + 1 < s.vertex_count(); ++i) {
    // The normal turns only as the tangent does: no rotation about the tangent.
    const glm::vec3 dn = f.normals[i + 1] - f.normals[i];
    EXPECT_LT(std::fabs(glm::dot(dn, 0.5f * (f.binormals[i] + f.binormals[i + 1]))), 2e-4f) << i;
    EXPECT_GT(glm::dot(f.normals[i], f.normals[i + 1]), 0.9f);
  }
}

TEST(Frames, TracedNormalsAreUsedForRibbons) {
  LineSet s = with_attributes({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}});
  s.normals = {{0, 1, 0}, {0, 0.7f, 0.7f}, {0, 0, 1}};
  ExtrudeParams p;
  p.frames = FrameSource::Traced;
  p.radius = 0.5f;
  const Mesh m = extrude_ribbons(s, p, cpu());
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.vertex_count(), 6u);
  EXPECT_NEAR(m.positions[5].z, 0.5f, 1e-6f);  // last vertex: +radius along the traced normal (z)
  EXPECT_NEAR(glm::length(m.normals[2] - glm::normalize(glm::vec3(0, -0.7f, 0.7f))), 0.f, 1e-5f);
  s.normals.clear();
  EXPECT_THROW(extrude_ribbons(s, p, cpu()), std::invalid_argument);
}

LongitudinalKernel kernel(KernelShape shape, int ramps = 4, std::vector<float> table = {}, float floor = 0.f) {
  return LongitudinalKernel{shape, ramps, std::move(table), floor};
}

TEST(Kernels, ShapesSampleAsDefined) {
  EXPECT_NEAR(sample_kernel(kernel(KernelShape::Ramp), 11)[3], 0.3f, 1e-6f);
  const auto r = sample_kernel(kernel(KernelShape::Ramps, 4), 11);
  EXPECT_NEAR(r[3], 0.2f, 1e-5f);  // frac(4 * 0.3)
  EXPECT_NEAR(r[10], 1.f, 1e-6f);
  EXPECT_NEAR(sample_kernel(kernel(KernelShape::Triangle), 5)[2], 1.f, 1e-6f);
  EXPECT_NEAR(sample_kernel(kernel(KernelShape::Table, 0, {0, 2}), 5)[1], 0.5f, 1e-6f);
  EXPECT_NEAR(sample_kernel(kernel(KernelShape::Ramp, 0, {}, 0.5f), 3)[0], 0.5f, 1e-6f);
  EXPECT_THROW(sample_kernel(kernel(KernelShape::Table, 0, {1})), std::invalid_argument);
}

TEST(Extrude, RadiusFollowsKernelAndAttribute) {
  LineSet s = with_attributes({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}});
  ExtrudeParams p;
  p.radius = 0.2f;
  p.radius_kernel = kernel(KernelShape::Ramp);
  const Mesh m = extrude_lines(s, p, cpu());
  for (std::size_t r = 0; r < m.ring_count(); ++r) EXPECT_NEAR(m.ring_radius[r], 0.2f * m.ring_t[r], 2e-3f);
  p.radius_kernel = {};
  s.set_vertex_attribute("pressure", {0, 0, 0, 0, 1});
  p.radius_attribute = "pressure";
  const Mesh q = extrude_lines(s, p, cpu());
  EXPECT_NEAR(q.ring_radius.front(), 0.2f * 0.25f, 1e-6f);
  EXPECT_NEAR(q.ring_radius.back(), 0.2f, 1e-6f);
  p.radius_attribute = "nope";
  try {
    extrude_lines(s, p, cpu());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nope' is not on the lines"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// A colour attribute other than the glyph attribute fills ring_color with its normalized value
// at each ring's line vertex; by default (or the same attribute) ring_color stays empty.
TEST(Extrude, ColourAttributeGoesToItsOwnRingValue) {
  LineSet s = with_attributes({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}});
  s.set_vertex_attribute("pressure", {10.f, 40.f, 20.f, 30.f});
  ExtrudeParams p;
  p.radius = 0.1f;
  EXPECT_TRUE(extrude_lines(s, p, cpu()).ring_color.empty());
  p.color_attribute = "velocity_magnitude";
  EXPECT_TRUE(extrude_lines(s, p, cpu()).ring_color.empty());
  p.color_attribute = "pressure";
  const Mesh m = extrude_lines(s, p, cpu());
  ASSERT_EQ(m.ring_color.size(), m.ring_count());
  for (std::size_t r = 0; r < m.ring_count(); ++r) {
    // Ring centres sit on the line's vertices x = 0..3: pressure (10, 40, 20, 30) over [10, 40].
    const int vertex = int(std::lround(m.ring_center[r].x));
    const float expect = (std::vector<float>{0.f, 1.f, 1.f / 3.f, 2.f / 3.f})[std::size_t(vertex)];
    EXPECT_NEAR(m.ring_color[r], expect, 1e-6f) << "ring " << r;
  }
  p.color_attribute = "nope";
  EXPECT_THROW(extrude_lines(s, p, cpu()), std::invalid_argument);
}

// Line AO on the lines travels to every ring of the extruded mesh.
TEST(Extrude, LineAoTravelsWithTheRings) {
  LineSet s = with_attributes({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}});
  ExtrudeParams p;
  p.radius = 0.1f;
  EXPECT_TRUE(extrude_lines(s, p, cpu()).ring_occlusion.empty());
  const char* names[6] = {"ao_px", "ao_nx", "ao_py", "ao_ny", "ao_pz", "ao_nz"};
  for (int h = 0; h < 6; ++h) s.set_vertex_attribute(names[h], {0.1f * float(h), 0.2f, 0.3f});
  const Mesh m = extrude_lines(s, p, cpu());
  ASSERT_EQ(m.ring_occlusion.size(), m.ring_count());
  for (std::size_t r = 0; r < m.ring_count(); ++r) {
    const int vertex = int(std::lround(m.ring_center[r].x));
    EXPECT_FLOAT_EQ(m.ring_occlusion[r][5], vertex == 0 ? 0.5f : (vertex == 1 ? 0.2f : 0.3f)) << r;
  }
}

}  // namespace
}  // namespace fc
