#include <gtest/gtest.h>

#include "core/pulse.h"

namespace fc {
namespace {

// Segments of 0.05 along a line, length 0.2 and spacing 0.1 (period 0.3): the segment middles
// are 0.025, 0.075, ...; in the active zone x = middle / 0.2.
TEST(Pulse, PerSegmentValuesMatchTheTables) {
  const float middles[] = {0.025f, 0.075f, 0.125f, 0.175f, 0.225f, 0.275f, 0.325f};
  const float up[] = {0.125f, 0.375f, 0.625f, 0.875f, 1.f, 1.f, 0.125f};
  const float down[] = {0.875f, 0.625f, 0.375f, 0.125f, 1.f, 1.f, 0.875f};
  const float triangle[] = {0.25f, 0.75f, 0.75f, 0.25f, 1.f, 1.f, 0.25f};
  const float dash[] = {0.f, 0.f, 0.f, 0.f, 1.f, 1.f, 0.f};
  for (int i = 0; i < 7; ++i) {
    const float s0 = middles[i] - 0.025f, s1 = middles[i] + 0.025f;
    EXPECT_NEAR(segment_pulse_factor({PulseMode::StairUp, 0.2f, 0.1f}, s0, s1, 0.f), up[i], 1e-5f) << i;
    EXPECT_NEAR(segment_pulse_factor({PulseMode::StairDown, 0.2f, 0.1f}, s0, s1, 0.f), down[i], 1e-5f) << i;
    EXPECT_NEAR(segment_pulse_factor({PulseMode::StairTriangle, 0.2f, 0.1f}, s0, s1, 0.f), triangle[i], 1e-5f) << i;
    EXPECT_NEAR(segment_pulse_factor({PulseMode::Dash, 0.2f, 0.1f}, s0, s1, 0.f), dash[i], 1e-5f) << i;
  }
}

TEST(Pulse, PhaseMovesThePatternByPhaseTimesPeriod) {
  const Pulse p{PulseMode::StairUp, 0.2f, 0.1f};
  for (float phase : {0.f, 0.25f, 0.5f, 0.9f})
    for (float s = 0.f; s < 1.f; s += 0.0137f) {
      EXPECT_NEAR(pulse_factor(p, s + phase * 0.3f, phase), pulse_factor(p, s, 0.f), 1e-4f) << s << " " << phase;
    }
  // A whole phase is a whole period: the same pattern.
  EXPECT_NEAR(pulse_factor(p, 0.05f, 1.f), pulse_factor(p, 0.05f, 0.f), 1e-6f);
  // Degenerate zones leave everything as it was.
  EXPECT_EQ(pulse_factor({PulseMode::Dash, 0.f, 0.1f}, 0.05f, 0.f), 1.f);
}

}  // namespace
}  // namespace fc
