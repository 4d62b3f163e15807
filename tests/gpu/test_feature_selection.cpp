#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/attributes/feature_selection.h"

namespace fc {
namespace {

float mean_of(const LineSet& s, const char* name, std::size_t line) {
  const Attribute& a = *s.find_vertex_attribute(name);
  float sum = 0.f;
  for (std::uint32_t v = s.offsets[line]; v < s.offsets[line + 1]; ++v) sum += a.values[v];
  return sum / float(s.offsets[line + 1] - s.offsets[line]);
}

TEST(FeatureSelection, PercentileRanks) {
  // Sorted: 1 (rank 0), 2 and 2 (tied at 1/4), 3 (3/4), 100 (1): the outlier is just the top.
  EXPECT_EQ(percentile_ranks({3.f, 1.f, 2.f, 100.f, 2.f}), (std::vector<float>{0.75f, 0.f, 0.25f, 1.f, 0.25f}));
  EXPECT_EQ(percentile_ranks({NAN, 5.f}), (std::vector<float>{0.f, 1.f}));
}

// A long straight line, a stretched helix (torsion high, curvature low: a vortex core), and a
// short tight arc (curvature high, short: turbulence).
TEST(FeatureSelection, VortexCoresAndTurbulenceWhereThePaperFindsThem) {
  const Backend backend = Backend::cpu(1);
  LineSet s;
  std::vector<glm::vec3> straight, helix, arc;
  for (int i = 0; i < 60; ++i) straight.push_back({0.05f * float(i), 0.f, 0.f});
  for (int i = 0; i < 60; ++i) {
    const float u = 0.3f * float(i);
    helix.push_back({0.3f * std::cos(u), 0.3f * std::sin(u), 0.2f * u});
  }
  for (int i = 0; i < 12; ++i) {
    const float u = 0.3f * float(i);
    arc.push_back({0.02f * std::cos(u), 2.f + 0.02f * std::sin(u), 0.f});
  }
  append_line(s, straight.data(), straight.size());
  append_line(s, helix.data(), helix.size());
  append_line(s, arc.data(), arc.size());
  compute_curve_attributes(s, backend);
  compute_feature_selections(s, backend);
  const float vortex[3] = {mean_of(s, "vortex_core", 0), mean_of(s, "vortex_core", 1), mean_of(s, "vortex_core", 2)};
  const float turbulence[3] = {mean_of(s, "turbulence", 0), mean_of(s, "turbulence", 1), mean_of(s, "turbulence", 2)};
  EXPECT_GT(vortex[1], vortex[0]);
  EXPECT_GT(vortex[1], vortex[2]);
  EXPECT_GT(turbulence[2], turbulence[0]);
  EXPECT_GT(turbulence[2], turbulence[1]);
  EXPECT_NEAR(mean_of(s, "not_vortex_core", 1), 1.f - vortex[1], 1e-5f);
  // A single noisy vertex of torsion on the straight line (three times the helix's) does not
  // make that vertex a full vortex core: the selection reads torsion averaged along the line
  // over 9 vertices, so it ranks below the helix's torsion (alone it would rank first, and with
  // the line's zero curvature score 1).
  LineSet spiked = s;
  for (Attribute& a : spiked.vertex_attributes)
    if (a.name == "torsion") a.values[30] = 3.f * a.values[spiked.offsets[1] + 30];
  compute_feature_selections(spiked, backend);
  EXPECT_LT(spiked.find_vertex_attribute("vortex_core")->values[30], 0.6f);
  EXPECT_LT(spiked.find_vertex_attribute("torsion_rank")->values[30], spiked.find_vertex_attribute("torsion_rank")->values[spiked.offsets[1] + 30]);
  EXPECT_GT(mean_of(s, "torsion_rank", 1), mean_of(s, "torsion_rank", 0));
  LineSet bare;
  append_line(bare, straight.data(), straight.size());
  EXPECT_THROW(compute_feature_selections(bare, backend), std::invalid_argument);
}

}  // namespace
}  // namespace fc
