#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/moment_oit.h"

namespace fc {
namespace {

struct Layer {
  float z, alpha;
};

// Exact transmittance in front of each layer against the moment estimate.
float worst_error(const std::vector<Layer>& layers) {
  PowerMoments4 m;
  for (const Layer& l : layers) add_fragment(m, l.z, l.alpha);
  float worst = 0.f;
  for (const Layer& l : layers) {
    float exact = 1.f;
    for (const Layer& o : layers)
      if (o.z < l.z) exact *= 1.f - o.alpha;
    worst = std::max(worst, std::fabs(transmittance_at(m, l.z) - exact));
  }
  return worst;
}

TEST(MomentOit, SingleLayerIsSeenUnoccludedAndTotalIsExact) {
  PowerMoments4 m;
  add_fragment(m, 0.2f, 0.6f);
  EXPECT_NEAR(total_transmittance(m), 0.4f, 1e-6f);
  // The layer's own transmittance is between the bounds 1 and 0.4, at the overestimation blend.
  const float t = transmittance_at(m, 0.2f);
  EXPECT_NEAR(t, std::exp(-m.b0 * kMomentOverestimation), 1e-3f);
  EXPECT_NEAR(transmittance_at(m, 0.9f), 0.4f, 1e-3f);  // far behind: everything in front
  EXPECT_NEAR(transmittance_at(m, -0.9f), 1.f, 1e-3f);  // far in front: nothing
}

// A grey value per layer composited exactly (sorted "over") and with moments (MBOIT's
// normalized sum over the reconstructed transmittances, times the exact total coverage), for
// the float 4-moment path (PowerMoments4) or the double 2n-moment one (PowerMoments).
template <class Moments>
std::pair<double, double> composites(Moments m, const std::vector<Layer>& layers, const std::vector<float>& grey) {
  for (const Layer& l : layers) add_fragment(m, l.z, l.alpha);
  double exact = 0, sum = 0, weight = 0, total = 1;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    double t = 1;
    for (const Layer& o : layers)
      if (o.z < layers[i].z) t *= 1 - o.alpha;
    exact += grey[i] * layers[i].alpha * t;
    const double tm = transmittance_at(m, layers[i].z);
    sum += grey[i] * layers[i].alpha * tm;
    weight += layers[i].alpha * tm;
    total *= 1 - layers[i].alpha;
  }
  return {exact, sum / weight * (1 - total)};
}

TEST(MomentOit, LayerStacksStayCloseToTheExactTransmittance) {
  // Raw transmittances carry MBOIT's deliberate overestimation (each fragment dims itself a
  // little, 1 - exp(-0.25 a) at most)...
  EXPECT_LT(worst_error({{-0.6f, 0.5f}, {0.1f, 0.5f}}), 0.2f);
  EXPECT_LT(worst_error({{-0.8f, 0.3f}, {-0.2f, 0.4f}, {0.5f, 0.6f}}), 0.2f);
  // ...which the normalization largely cancels in the composite.
  for (const auto& [layers, grey] : std::vector<std::pair<std::vector<Layer>, std::vector<float>>>{
           {{{-0.6f, 0.5f}, {0.1f, 0.5f}}, {1.f, 0.f}},
           {{{-0.6f, 0.5f}, {0.1f, 0.5f}}, {0.f, 1.f}},
           {{{-0.8f, 0.3f}, {-0.2f, 0.4f}, {0.5f, 0.6f}}, {1.f, 0.2f, 0.6f}}}) {
    const auto [exact, moments] = composites(PowerMoments4{}, layers, grey);
    EXPECT_NEAR(moments, exact, 0.06f);
  }
  // Order does not matter: the same layers added in another order give the same moments.
  PowerMoments4 a, b;
  add_fragment(a, -0.3f, 0.4f);
  add_fragment(a, 0.6f, 0.7f);
  add_fragment(b, 0.6f, 0.7f);
  add_fragment(b, -0.3f, 0.4f);
  EXPECT_NEAR(transmittance_at(a, 0.6f), transmittance_at(b, 0.6f), 1e-6f);
}

// Stacks of layers (depth, alpha) with a grey value each.
const std::vector<std::pair<std::vector<Layer>, std::vector<float>>> kStacks{
    {{{-0.8f, 0.3f}, {-0.2f, 0.4f}, {0.5f, 0.6f}}, {1.f, 0.2f, 0.6f}},
    {{{-0.9f, 0.4f}, {-0.5f, 0.4f}, {0.f, 0.4f}, {0.4f, 0.4f}, {0.8f, 0.4f}}, {0.f, 1.f, 0.f, 1.f, 0.f}},
    {{{-0.7f, 0.6f}, {-0.1f, 0.2f}, {0.3f, 0.5f}, {0.9f, 0.7f}}, {0.3f, 1.f, 0.1f, 0.8f}}};

// The composite error of 2n power (or trigonometric) moments on stacks of layers.
template <class Moments = PowerMoments>
double composite_error(int n, const std::vector<Layer>& layers, const std::vector<float>& grey) {
  Moments m;
  m.n = n;
  const auto [exact, moments] = composites(m, layers, grey);
  return std::fabs(moments - exact);
}

TEST(MomentOit, MoreMomentsGiveSmallerErrors) {
  const auto& stacks = kStacks;
  double e[3] = {0, 0, 0};
  for (const auto& [layers, grey] : stacks)
    for (int n = 2; n <= 4; ++n) e[n - 2] += composite_error(n, layers, grey);
  RecordProperty("errors_4_6_8", std::to_string(e[0]) + " " + std::to_string(e[1]) + " " + std::to_string(e[2]));
  EXPECT_LT(e[1], e[0]) << "6 moments should beat 4";
  EXPECT_LT(e[2], e[1]) << "8 moments should beat 6";
  // The double-precision 4-moment path agrees with the float one.
  PowerMoments d;
  PowerMoments4 f;
  for (const Layer& l : stacks[0].first) {
    add_fragment(d, l.z, l.alpha);
    add_fragment(f, l.z, l.alpha);
  }
  for (float z : {-0.5f, 0.f, 0.6f}) EXPECT_NEAR(transmittance_at(d, z), transmittance_at(f, z), 2e-3) << z;
}

TEST(MomentOit, TrigonometricMomentsBoundTheTransmittance) {
  // One layer: in front of it nothing, behind it all of it, at it the overestimated share.
  TrigonometricMoments one;
  add_fragment(one, 0.2, 0.6);
  EXPECT_NEAR(transmittance_at(one, -0.7), 1.0, 1e-3);
  EXPECT_NEAR(transmittance_at(one, 0.8), 0.4, 1e-3);
  EXPECT_NEAR(transmittance_at(one, 0.2), std::exp(-one.b0 * kMomentOverestimation), 1e-3);
  // The nearest and farthest depths stay apart across the wrapping zone.
  EXPECT_LT(phase_of(1.0) - phase_of(-1.0), 2.0 * 3.14159265358979 - kWrappingZone + 1e-12);
  TrigonometricMoments ends;
  add_fragment(ends, -1.0, 0.5);
  add_fragment(ends, 1.0, 0.5);
  EXPECT_NEAR(transmittance_at(ends, 0.0), 0.5, 0.02);
  // Composite errors are small and shrink from 2 to 3 to 4 trigonometric moments (4, 6, 8 reals).
  double e[3] = {0, 0, 0};
  for (const auto& [layers, grey] : kStacks)
    for (int n = 2; n <= 4; ++n) e[n - 2] += composite_error<TrigonometricMoments>(n, layers, grey);
  RecordProperty("errors_trig_2_3_4", std::to_string(e[0]) + " " + std::to_string(e[1]) + " " + std::to_string(e[2]));
  EXPECT_LT(e[0], 0.3);
  EXPECT_LT(e[1], e[0]);
  EXPECT_LT(e[2], e[1]);
}

TEST(MomentOit, MomentDepthIsLogDistanceOverTheRange) {
  EXPECT_FLOAT_EQ(moment_depth(1.f, 1.f, 100.f), -1.f);
  EXPECT_FLOAT_EQ(moment_depth(100.f, 1.f, 100.f), 1.f);
  EXPECT_NEAR(moment_depth(10.f, 1.f, 100.f), 0.f, 1e-6f);
  EXPECT_FLOAT_EQ(moment_depth(0.5f, 1.f, 100.f), -1.f);  // clamped
}

TEST(MomentOit, EmptyPixelIsFullyTransmissive) {
  EXPECT_EQ(transmittance_at(PowerMoments4{}, 0.f), 1.f);
  EXPECT_EQ(total_transmittance(PowerMoments4{}), 1.f);
}

}  // namespace
}  // namespace fc
