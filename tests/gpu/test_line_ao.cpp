#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/ao/line_ao.h"

namespace fc {
namespace {

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

TEST(LineAo, AttenuationIsEquationSix) {
  EXPECT_FLOAT_EQ(ao_weight(0.f, 20.f), 1.f);
  EXPECT_FLOAT_EQ(ao_weight(20.f, 20.f), 0.f);
  EXPECT_FLOAT_EQ(ao_weight(10.f, 20.f), 0.0625f * 3.f);
  EXPECT_FLOAT_EQ(ao_weight(25.f, 20.f), 0.f);
  for (float d = 0.f; d < 20.f; d += 0.5f) EXPECT_GE(ao_weight(d, 20.f), ao_weight(d + 0.5f, 20.f));
}

TEST(LineAo, BresenhamCountsEachVoxelALinePasses) {
  LineSet s;
  const glm::vec3 diagonal[] = {{0, 0, 0}, {1, 1, 1}};  // sets the unit cube
  append_line(s, diagonal, 2);
  const glm::vec3 row[] = {{0.f, 0.5f, 0.5f}, {0.3f, 0.5f, 0.5f}, {1.f, 0.5f, 0.5f}};
  append_line(s, row, 3);
  const LineDensity g = rasterize_lines(s, 16, cpu());
  ASSERT_EQ(g.density.size(), 16u * 16u * 16u);
  // The row along x: every voxel once (the shared vertex is not counted twice); where it
  // crosses the diagonal the count is 2, the maximum, so density 1 there and 0.5 elsewhere.
  const glm::ivec3 r = g.voxel_of(row[0]);
  int covered = 0;
  for (int x = 0; x < 16; ++x) {
    const float d = g.at(x, r.y, r.z);
    EXPECT_TRUE(d == 0.5f || d == 1.f) << x << ": " << d;
    covered += d > 0.f;
  }
  EXPECT_EQ(covered, 16);
  EXPECT_FLOAT_EQ(*std::max_element(g.density.begin(), g.density.end()), 1.f);
  // The diagonal passes 16 voxels, each with x = y = z.
  for (int i = 0; i < 16; ++i) EXPECT_GT(g.at(i, i, i), 0.f) << i;
  EXPECT_EQ(g.at(-1, 0, 0), 0.f);
  EXPECT_EQ(g.at(0, 16, 0), 0.f);
}

TEST(LineAo, RayBinsCoverTheHemisphereSortedByDistance) {
  for (int s = 0; s <= 2; ++s) {
    const std::vector<RayBin> bins = hemisphere_stencil({0, 0, 1}, 6.f, s);
    EXPECT_EQ(bins.size(), std::size_t(4) << (2 * s));  // four tetrahedra, each split into 4 per step
    std::set<std::tuple<int, int, int>> seen;
    for (const RayBin& b : bins) {
      EXPECT_FALSE(b.offsets.empty());
      for (std::size_t i = 0; i < b.offsets.size(); ++i) {
        const glm::ivec3 o = b.offsets[i];
        EXPECT_GE(o.z, 0);
        seen.insert({o.x, o.y, o.z});
        if (i) {
          EXPECT_LE(glm::length(glm::vec3(b.offsets[i - 1])), glm::length(glm::vec3(o)) + 1e-6f);
        }
        EXPECT_FLOAT_EQ(b.weights[i], ao_weight(glm::length(glm::vec3(o)), 6.f));
      }
    }
    // Every voxel of the hemisphere within r is in at least one bin.
    std::size_t expected = 0;
    for (int z = 0; z <= 6; ++z)
      for (int y = -6; y <= 6; ++y)
        for (int x = -6; x <= 6; ++x) expected += (x || y || z) && x * x + y * y + z * z <= 36;
    EXPECT_EQ(seen.size(), expected) << "subdivisions " << s;
  }
}

// A dense sheet of lines above a lone vertex occludes it from above and not from below.
TEST(LineAo, ASheetAboveOccludesFromAboveOnly) {
  LineSet s;
  const glm::vec3 corners[] = {{0, 0, 0}, {1, 1, 1}};
  append_line(s, &corners[0], 1);  // single vertices: they fix the unit cube
  append_line(s, &corners[1], 1);
  for (int i = 0; i <= 32; ++i) {
    const float y = float(i) / 32.f;
    const glm::vec3 pts[] = {{0.f, y, 0.5f}, {1.f, y, 0.5f}};
    append_line(s, pts, 2);
  }
  const glm::vec3 probe[] = {{0.47f, 0.47f, 0.45f}, {0.471f, 0.47f, 0.45f}};  // two vertices in one voxel, 1.6 voxels below
  append_line(s, probe, 2);
  LineAoParams p;
  p.voxels = 32;
  p.max_distance = 8.f;
  p.subdivisions = 1;
  const LineAo ao = compute_line_ao(s, p, cpu());
  const std::array<float, 6> a = ao.per_vertex[s.vertex_count() - 1];
  EXPECT_EQ(a, ao.per_vertex[s.vertex_count() - 2]);
  EXPECT_GT(a[4], 0.3f) << "+z sees the sheet";
  EXPECT_LT(a[4], 1.f);
  EXPECT_EQ(a[5], 0.f) << "-z sees nothing";
  for (int h = 0; h < 4; ++h) {  // the sides see half a hemisphere of it
    EXPECT_GT(a[std::size_t(h)], 0.05f) << h;
    EXPECT_LT(a[std::size_t(h)], a[4]) << h;
  }
  EXPECT_NEAR(a[0], a[1], 0.02f);
  EXPECT_NEAR(a[2], a[3], 0.05f);
  // A vertex alone in open space: nothing occludes it.
  const std::array<float, 6> corner = ao.per_vertex[0];
  EXPECT_LT(*std::max_element(corner.begin(), corner.end()), 1e-6f);
}

TEST(LineAo, BadParametersAreErrors) {
  LineSet s;
  const glm::vec3 pts[] = {{0, 0, 0}, {1, 1, 1}};
  append_line(s, pts, 2);
  LineAoParams p;
  p.voxels = 1;
  EXPECT_THROW(compute_line_ao(s, p, cpu()), std::invalid_argument);
  p = {};
  p.max_distance = 0.5f;
  EXPECT_THROW(compute_line_ao(s, p, cpu()), std::invalid_argument);
  p = {};
  p.subdivisions = 9;
  EXPECT_THROW(compute_line_ao(s, p, cpu()), std::invalid_argument);
}

}  // namespace
}  // namespace fc
