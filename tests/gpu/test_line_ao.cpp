#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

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

// Lines from z = 0.2 to 0.8 at each (x, y), with `vertices` each, and two single vertices at
// the unit cube's corners so that the grid spans the cube.
LineSet lines_along_z(const std::vector<glm::vec2>& at, int vertices = 40) {
  LineSet s;
  const glm::vec3 corners[] = {{0, 0, 0}, {1, 1, 1}};
  append_line(s, &corners[0], 1);
  append_line(s, &corners[1], 1);
  for (const glm::vec2& p : at) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < vertices; ++i) pts.push_back({p.x, p.y, 0.2f + 0.6f * float(i) / float(vertices - 1)});
    append_line(s, pts.data(), pts.size());
  }
  return s;
}

LineAoParams small_params() {
  LineAoParams p;
  p.voxels = 32;
  p.max_distance = 6.f;
  p.subdivisions = 1;
  return p;
}

float most(const std::array<float, 6>& a) { return *std::max_element(a.begin(), a.end()); }

TEST(LineAo, ALineDoesNotOccludeItself) {
  const LineSet s = lines_along_z({{0.5f, 0.5f}});
  const LineAo ao = compute_line_ao(s, small_params(), cpu());
  for (std::size_t v = 2; v < s.vertex_count(); ++v) EXPECT_EQ(most(ao.per_vertex[v]), 0.f) << v;
}

TEST(LineAo, ANeighbourOnPlusXOccludesThatSideOnly) {
  const LineSet s = lines_along_z({{0.5f, 0.5f}, {0.56f, 0.5f}});  // two voxels apart in x
  const LineAo ao = compute_line_ao(s, small_params(), cpu());
  const std::array<float, 6> mid = ao.per_vertex[2 + 20];  // the first line, half-way up
  EXPECT_GT(mid[0], 0.05f) << "+x";
  EXPECT_EQ(mid[1], 0.f) << "-x";
  EXPECT_NEAR(mid[2], mid[3], 1e-6f);  // +y and -y see it the same
  // ...and the neighbour sees the first line on its -x side.
  const std::array<float, 6> other = ao.per_vertex[2 + 40 + 20];
  EXPECT_GT(other[1], 0.05f);
  EXPECT_EQ(other[0], 0.f);
}

TEST(LineAo, ALineInADenseBundleIsStronglyOccluded) {
  std::vector<glm::vec2> bundle;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) bundle.push_back({0.5f + 0.03f * float(i), 0.5f + 0.03f * float(j)});
  const LineSet s = lines_along_z(bundle);
  const LineAo ao = compute_line_ao(s, small_params(), cpu());
  const std::size_t centre = 2 + 24 * 40 + 20;  // line (0, 0) of the 7 x 7, half-way up
  for (int h = 0; h < 4; ++h) EXPECT_GT(ao.per_vertex[centre][std::size_t(h)], 0.5f) << "side " << h;
  // An edge line of the bundle is more open to the outside (-x) than towards the bundle (+x),
  // and more than the centre.
  const std::size_t edge = 2 + 21 * 40 + 20;  // line (-3, 0)
  EXPECT_LT(ao.per_vertex[edge][1], 0.8f * ao.per_vertex[edge][0]);
  EXPECT_LT(ao.per_vertex[edge][1], 0.8f * ao.per_vertex[centre][1]);
  // The same on one thread and on two.
  const LineAo one = compute_line_ao(s, small_params(), Backend::cpu(1));
  EXPECT_EQ(one.per_vertex, ao.per_vertex);
}

// The form a GPU block runs (each stencil entry's neighbour summed into its set, one entry at a
// time) gives the fast row form's occlusion up to the order of the sums, on a bundle (lines
// occluding each other, a line's own passes taken out) with the grid's edge within reach.
TEST(LineAo, TheEntryByEntryFormEqualsTheRowForm) {
  std::vector<glm::vec2> bundle;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) bundle.push_back({0.5f + 0.05f * float(i) + 0.01f * float(j * j), 0.5f + 0.04f * float(j)});
  LineSet s = lines_along_z(bundle);
  append_line(s, std::vector<glm::vec3>{{0.1f, 0.2f, 0.3f}, {0.9f, 0.7f, 0.6f}, {0.3f, 0.8f, 0.9f}}.data(), 3);  // across the bundle
  for (int coarsen : {1, 2}) {
    LineAoParams p = small_params();
    p.coarsen = coarsen;
    const LineAo rows = compute_line_ao(s, p, cpu()), entries = compute_line_ao(s, p, cpu(), {}, LineAoForm::Entries);
    EXPECT_EQ(rows.voxels_computed, entries.voxels_computed);
    ASSERT_EQ(rows.per_vertex.size(), entries.per_vertex.size());
    float worst = 0.f, most = 0.f;
    for (std::size_t v = 0; v < rows.per_vertex.size(); ++v)
      for (std::size_t h = 0; h < 6; ++h) {
        worst = std::max(worst, std::abs(rows.per_vertex[v][h] - entries.per_vertex[v][h]));
        most = std::max(most, rows.per_vertex[v][h]);
      }
    EXPECT_LE(worst, 1e-6f) << "coarsen " << coarsen;
    EXPECT_GT(most, 0.5f);
  }
}

// The paper's step 5 as written, bin by bin: walk each bin's sorted voxels, blend
// o' = o + (1 - o) w a front to back, average the bins of a hemisphere. Lines along z with
// vertices closer than a voxel pass each voxel once, so a line's own passes are its vertices' voxels.
// The differences from `ao` over every seventh vertex of lines first, first + step, ...
struct BlendDifference {
  double worst = 0.0, mean = 0.0;
  int checked = 0;
};
BlendDifference difference_from_bin_by_bin_blend(const LineSet& s, const LineAoParams& p, const LineAo& ao, std::size_t first, std::size_t step = 3) {
  const LineDensity g = rasterize_lines(s, p.voxels, cpu());
  std::array<std::vector<RayBin>, 6> bins;
  for (std::size_t h = 0; h < 6; ++h) bins[h] = hemisphere_stencil(kAoDirections[h], p.max_distance, p.subdivisions);
  BlendDifference d;
  for (std::size_t l = first; l < s.line_count(); l += step) {
    std::set<std::tuple<int, int, int>> own;
    for (std::uint32_t v = s.offsets[l]; v < s.offsets[l + 1]; ++v) {
      const glm::ivec3 c = g.voxel_of(s.positions[v]);
      own.insert({c.x, c.y, c.z});
    }
    for (std::uint32_t v = s.offsets[l]; v < s.offsets[l + 1]; v += 7) {
      const glm::ivec3 c = g.voxel_of(s.positions[v]);
      for (std::size_t h = 0; h < 6; ++h) {
        double sum = 0.0;
        for (const RayBin& bin : bins[h]) {
          double o = 0.0;
          for (std::size_t k = 0; k < bin.offsets.size(); ++k) {
            const glm::ivec3 q = c + bin.offsets[k];
            if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= g.size || q.y >= g.size || q.z >= g.size) continue;
            const std::uint32_t n = g.counts[(std::size_t(q.z) * std::size_t(g.size) + std::size_t(q.y)) * std::size_t(g.size) + std::size_t(q.x)] - (own.count({q.x, q.y, q.z}) ? 1u : 0u);
            o += (1.0 - o) * double(float(n) / float(g.max_count) * bin.weights[k]);
          }
          sum += o;
        }
        const double expected = sum / double(bins[h].size()), diff = std::abs(expected - double(ao.per_vertex[v][h]));
        d.worst = std::max(d.worst, diff);
        d.mean += diff;
        ++d.checked;
      }
    }
  }
  if (d.checked) d.mean /= d.checked;
  return d;
}

TEST(LineAo, SparseSumsMatchTheBinByBinFrontToBackBlend) {
  std::vector<glm::vec2> at;
  std::uint64_t state = 12345;
  auto next = [&] { state = state * 6364136223846793005ull + 1442695040888963407ull; return float(state >> 40) / float(1 << 24); };
  for (int i = 0; i < 60; ++i) at.push_back({0.3f + 0.4f * next(), 0.3f + 0.4f * next()});
  const LineSet s = lines_along_z(at);
  const LineAoParams p = small_params();
  const BlendDifference d = difference_from_bin_by_bin_blend(s, p, compute_line_ao(s, p, cpu()), 2);
  ASSERT_GT(d.checked, 100);
  EXPECT_LT(d.worst, 1e-5) << "mean " << d.mean;
}

// Centre voxels next to each other along x are summed as runs (of up to 8) that share rows and
// read past their rows' ends, from 64-bit occupancy masks: rows of 1 to 13 neighbouring lines
// at both edges of a 96-voxel grid and across x = 64, where the masks' words meet; with reaches
// whose rows fit one 64-bit window (6; 28, exactly 64 for a run of 8) and do not (29).
TEST(LineAo, RunsOfNeighbouringCentresMatchTheBinByBinBlend) {
  constexpr int kVoxels = 96;
  std::vector<glm::vec2> at;
  for (int run = 1; run <= 13; ++run) {
    const int x0 = run % 4 == 0 ? 0 : (run % 4 == 1 ? kVoxels - run : 58 + (run % 3) * 2);
    for (int k = 0; k < run; ++k) at.push_back({(0.5f + float(x0 + k)) / kVoxels, (10.5f + float(2 * run)) / kVoxels});
  }
  const LineSet s = lines_along_z(at, 100);  // voxel i holds x = (i + 0.5) / 96; vertices 0.58 voxels apart
  for (float reach : {6.f, 28.f, 29.f}) {
    LineAoParams p = small_params();
    p.voxels = kVoxels;
    p.max_distance = reach;
    const LineAo ao = compute_line_ao(s, p, cpu());
    const BlendDifference d = difference_from_bin_by_bin_blend(s, p, ao, 2, 2);
    ASSERT_GT(d.checked, 100);
    EXPECT_LT(d.worst, 1e-5) << "reach " << reach << ", mean " << d.mean;
  }
}

TEST(LineAo, TheCoarseApproximationStaysNearTheExactMethod) {
  std::vector<glm::vec2> bundle;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) bundle.push_back({0.5f + 0.03f * float(i), 0.5f + 0.03f * float(j)});
  const LineSet s = lines_along_z(bundle);
  LineAoParams p = small_params();
  p.voxels = 64, p.max_distance = 12.f;
  const LineAo exact = compute_line_ao(s, p, cpu());
  p.coarsen = 2;
  const LineAo coarse = compute_line_ao(s, p, cpu());
  double sum = 0.0, exact_sum = 0.0;
  for (std::size_t v = 2; v < s.vertex_count(); ++v)
    for (std::size_t h = 0; h < 6; ++h) sum += std::abs(double(exact.per_vertex[v][h]) - double(coarse.per_vertex[v][h])), exact_sum += double(exact.per_vertex[v][h]);
  const double n = double(6 * (s.vertex_count() - 2));
  EXPECT_GT(exact_sum / n, 0.2);
  EXPECT_LT(sum / n, 0.1) << "mean occlusion " << exact_sum / n;
  EXPECT_LT(coarse.voxels_computed, exact.voxels_computed);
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
