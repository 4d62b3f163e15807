// The texture-encoded Phong model of illuminated lines (illuminated-lines paper §4) against its
// analytic form: the limits it must reach, and a bilinear lookup (what GL_LINEAR returns)
// within the texture's resolution at sampled angles.
#include <cmath>

#include <gtest/gtest.h>

#include "core/illuminated_lines.h"

namespace fc {
namespace {

// GL_LINEAR over texel centres, clamped at the borders, at u, v in [0, 1].
glm::vec2 bilinear(const std::vector<glm::vec2>& texels, int n, float u, float v) {
  const float x = std::clamp(u * float(n) - 0.5f, 0.f, float(n - 1)), y = std::clamp(v * float(n) - 0.5f, 0.f, float(n - 1));
  const int x0 = std::min(int(x), n - 2), y0 = std::min(int(y), n - 2);
  const float fx = x - float(x0), fy = y - float(y0);
  auto at = [&](int i, int j) { return texels[std::size_t(j) * std::size_t(n) + std::size_t(i)]; };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) + (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

TEST(LineShading, AnalyticModelHasThePapersLimits) {
  LineShading k;
  // Light across the line (s = 0): the synthetic normal faces it, full diffuse; viewed across
  // too (t = 0), the mirror direction is the eye: the full specular.
  EXPECT_NEAR(line_shading(k, 0.f, 0.f).x, k.ambient + k.diffuse, 1e-6f);
  EXPECT_NEAR(line_shading(k, 0.f, 0.f).y, k.specular, 1e-6f);
  // Light along the line: no diffuse, no specular.
  EXPECT_NEAR(line_shading(k, 1.f, 0.3f).x, k.ambient, 1e-6f);
  EXPECT_NEAR(line_shading(k, -1.f, 0.3f).y, 0.f, 1e-6f);
  // The diffuse term is (1 - s^2)^(p/2): at s = 0.6 and p = 2, 0.64.
  EXPECT_NEAR(line_shading(k, 0.6f, 0.f).x, k.ambient + k.diffuse * 0.64f, 1e-6f);
  k.diffuse_exponent = 4.f;
  EXPECT_NEAR(line_shading(k, 0.6f, 0.f).x, k.ambient + k.diffuse * 0.64f * 0.64f, 1e-6f);
  // V.R = sqrt(1 - s^2) sqrt(1 - t^2) - s t: 1 at t = -s (the mirror), 0 at t = s = 1/sqrt(2).
  EXPECT_NEAR(line_shading(k, 0.5f, -0.5f).y, k.specular, 1e-5f);
  EXPECT_NEAR(line_shading(k, std::sqrt(0.5f), std::sqrt(0.5f)).y, 0.f, 1e-6f);
  EXPECT_NEAR(line_shading(k, 0.3f, 0.2f).y, k.specular * std::pow(std::sqrt(0.91f * 0.96f) - 0.06f, k.shininess), 1e-6f);
}

TEST(LineShading, TextureMatchesTheModelWithinItsResolution) {
  for (int n : {64, 128}) {
    LineShading k;
    k.texture_size = n;
    k.shininess = 16.f;
    const std::vector<glm::vec2> texels = line_shading_texture(k);
    ASSERT_EQ(texels.size(), std::size_t(n * n));
    float worst = 0.f;
    for (int j = 0; j < 37; ++j)
      for (int i = 0; i < 37; ++i) {
        const float s = -0.9f + 1.8f * float(i) / 36.f, t = -0.9f + 1.8f * float(j) / 36.f;
        const glm::vec2 exact = line_shading(k, s, t);
        const glm::vec2 looked_up = bilinear(texels, n, 0.5f * s + 0.5f, 0.5f * t + 0.5f);
        worst = std::max({worst, std::abs(looked_up.x - exact.x), std::abs(looked_up.y - exact.y)});
      }
    // Linear interpolation errs by at most h^2/8 times the second derivative; with texel size
    // h = 2/n and the specular lobe's curvature (about 2 n_shininess) that is 0.016 at n = 64.
    EXPECT_LT(worst, 0.02f * (64.f / float(n)) * (64.f / float(n))) << n;
    // At texel centres the texture is the model exactly.
    const float s = (5.5f / float(n)) * 2.f - 1.f, t = (9.5f / float(n)) * 2.f - 1.f;
    EXPECT_NEAR(texels[9 * std::size_t(n) + 5].y, line_shading(k, s, t).y, 1e-6f);
  }
}

TEST(LineShading, BadParametersNameTheValue) {
  LineShading k;
  k.shininess = 0.f;
  EXPECT_THROW(validate(k), std::invalid_argument);
  try {
    k = {};
    k.texture_size = 1;
    validate(k);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("texture size"), std::string::npos);
  }
  LineGeometry g;
  g.positions = {{0, 0, 0}, {1, 0, 0}};
  g.offsets = {0, 3};
  g.color_value = g.opacity_value = g.arc_length = {0, 1};
  EXPECT_THROW(validate(g), std::invalid_argument);
  g.offsets = {0, 2};
  EXPECT_NO_THROW(validate(g));
  EXPECT_EQ(g.segment_count(), 1u);
  g.positions[1].y = NAN;
  EXPECT_THROW(validate(g), std::invalid_argument);
}

}  // namespace
}  // namespace fc
