#include <cmath>

#include <gtest/gtest.h>

#include "core/vector_field.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

// An affine field v = A p + b is reproduced exactly by trilinear interpolation.
glm::vec3 affine(glm::vec3 p) { return glm::vec3(2 * p.x - p.y + 0.5f, 3 * p.z, p.x + p.y + p.z - 1); }

TEST(VectorField, TrilinearSamplingIsExactForAffineFields) {
  const VectorField f = sample_field({5, 4, 3}, Box{{-1, 0, 2}, {3, 1.5f, 4}}, affine);
  for (glm::vec3 p : {glm::vec3(0.3f, 0.7f, 2.9f), glm::vec3(-1, 0, 2), glm::vec3(3, 1.5f, 4), glm::vec3(2.99f, 0.01f, 3.5f)}) {
    glm::vec3 v;
    ASSERT_TRUE(sample(f, p, v));
    const glm::vec3 e = affine(p);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], e[k], 1e-5f) << "component " << k;
  }
}

TEST(VectorField, EveryCellSamplesExactlyIncludingTheLastOnes) {
  // The host path reads corners 16 bytes at a time except near the end of the array: both
  // paths must agree with the affine field everywhere.
  const VectorField f = sample_field({4, 3, 3}, Box{{0, 0, 0}, {3, 2, 2}}, affine);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x)
        for (glm::vec3 t : {glm::vec3(0.5f), glm::vec3(0.99f), glm::vec3(0.01f, 0.7f, 0.3f)}) {
          const glm::vec3 p = glm::vec3(x, y, z) + t;
          glm::vec3 v;
          ASSERT_TRUE(sample(f, p, v));
          for (int k = 0; k < 3; ++k) ASSERT_NEAR(v[k], affine(p)[k], 1e-5f) << "cell " << x << "," << y << "," << z;
        }
}

TEST(VectorField, SamplingOutsideOrAtNanFails) {
  const VectorField f = uniform_field({3, 3, 3});
  glm::vec3 v;
  EXPECT_FALSE(sample(f, {1.0001f, 0, 0}, v));
  EXPECT_FALSE(sample(f, {0, -1.01f, 0}, v));
  EXPECT_FALSE(sample(f, {NAN, 0, 0}, v));
  EXPECT_TRUE(contains(f, {1, 1, 1}));
  EXPECT_FALSE(contains(f, {1, 1, 1.01f}));
}

TEST(VectorField, BoundsFollowOriginSpacingAndDims) {
  VectorField f;
  f.dims = {3, 5, 2};
  f.origin = {1, 2, 3};
  f.spacing = {0.5f, 0.25f, 2};
  const Box b = bounds(f);
  EXPECT_EQ(b.lower, glm::vec3(1, 2, 3));
  EXPECT_EQ(b.upper, glm::vec3(2, 3, 5));
}

TEST(VectorField, ValidateNamesTheProblem) {
  VectorField f = uniform_field({3, 3, 3});
  f.samples[13].y = NAN;
  try {
    validate(f);
    FAIL() << "NaN sample accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid index 1,1,1"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(validate(f, /*allow_non_finite=*/true));
  f.dims = {1, 3, 3};
  EXPECT_THROW(validate(f, true), std::invalid_argument);
}

TEST(AnalyticFields, TornadoMatchesCrawfisFormulaAtAKnownPoint) {
  // At z = 0 the funnel centre is (0.5 + 0.1 sin 0, 0.5 + 0.1 cos 0) = (0.5, 0.6), r = 0.1,
  // r2 = 0.2. At (0.5, 0.8, 0): distance 0.2, |r - d| = 0.1 <= r2 so scale = 1, z0 = 0.01,
  // d' = sqrt(0.04 + 1e-4), scale = (0.3 - d') / d'.
  const double d = std::sqrt(0.04 + 1e-4), s = (0.3 - d) / d;
  const glm::vec3 v = tornado_velocity({0.5f, 0.8f, 0.f}, 0.f);
  EXPECT_NEAR(v.x, s * 0.2 + 0.1 * 0.0, 1e-6);
  EXPECT_NEAR(v.y, s * -0.0 + 0.1 * 0.2, 1e-6);
  EXPECT_NEAR(v.z, s * 0.01, 1e-6);
}

TEST(AnalyticFields, UnknownNameListsTheBuiltIns) {
  try {
    make_named_field("vortex", {4, 4, 4});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tornado, abc"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
