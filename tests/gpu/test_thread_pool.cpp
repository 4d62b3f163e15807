#include <atomic>
#include <numeric>

#include <gtest/gtest.h>

#include "gpu/backend/backend.h"

namespace fc {
namespace {

TEST(ThreadPool, EveryIndexRunsExactlyOnce) {
  const Backend b = Backend::cpu(3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(1000 + round);
    parallel_for(b, std::int64_t(hits.size()), 7, [&](std::int64_t i) { hits[std::size_t(i)]++; });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
}

TEST(ThreadPool, ProgressIsMonotoneAndEndsAtTotal) {
  const Backend b = Backend::cpu(2);
  std::int64_t last = -1, final_done = 0;
  parallel_for(
      b, 5000, 10, [](std::int64_t) {},
      [&](std::int64_t done, std::int64_t total) {
        EXPECT_GE(done, last);
        EXPECT_EQ(total, 5000);
        last = done;
        final_done = done;
      });
  EXPECT_EQ(final_done, 5000);
}

TEST(Scan, ExclusiveScanGivesOffsets) {
  const std::uint32_t counts[] = {3, 0, 2, 5};
  std::uint32_t offsets[5];
  EXPECT_EQ(exclusive_scan(counts, 4, offsets), 10u);
  EXPECT_EQ(std::vector<std::uint32_t>(offsets, offsets + 5), (std::vector<std::uint32_t>{0, 3, 3, 5, 10}));
}

}  // namespace
}  // namespace fc
