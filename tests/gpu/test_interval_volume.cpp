#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/implicit/implicit_flow.h"
#include "gpu/implicit/interval_volume.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

// Uniform flow along +x at unit speed on [-1, 1]^3 with the inflow on face x-: u = (y + 1) / 2,
// v = (z + 1) / 2, t = x + 1, all linear in the world.
ImplicitVolume uniform_volume(int n) {
  const VectorField field = uniform_field(glm::ivec3(n), {1.f, 0.f, 0.f});
  ImplicitParams p;
  p.surfaces = {TerminationSurface{SurfaceKind::Face, 0, 0}};
  return compute_implicit_flow(field, p, Backend::cpu(2));
}

double area(const Mesh& m) {
  double a = 0.0;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::vec3 p = m.positions[m.indices[i]], q = m.positions[m.indices[i + 1]], r = m.positions[m.indices[i + 2]];
    a += 0.5 * double(glm::length(glm::cross(q - p, r - p)));
  }
  return a;
}

TEST(IntervalVolume, ALinearPhiGivesTheSlabBetweenItsTwoIsoPlanes) {
  const ImplicitVolume vol = uniform_volume(9);
  ImplicitScalar phi;  // u
  const std::vector<float> u = implicit_scalar(vol, phi);
  // 0.25 <= u <= 0.75 is -0.5 <= y <= 0.5: a slab 2 x 1 x 2.
  EXPECT_NEAR(interval_tetrahedra(vol, u, 0.25f, 0.75f).volume(), 4.0, 1e-4);
  EXPECT_NEAR(interval_tetrahedra(vol, u, 0.1f, 0.2f).volume(), 0.8, 1e-4);  // between grid planes too
  for (const float value : {0.25f, 0.75f, 0.4f}) {
    const Mesh m = iso_surface(vol, u, value, phi, 2.f);
    SCOPED_TRACE(value);
    ASSERT_GT(m.triangle_count(), 0u);
    validate(m);
    EXPECT_NEAR(area(m), 4.0, 1e-4);  // the plane across the box
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      EXPECT_NEAR(m.positions[i].y, 2.f * value - 1.f, 3.1e-5f);  // on its iso-value, to u's 16 bits (2 / 65535 in y)
      EXPECT_NEAR(m.normals[i].y, 1.f, 1e-5f);                  // towards larger u
      EXPECT_NEAR(m.ring_value[i], 0.5f * (m.positions[i].z + 1.f), 1e-4f);  // the contour's coordinate: v
      EXPECT_NEAR(m.ring_t[i], 0.5f * (m.positions[i].x + 1.f), 1e-5f);      // t over the time scale 2
    }
  }
}

TEST(IntervalVolume, ATimeSurfaceIsWhereTheFlowHasTravelledThatLong) {
  const ImplicitVolume vol = uniform_volume(9);
  ImplicitScalar phi;
  phi.kind = PhiKind::Time;
  const std::vector<float> t = implicit_scalar(vol, phi);
  const Mesh m = iso_surface(vol, t, 0.5f, phi, 2.f);
  ASSERT_GT(m.triangle_count(), 0u);
  EXPECT_NEAR(area(m), 4.0, 1e-4);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    EXPECT_NEAR(m.positions[i].x, -0.5f, 1e-5f);
    EXPECT_NEAR(m.normals[i].x, 1.f, 1e-5f);
  }
}

// A disc on the inflow face: its stream tube is a cylinder along the flow, of the disc's radius
// in the world (u spans 2 in y), and the contour coordinate is the angle around it.
TEST(IntervalVolume, ADiscOnTheInflowMakesACylindricalStreamTube) {
  const ImplicitVolume vol = uniform_volume(33);
  ImplicitScalar phi;
  phi.kind = PhiKind::Disc;
  phi.centre = {0.5f, 0.5f};
  phi.radius = 0.25f;
  const std::vector<float> f = implicit_scalar(vol, phi);
  const Mesh m = iso_surface(vol, f, 0.f, phi, 2.f);
  ASSERT_GT(m.triangle_count(), 100u);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const glm::vec3 p = m.positions[i];
    EXPECT_NEAR(std::hypot(p.y, p.z), 0.5f, 0.01f);  // the iso-surface of a cone: exact but for the grid's interpolation
    EXPECT_LT(glm::dot(m.normals[i], glm::vec3(0.f, p.y, p.z)), 0.f);  // Phi grows inwards
    float angle = std::atan2(0.5f * p.z, 0.5f * p.y) / (2.f * std::numbers::pi_v<float>);
    if (angle < 0.f) angle += 1.f;
    const float d = std::fabs(m.ring_value[i] - angle);
    EXPECT_LT(std::min(d, 1.f - d), 2e-3f);
  }
  // The tube's volume against a cylinder of radius 0.5 and length 2.
  EXPECT_NEAR(interval_tetrahedra(vol, f, 0.f, 1.f).volume(), std::numbers::pi * 0.25 * 2.0, 0.02);
}

// Samples that ended elsewhere are outside every interval: no surface runs through them.
TEST(IntervalVolume, SamplesOfAnotherSurfaceAreLeftOut) {
  const VectorField field = uniform_field(glm::ivec3(9), {1.f, 1.f, 0.f});
  ImplicitParams p;
  p.surfaces = {TerminationSurface{SurfaceKind::Face, 0, 0}, TerminationSurface{SurfaceKind::Face, 1, 2}};  // x- and y-
  const ImplicitVolume vol = compute_implicit_flow(field, p, Backend::cpu(2));
  ImplicitScalar phi;
  phi.kind = PhiKind::V;  // z on face x-
  const std::vector<float> v = implicit_scalar(vol, phi);
  std::size_t outside = 0;
  for (std::size_t i = 0; i < v.size(); ++i) outside += std::isnan(v[i]);
  EXPECT_GT(outside, 20u);
  const Mesh m = iso_surface(vol, v, 0.5f, phi, 2.f);
  ASSERT_GT(m.triangle_count(), 0u);
  for (const glm::vec3& q : m.positions) EXPECT_LE(q.x, q.y + 1e-5f);  // where x- comes first: x - (-1) <= y - (-1)
}

}  // namespace
}  // namespace fc
