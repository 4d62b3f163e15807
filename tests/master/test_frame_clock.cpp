#include <thread>

#include <gtest/gtest.h>

#include "master/frame_clock.h"

namespace fc {
namespace {

TEST(FrameClock, FixedTimestepIsFrameExactAndPhaseWraps) {
  const FrameClock clock(0.5, 2.0);
  EXPECT_TRUE(clock.fixed());
  EXPECT_DOUBLE_EQ(clock.time(0), 0.0);
  EXPECT_DOUBLE_EQ(clock.time(7), 3.5);
  EXPECT_FLOAT_EQ(clock.phase(clock.time(3)), 0.75f);
  EXPECT_FLOAT_EQ(clock.phase(clock.time(4)), 0.f);  // a whole period
  EXPECT_FLOAT_EQ(clock.phase(clock.time(5)), 0.25f);
}

TEST(FrameClock, RealTimeAdvancesWithTheWallClock) {
  const FrameClock clock(std::nullopt, 10.0);
  EXPECT_FALSE(clock.fixed());
  const double a = clock.time(0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double b = clock.time(0);  // the frame number does not matter in real time
  EXPECT_GE(b - a, 0.015);
}

}  // namespace
}  // namespace fc
