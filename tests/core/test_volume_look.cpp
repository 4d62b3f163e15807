#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/volume_look.h"

namespace fc {
namespace {

// §5.2: the table repeats every period of advection time and moves downstream with the phase:
// a quarter phase at one cycle carries the pattern a quarter period further along the flow.
TEST(VolumeLook, TheOpacityTableRepeatsAndMovesDownstreamWithThePhase) {
  const OpacityTable bands{opacity_table("bands", 256), 0.5f, 1.f};
  EXPECT_FLOAT_EQ(table_factor(bands, 0.1f, 0.f), 1.f);   // the first half of the period
  EXPECT_FLOAT_EQ(table_factor(bands, 0.35f, 0.f), 0.f);  // the second
  EXPECT_FLOAT_EQ(table_factor(bands, 0.6f, 0.f), 1.f);   // the next period
  for (float t : {0.05f, 0.2f, 0.33f, 0.47f})
    EXPECT_NEAR(table_factor(bands, t + 0.125f, 0.25f), table_factor(bands, t, 0.f), 1e-5f) << t;
  const OpacityTable upstream{bands.values, 0.5f, -1.f};
  EXPECT_NEAR(table_factor(upstream, 0.2f - 0.125f, 0.25f), table_factor(bands, 0.2f, 0.f), 1e-5f);
  EXPECT_FLOAT_EQ(table_factor(OpacityTable{}, 3.f, 0.7f), 1.f);  // none: all paint
  // Linear between entries, wrapping at the period's end.
  const OpacityTable two{{0.f, 1.f}, 1.f, 0.f};
  EXPECT_NEAR(table_factor(two, 0.5f, 0.f), 0.5f, 1e-6f);
  EXPECT_NEAR(table_factor(two, 0.f, 0.f), 0.5f, 1e-6f);  // between the last entry and the first
}

TEST(VolumeLook, BuiltInTablesAndTheReleaseAge) {
  const std::vector<float> puffs = opacity_table("puffs", 64);
  EXPECT_GT(puffs[32], 0.95f);  // a puff in the middle of the period
  EXPECT_LT(puffs[0], 0.01f);
  const std::vector<float> saw = opacity_table("saw", 4);
  EXPECT_EQ(saw, (std::vector<float>{0.125f, 0.375f, 0.625f, 0.875f}));
  try {
    opacity_table("smoke");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'smoke' is not an opacity table (puffs, bands, saw)");
  }
  VolumeLook look;
  EXPECT_LT(release_age(look, 0.3f), 0.f);  // no release: all paint shown
  look.age_from = 0.f, look.age_to = 2.f;
  EXPECT_FLOAT_EQ(release_age(look, 0.5f), 1.f);
  look.table.period = 0.f;
  EXPECT_THROW(validate(look), std::invalid_argument);
}

// §5.3: the Poisson dots are the same every time, about cells x cells of them, and tile: a dot
// cut by one edge goes on at the opposite edge.
TEST(VolumeLook, ThePoissonDotsAreReproducibleAndTile) {
  const glm::vec4 white(1.f);
  const InflowTexture a = detail_pattern("dots", 128, white, 6), b = detail_pattern("dots", 128, white, 6);
  EXPECT_TRUE(a == b);
  std::size_t painted = 0;
  for (const glm::vec4& t : a.texels) painted += t.a > 0.f;
  // Each dot covers pi (0.3 / 6)^2 of the tile; dart throwing at spacing 1/6 places 0.4 to 1.2 x 36.
  const double per_dot = 3.14159 * std::pow(0.3 * 128.0 / 6.0, 2.0);
  EXPECT_GT(double(painted) / per_dot, 0.4 * 36);
  EXPECT_LT(double(painted) / per_dot, 1.2 * 36);
  // Its dots as connected pieces, with and without wrapping at the edges: on the torus every
  // piece is a whole dot; cut at the edges, some are halves.
  auto pieces = [&](bool wrap, std::vector<int>& sizes) {
    std::vector<int> seen(a.texels.size(), 0);
    sizes.clear();
    for (int start = 0; start < 128 * 128; ++start) {
      if (seen[std::size_t(start)] || !(a.texels[std::size_t(start)].a > 0.f)) continue;
      std::vector<int> stack{start};
      seen[std::size_t(start)] = 1;
      int size = 0;
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        ++size;
        const int i = k % 128, j = k / 128;
        for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          int x = i + di, y = j + dj;
          if (wrap) x = (x + 128) % 128, y = (y + 128) % 128;
          if (x < 0 || y < 0 || x >= 128 || y >= 128) continue;
          const int n = y * 128 + x;
          if (!seen[std::size_t(n)] && a.texels[std::size_t(n)].a > 0.f) seen[std::size_t(n)] = 1, stack.push_back(n);
        }
      }
      sizes.push_back(size);
    }
  };
  std::vector<int> torus, cut;
  pieces(true, torus);
  pieces(false, cut);
  EXPECT_GT(cut.size(), torus.size());  // some dots cross an edge, and go on at the opposite one
  for (int size : torus) EXPECT_GT(double(size), 0.7 * per_dot);
  EXPECT_THROW(detail_pattern("waves", 64, white, 4), std::invalid_argument);
  const InflowTexture grid = detail_pattern("grid", 64, white, 4);
  EXPECT_GT(grid.at(0, 5).a, 0.f);   // on a line
  EXPECT_EQ(grid.at(8, 8).a, 0.f);   // inside a cell
}

}  // namespace
}  // namespace fc
