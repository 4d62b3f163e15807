#include <cmath>

#include <gtest/gtest.h>

#include "gpu/attributes/curve_attributes.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

// r(u) = (R cos u, R sin u, c u): curvature R/(R^2+c^2), torsion c/(R^2+c^2).
LineSet helix(float R, float c, int n, float du, bool uneven) {
  std::vector<glm::vec3> pts;
  for (int i = 0; i < n; ++i) {
    const float u0 = float(i) * du;
    const float u = uneven ? u0 + 3.f * du * std::sin(0.05f * float(i)) : u0;  // spacing varies 0.85..1.15 du, smoothly as RK45 steps do
    pts.emplace_back(R * std::cos(u), R * std::sin(u), c * u);
  }
  LineSet s;
  append_line(s, pts.data(), pts.size());
  return s;
}

void expect_helix_values(bool uneven, float tol) {
  const float R = 1.f, c = 0.5f;
  LineSet s = helix(R, c, 300, 0.05f, uneven);
  compute_curve_attributes(s, cpu());
  const auto& k = s.find_vertex_attribute("curvature")->values;
  const auto& t = s.find_vertex_attribute("torsion")->values;
  const float kk = R / (R * R + c * c), tt = c / (R * R + c * c);
  for (std::size_t i = 2; i + 2 < k.size(); ++i) {
    ASSERT_NEAR(k[i], kk, tol * kk) << "curvature at " << i;
    ASSERT_NEAR(t[i], tt, tol * tt) << "torsion at " << i;
  }
  EXPECT_NEAR(s.find_line_attribute("curvature_mean")->values[0], kk, 0.02f * kk);
  EXPECT_NEAR(s.find_line_attribute("torsion_mean")->values[0], tt, 0.02f * tt);  // ends use one-sided stencils
}

TEST(CurveAttributes, HelixCurvatureAndTorsionMatchTheAnalyticValues) { expect_helix_values(false, 3e-3f); }
TEST(CurveAttributes, HelixWithUnevenSpacing) { expect_helix_values(true, 1e-2f); }

TEST(CurveAttributes, StraightLineHasArcLengthAndNoCurvature) {
  LineSet s;
  const glm::vec3 p[] = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {6, 0, 0}};
  append_line(s, p, 4);
  compute_curve_attributes(s, cpu());
  EXPECT_EQ(s.find_vertex_attribute("arc_length")->values, (std::vector<float>{0, 1, 3, 6}));
  EXPECT_EQ(s.find_vertex_attribute("t")->values, (std::vector<float>{0, 1.f / 6, 0.5f, 1}));
  for (float k : s.find_vertex_attribute("curvature")->values) EXPECT_EQ(k, 0.f);
  for (float t : s.find_vertex_attribute("torsion")->values) EXPECT_EQ(t, 0.f);
  EXPECT_EQ(s.find_line_attribute("length")->values[0], 6.f);
  EXPECT_EQ(s.find_line_attribute("vertex_count")->values[0], 4.f);
  EXPECT_EQ(s.find_line_attribute("segment_length_min")->values[0], 1.f);
  EXPECT_EQ(s.find_line_attribute("segment_length_max")->values[0], 3.f);
  EXPECT_EQ(s.find_line_attribute("segment_length_mean")->values[0], 2.f);
}

TEST(CurveAttributes, RepeatedPointsGiveNoNan) {
  LineSet s;
  const glm::vec3 p[] = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  append_line(s, p, 5);
  compute_curve_attributes(s, cpu());
  for (const Attribute& a : s.vertex_attributes)
    for (float v : a.values) EXPECT_TRUE(std::isfinite(v)) << a.name;
}

TEST(FieldAttributes, RigidRotationHasVorticityTwoOmegaAndNoHelicity) {
  const VectorField f = rotation_field({5, 5, 5}, 1.5f);
  LineSet s;
  const glm::vec3 p[] = {{0.5f, 0, 0}, {0, 0.5f, 0.2f}, {-0.3f, -0.3f, -0.9f}};
  append_line(s, p, 3);
  compute_field_attributes(s, f, cpu());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.find_vertex_attribute("vorticity_magnitude")->values[i], 3.f, 1e-4f);
    EXPECT_NEAR(s.find_vertex_attribute("normalized_helicity")->values[i], 0.f, 1e-5f);
    EXPECT_NEAR(s.find_vertex_attribute("velocity_magnitude")->values[i], 1.5f * std::hypot(p[i].x, p[i].y), 1e-5f);
  }
}

TEST(FieldAttributes, AbcFlowIsBeltrami) {
  const VectorField f = abc_field({64, 64, 64});
  LineSet s;
  const glm::vec3 p[] = {{1, 2, 3}, {4, 0.5f, 5.5f}, {2.5f, 2.5f, 2.5f}};
  append_line(s, p, 3);
  compute_field_attributes(s, f, cpu());
  for (float h : s.find_vertex_attribute("normalized_helicity")->values) EXPECT_NEAR(h, 1.f, 1e-2f);
}

}  // namespace
}  // namespace fc
