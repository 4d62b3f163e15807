// The ranges transfer functions span: nearest-rank percentiles of an attribute's finite values,
// the window of normalized values a range covers, and which range a scene maps.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/value_range.h"

namespace fc {
namespace {

Attribute attribute_of(std::vector<float> values) {
  Attribute a{"speed", std::move(values)};
  update_range(a);
  return a;
}

TEST(ValueRange, PercentilesOfOneToAHundredAreTheFirstAndTheNinetyNinth) {
  std::vector<float> v;
  for (int i = 1; i <= 100; ++i) v.push_back(float(i));
  std::shuffle(v.begin(), v.end(), std::mt19937(7));
  v.push_back(std::numeric_limits<float>::quiet_NaN());  // ignored, as the range ignores it
  const ValueRange r = value_range(attribute_of(v));
  EXPECT_EQ(r.attribute, "speed");
  EXPECT_EQ(r.min, 1.f);
  EXPECT_EQ(r.max, 100.f);
  EXPECT_EQ(r.robust_lo, 1.f);
  EXPECT_EQ(r.robust_hi, 99.f);
  const ValueRange quartiles = value_range(attribute_of(v), 0.25f, 0.75f);
  EXPECT_EQ(quartiles.robust_lo, 25.f);
  EXPECT_EQ(quartiles.robust_hi, 75.f);
}

TEST(ValueRange, AFewOutliersDoNotStretchTheRobustRange) {
  std::vector<float> v;
  for (int i = 0; i < 1000; ++i) v.push_back(float(i) / 999.f);
  for (int i = 0; i < 5; ++i) v.push_back(1000.f);  // half a percent
  const ValueRange r = value_range(attribute_of(v));
  EXPECT_EQ(r.max, 1000.f);
  EXPECT_LE(r.robust_hi, 1.f);
  EXPECT_GT(r.robust_hi, 0.98f);
  EXPECT_LT(r.robust_lo, 0.011f);
  // Everything normalized over 0 .. 1000 sits below 0.001: the window spreads it over the map.
  const glm::vec2 w = normalized_window(r, r.robust_lo, r.robust_hi);
  EXPECT_NEAR(w.y, r.robust_hi / 1000.f, 1e-7f);
  EXPECT_NEAR(((0.5f / 1000.f) - w.x) / (w.y - w.x), (0.5f - r.robust_lo) / (r.robust_hi - r.robust_lo), 1e-4f);
}

TEST(ValueRange, WindowsAndTheRangeAScenesMaps) {
  const ValueRange r{"speed", 2.f, 6.f, 3.f, 5.f};
  EXPECT_EQ(normalized_window(r, 3.f, 5.f), glm::vec2(0.25f, 0.75f));
  EXPECT_EQ(normalized_window(r, 2.f, 10.f), glm::vec2(0.f, 2.f));
  EXPECT_EQ(mapped_range(r, std::nullopt), glm::vec2(3.f, 5.f));
  EXPECT_EQ(mapped_range(r, glm::vec2(0.f, 1.f)), glm::vec2(0.f, 1.f));
  // Most values equal: the robust range is empty, so the whole range is mapped.
  EXPECT_EQ(mapped_range(ValueRange{"x", 0.f, 4.f, 1.f, 1.f}, std::nullopt), glm::vec2(0.f, 4.f));
  // One value everywhere: every value normalized to 0 takes the middle of the map.
  const glm::vec2 w = normalized_window(ValueRange{"x", 1.f, 1.f, 1.f, 1.f}, 1.f, 1.f);
  EXPECT_FLOAT_EQ((0.f - w.x) / (w.y - w.x), 0.5f);
  // No finite value at all.
  const ValueRange none = value_range(attribute_of({std::numeric_limits<float>::infinity()}));
  EXPECT_EQ(none.robust_lo, 0.f);
  EXPECT_EQ(none.robust_hi, 0.f);
}

}  // namespace
}  // namespace fc
