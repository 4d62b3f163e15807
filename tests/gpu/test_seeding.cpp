#include <set>

#include <gtest/gtest.h>

#include "gpu/seed/seeding.h"

namespace fc {
namespace {

TEST(Seeding, StratifiedIsDeterministicAndCountsExactly) {
  const Box box{{0, 0, 0}, {2, 1, 1}};
  const auto a = seed_stratified(box, 1000, 7), b = seed_stratified(box, 1000, 7), c = seed_stratified(box, 1000, 8);
  EXPECT_EQ(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Seeding, EveryStratumGetsOneOrTwoSeeds) {
  const Box box{{-1, 0, 2}, {3, 1, 4}};
  for (std::size_t n : {1u, 7u, 64u, 1000u, 1234u}) {
    const glm::ivec3 k = stratified_grid(box, n);
    const std::size_t strata = std::size_t(k.x) * k.y * k.z;
    ASSERT_LE(strata, n);
    ASSERT_GT(2 * strata, n) << "too few strata for " << n;
    std::vector<int> hits(strata, 0);
    for (const glm::vec3& p : seed_stratified(box, n, 3)) {
      const glm::vec3 g = (p - box.lower) / box.size() * glm::vec3(k);
      const glm::ivec3 i = glm::clamp(glm::ivec3(g), glm::ivec3(0), k - 1);
      ASSERT_TRUE(p.x >= box.lower.x && p.x <= box.upper.x && p.y >= box.lower.y && p.y <= box.upper.y && p.z >= box.lower.z && p.z <= box.upper.z);
      ++hits[std::size_t(i.x + k.x * (i.y + k.y * i.z))];
    }
    for (std::size_t s = 0; s < strata; ++s) {
      EXPECT_GE(hits[s], 1) << "stratum " << s << " of " << strata << " empty (n = " << n << ")";
      EXPECT_LE(hits[s], 2);
    }
  }
}

TEST(Seeding, StrataFollowTheBoxShape) {
  const glm::ivec3 k = stratified_grid(Box{{0, 0, 0}, {4, 1, 1}}, 256);
  EXPECT_GT(k.x, 2 * k.y);
  EXPECT_EQ(k.y, k.z);
}

TEST(Seeding, LineRakeIncludesBothEnds) {
  const auto r = seed_line_rake({0, 0, 0}, {1, 2, 3}, 5);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(r.back(), glm::vec3(1, 2, 3));
  EXPECT_EQ(r[2], glm::vec3(0.5f, 1, 1.5f));
  EXPECT_EQ(seed_line_rake({0, 0, 0}, {2, 0, 0}, 1), (std::vector<glm::vec3>{{1, 0, 0}}));
}

TEST(Seeding, PlaneRakeIsCellCentred) {
  const auto r = seed_plane_rake({0, 0, 0}, {2, 0, 0}, {0, 0, 1}, 2, 3);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r[0], glm::vec3(0.5f, 0, 1.f / 6));
  EXPECT_EQ(r[5], glm::vec3(1.5f, 0, 5.f / 6));
}

}  // namespace
}  // namespace fc
