#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/volumetric_opacity.h"

namespace fc {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A tube along x with glyph axes y (normal) and z (binormal), world radius 2.
GlyphPlaneRay ray_through(glm::vec3 point, glm::vec3 dir) {
  return glyph_plane_ray(point, glm::normalize(dir), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 2.f, 1.f);
}

TEST(VolumetricOpacity, PerpendicularRayThroughTheCentre) {
  const GlyphPlaneRay r = ray_through({0, 0, 0}, {0, 1, 0});  // travels along +y
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(std::fabs(r.psi_in), kPi, 1e-5f);  // enters at y = -1
  EXPECT_NEAR(r.psi_out, 0.f, 1e-6f);            // leaves at y = +1
  EXPECT_FLOAT_EQ(r.inv_sin, 1.f);
}

TEST(VolumetricOpacity, ObliqueRayDividesBySineAndGrazingIsClamped) {
  const float s30 = std::sin(kPi / 6);
  const GlyphPlaneRay r = ray_through({0, 0.5f, 0}, {std::cos(kPi / 6), 0, s30});  // 30 degrees to the tube
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.inv_sin, 2.f, 1e-5f);
  // In the plane the ray runs along +z at y = 0.25 (0.5 world / scale 2).
  EXPECT_NEAR(std::cos(r.psi_in), 0.25f, 1e-5f);
  EXPECT_NEAR(std::sin(r.psi_in), -std::sqrt(1 - 0.0625f), 1e-5f);
  EXPECT_NEAR(std::sin(r.psi_out), std::sqrt(1 - 0.0625f), 1e-5f);
  EXPECT_FLOAT_EQ(ray_through({0, 0, 0}, {1, 0.01f, 0}).inv_sin, kMaxInvSin);
  EXPECT_NEAR(traveled_distance(1.5f, 2.f, 2.f), 6.f, 1e-6f);
}

TEST(VolumetricOpacity, MissingRayAndBeersLaw) {
  EXPECT_FALSE(ray_through({0, 2.5f, 0}, {0, 0, 1}).hit);  // passes at 1.25 radii
  EXPECT_FLOAT_EQ(beer_opacity(0.f, 3.f), 0.f);
  EXPECT_NEAR(beer_opacity(std::log(2.f), 1.f), 0.5f, 1e-6f);
  EXPECT_NEAR(beer_opacity(1.f, 2.f), 1.f - std::exp(-2.f), 1e-6f);
}

}  // namespace
}  // namespace fc
