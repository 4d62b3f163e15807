#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/implicit/implicit_flow.h"
#include "gpu/implicit/implicit_kernels.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

TerminationSurface face(std::uint8_t id, std::uint8_t which) {
  TerminationSurface s;
  s.kind = SurfaceKind::Face;
  s.id = id;
  s.face = which;
  return s;
}

constexpr float kUv = 1.f / 65535.f;

// Uniform flow along +x, inflow on the x = 0 face (here x = -1): every sample ends on that face
// at its own (y, z), after the time its distance from the face takes at the flow's speed.
TEST(ImplicitFlow, UniformFlowEndsOnTheInflowFaceAtItsOwnYZ) {
  const VectorField field = uniform_field({9, 7, 5}, {2.f, 0.f, 0.f});
  ImplicitParams p;
  p.surfaces = {face(3, 0)};
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  ASSERT_EQ(vol.dims, glm::ivec3(9, 7, 5));
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    SCOPED_TRACE(i);
    ASSERT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::Terminated));
    EXPECT_EQ(vol.surface[i], 3);
    EXPECT_NEAR(from_unorm16(vol.u[i]), 0.5f * (x.y + 1.f), kUv);
    EXPECT_NEAR(from_unorm16(vol.v[i]), 0.5f * (x.z + 1.f), kUv);
    EXPECT_NEAR(vol.time[i], (x.x + 1.f) / 2.f, 1e-5f);
  }
}

// Diagonal flow with the whole box as termination surfaces (ids 0-5): each sample ends on the
// face its straight backward path meets first.
TEST(ImplicitFlow, TheWholeBoxTakesEachPathOnTheFaceItMeetsFirst) {
  const glm::vec3 velocity{1.f, 0.5f, 0.f};
  const VectorField field = uniform_field({9, 9, 3}, velocity);
  ImplicitParams p;
  for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(face(f, f));
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  std::size_t on_x = 0, on_y = 0;
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    const float tx = (x.x + 1.f) / velocity.x, ty = (x.y + 1.f) / velocity.y;
    ASSERT_EQ(vol.flag[i], 0);
    const bool x_first = tx < ty;
    if (tx == ty) continue;  // the edge between the two: either face
    EXPECT_EQ(vol.surface[i], x_first ? 0 : 2) << x.x << " " << x.y << " " << x.z << " t " << vol.time[i];
    EXPECT_NEAR(vol.time[i], std::min(tx, ty), 1e-5f);
    const glm::vec3 hit = x - std::min(tx, ty) * velocity;
    if (x_first) {
      EXPECT_NEAR(from_unorm16(vol.u[i]), 0.5f * (hit.y + 1.f), 1e-4f);
      ++on_x;
    } else {
      EXPECT_NEAR(from_unorm16(vol.u[i]), 0.5f * (hit.x + 1.f), 1e-4f);
      EXPECT_NEAR(from_unorm16(vol.v[i]), 0.5f * (x.z + 1.f), 1e-4f);
      ++on_y;
    }
  }
  EXPECT_GT(on_x, 20u);
  EXPECT_GT(on_y, 20u);
}

// Rigid rotation about z with a rectangle in the half-plane y = 0, x > 0: a sample at angle
// theta and radius r < 1 ends there after theta / omega at u = r; wider circles leave the box
// first, and the axis is a critical point.
TEST(ImplicitFlow, ARotationEndsOnAHalfPlaneWhereTheGeometryDictates) {
  const float omega = 2.f;
  const VectorField field = rotation_field({17, 17, 3}, omega);
  TerminationSurface half_plane;
  half_plane.kind = SurfaceKind::Rectangle;
  half_plane.id = 7;
  half_plane.origin = {0.f, 0.f, -1.f};
  half_plane.edge_u = {1.f, 0.f, 0.f};
  half_plane.edge_v = {0.f, 0.f, 2.f};
  ImplicitParams p;
  p.surfaces = {half_plane};
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  std::size_t terminated = 0, left = 0;
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    const float r = std::hypot(x.x, x.y);
    SCOPED_TRACE("sample at " + std::to_string(x.x) + " " + std::to_string(x.y));
    if (r == 0.f) {
      EXPECT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::CriticalPoint));
      EXPECT_EQ(vol.surface[i], kNoSurface);
    } else if (r < 0.99f) {
      ASSERT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::Terminated));
      EXPECT_EQ(vol.surface[i], 7);
      float theta = std::atan2(x.y, x.x);
      if (theta < 0.f) theta += 2.f * std::numbers::pi_v<float>;
      EXPECT_NEAR(vol.time[i], theta / omega, 2e-3f) << x.x << " " << x.y << " " << x.z;
      EXPECT_NEAR(from_unorm16(vol.u[i]), r, 2e-3f);
      EXPECT_NEAR(from_unorm16(vol.v[i]), 0.5f * (x.z + 1.f), 1e-4f);
      ++terminated;
    } else if (r > 1.01f && x.y > 0.f) {  // ahead of the plane's far edge: out through a side first
      EXPECT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::LeftDomain));
      EXPECT_EQ(vol.time[i], 0.f);
      ++left;
    }
  }
  EXPECT_GT(terminated, 400u);
  EXPECT_GT(left, 20u);
}

// A rotation about an axis outside the box, so that each circle through it leaves through a
// face: a backward path, in steps of up to eight cells, ends on the face where its circle meets
// it, at the circle's own time (the step that leaves is cut on its curve, not its chord).
TEST(ImplicitFlow, ACurvedPathLeavesThroughTheFaceWhereItsCircleMeetsIt) {
  const Box box{{0.5f, -0.5f, 0.f}, {1.5f, 0.5f, 0.2f}};
  const VectorField field = sample_field({33, 33, 3}, box, [](glm::vec3 p) { return glm::vec3(-p.y, p.x, 0.f); });
  ImplicitParams p;
  p.surfaces = {face(2, 2)};  // y-: u from x over [0.5, 1.5], v from z
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    const float r = std::hypot(x.x, x.y), exit_x = std::sqrt(r * r - 0.25f);
    if (exit_x < 0.55f || r > 1.49f || x.y <= -0.5f) continue;  // circles that meet the face before x+, starting off it
    SCOPED_TRACE("sample at " + std::to_string(x.x) + " " + std::to_string(x.y));
    ASSERT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::Terminated));
    EXPECT_EQ(vol.surface[i], 2);
    EXPECT_NEAR(from_unorm16(vol.u[i]), exit_x - 0.5f, 5e-4f);
    EXPECT_NEAR(from_unorm16(vol.v[i]), x.z / 0.2f, 1e-4f);
    // Backward (clockwise) from the sample's angle to the exit's, at unit angular speed.
    EXPECT_NEAR(vol.time[i], std::atan2(x.y, x.x) - std::atan2(-0.5f, exit_x), 5e-4f);
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

// The step controller's fifth root, over the range it is used in, against the library's.
TEST(ImplicitFlow, TheStepFactorsFifthRootIsThePowersOne) {
  for (float x = 5e-4f; x <= 6e3f; x *= 1.01f) EXPECT_NEAR(fifth_root(x), std::pow(x, 0.2f), 2e-7f * std::pow(x, 0.2f)) << x;
  EXPECT_FLOAT_EQ(step_factor(1e-3f, 0.f), 5.f);
  EXPECT_FLOAT_EQ(step_factor(1e-3f, 1e-3f), kStepSafety);
  EXPECT_FLOAT_EQ(step_factor(1e-3f, 1e-3f / 32.f), 2.f * kStepSafety);  // (1 / 32)^(-1/5) = 2
  EXPECT_FLOAT_EQ(step_factor(1e-3f, 1e3f), 0.2f);  // a huge error: the smallest factor
}

// The same rotation with only a box face to end on: the circles inside never reach it.
TEST(ImplicitFlow, PathsThatNeverTerminateAreFlaggedAtTheTimeLimit) {
  const VectorField field = rotation_field({9, 9, 3});
  ImplicitParams p;
  p.surfaces = {face(0, 0)};
  p.max_time = 10.f;
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    const float r = std::hypot(x.x, x.y);
    if (r > 0.f && r < 0.99f) {
      EXPECT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::TimeLimit)) << i;
      EXPECT_EQ(vol.surface[i], kNoSurface);
    }
  }
  EXPECT_EQ(resolve_implicit(field, p).max_time, 10.f);
}

// A source at the origin (v = p): a sphere around it ends every path after ln(r / R), at the
// sample's own direction.
TEST(ImplicitFlow, ASphereAroundASourceEndsPathsAtTheirDirection) {
  const VectorField field = sample_field({13, 13, 13}, Box{glm::vec3(-1.f), glm::vec3(1.f)}, [](glm::vec3 x) { return x; });
  TerminationSurface sphere;
  sphere.kind = SurfaceKind::Sphere;
  sphere.id = 1;
  sphere.radius = 0.3f;
  ImplicitParams p;
  p.surfaces = {sphere};
  p.max_speed = true;
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  ASSERT_EQ(vol.max_speed.size(), vol.samples());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    const float r = glm::length(x);
    if (r <= 0.31f) continue;
    ASSERT_EQ(vol.flag[i], 0) << i;
    EXPECT_NEAR(vol.time[i], std::log(r / 0.3f), 2e-3f);
    const glm::vec3 d = x / r;
    EXPECT_NEAR(from_unorm16(vol.v[i]), std::acos(d.z) / std::numbers::pi_v<float>, 2e-3f);
    EXPECT_NEAR(vol.max_speed[i], r, 1e-4f);  // the speed falls inward
    ++checked;
  }
  EXPECT_GT(checked, 1500u);
}

TEST(ImplicitFlow, EachSurfaceKindIsCrossedWhereItLies) {
  TerminationSurface disc;
  disc.kind = SurfaceKind::Disc;
  disc.radius = 1.f;
  SurfaceHit h = hit_surface(disc, {0.5f, 0.f, 1.f}, {0.5f, 0.f, -1.f});
  EXPECT_FLOAT_EQ(h.s, 0.5f);
  EXPECT_FLOAT_EQ(h.u, 0.75f);  // planar: x along the basis' first axis (x for a z normal)
  EXPECT_FLOAT_EQ(h.v, 0.5f);
  EXPECT_GT(hit_surface(disc, {1.5f, 0.f, 1.f}, {1.5f, 0.f, -1.f}).s, 1.f);  // beside it
  EXPECT_GT(hit_surface(disc, {0.f, 0.f, 1.f}, {0.f, 0.f, 0.5f}).s, 1.f);    // short of it

  TerminationSurface sphere;
  sphere.kind = SurfaceKind::Sphere;
  sphere.radius = 1.f;
  h = hit_surface(sphere, {2.f, 0.f, 0.f}, {0.f, 0.f, 0.f});
  EXPECT_FLOAT_EQ(h.s, 0.5f);
  EXPECT_FLOAT_EQ(h.u, 0.5f);  // +x: half a turn from -x
  EXPECT_FLOAT_EQ(h.v, 0.5f);  // the equator
  h = hit_surface(sphere, {0.f, 0.f, 3.f}, {0.f, 0.f, -3.f});  // through it: the first crossing
  EXPECT_NEAR(h.s, 1.f / 3.f, 1e-6f);
  EXPECT_NEAR(h.v, 0.f, 1e-6f);

  TerminationSurface cylinder;
  cylinder.kind = SurfaceKind::Cylinder;
  cylinder.centre = {0.f, 0.f, -1.f};
  cylinder.axis = {0.f, 0.f, 2.f};
  cylinder.radius = 0.5f;
  h = hit_surface(cylinder, {1.f, 0.f, 0.5f}, {0.f, 0.f, 0.5f});
  EXPECT_FLOAT_EQ(h.s, 0.5f);
  EXPECT_FLOAT_EQ(h.v, 0.75f);
  EXPECT_GT(hit_surface(cylinder, {1.f, 0.f, 1.5f}, {0.f, 0.f, 1.5f}).s, 1.f);  // past its end: no caps

  TerminationSurface rect;
  rect.kind = SurfaceKind::Rectangle;
  rect.origin = {0.f, 0.f, 0.f};
  rect.edge_u = {2.f, 0.f, 0.f};
  rect.edge_v = {0.f, 4.f, 0.f};
  h = hit_surface(rect, {1.f, 1.f, -1.f}, {1.f, 1.f, 3.f});
  EXPECT_FLOAT_EQ(h.s, 0.25f);
  EXPECT_FLOAT_EQ(h.u, 0.5f);
  EXPECT_FLOAT_EQ(h.v, 0.25f);
}

TEST(ImplicitFlow, ASuperimposedGridBeyondTheFieldFlagsItsOutsideSamples) {
  const VectorField field = uniform_field({5, 5, 5});
  ImplicitParams p;
  p.surfaces = {face(0, 0)};
  p.dims = {4, 3, 3};
  p.box = std::array<float, 6>{-1.f, -1.f, -1.f, 2.f, 1.f, 1.f};  // x beyond 1 is outside
  const ImplicitVolume vol = compute_implicit_flow(field, p, cpu());
  ASSERT_EQ(vol.dims, glm::ivec3(4, 3, 3));
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const glm::vec3 x = vol.position(i);
    EXPECT_EQ(vol.flag[i], std::uint8_t(x.x > 1.f ? ImplicitFlag::Outside : ImplicitFlag::Terminated)) << i;
  }
}

// The CPU backend's lockstep lanes, portable and AVX2 alike, give, sample for sample, what the
// plain per-sample form (a GPU thread's) gives, to the bit: the same arithmetic in another order
// of samples (on a grid that is not a cube, so that the sample index's axes are told apart; its
// upper corner cells take the AVX2 form's short corner loads). Three setups reach each way an
// attempt ends: the whole box (steps taken across the lanes), a short time limit (lanes cut off
// there), and a sphere besides (every accepted step tested against it, lane by lane); each
// again with the mean of a scalar along the paths (integrated across the lanes, and by the
// per-lane functions where a path ends).
TEST(ImplicitFlow, TheLockstepLanesEqualThePlainPerSampleForm) {
  const VectorField field = tornado_field({20, 13, 11});
  ImplicitParams box;
  for (std::uint8_t f = 0; f < 6; ++f) box.surfaces.push_back(face(f, f));
  box.max_speed = true;
  ImplicitParams short_time = box;
  short_time.max_time = 0.5f;
  ImplicitParams sphere = box;
  TerminationSurface ball;
  ball.kind = SurfaceKind::Sphere;
  ball.id = 9;
  ball.centre = {0.5f, 0.5f, 0.3f};
  ball.radius = 0.1f;
  sphere.surfaces.push_back(ball);
  std::vector<std::pair<std::string, ImplicitParams>> setups = {{"box", box}, {"short time", short_time}, {"sphere", sphere}};
  for (std::size_t k = 0; k < 3; ++k) {
    ImplicitParams with_mean = setups[k].second;
    with_mean.mean = "vorticity_magnitude";
    setups.emplace_back(setups[k].first + " with a mean", with_mean);
  }
  const FieldView f = view(field);
  for (const auto& [name, p] : setups) {
    ImplicitConfig config = resolve_implicit(field, p);
    const std::vector<float> scalar = p.mean.empty() ? std::vector<float>{} : path_mean_scalar(field, p.mean, cpu());
    config.mean_of = scalar.empty() ? nullptr : scalar.data();
    for (const bool simd : {false, true}) {
      SCOPED_TRACE(std::string(name) + (simd ? ", simd auto" : ", simd off"));
      const Backend backend = Backend::cpu(2, simd);
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
      EXPECT_EQ(backend.avx2(), simd && __builtin_cpu_supports("avx2"));
#endif
      const ImplicitVolume vol = compute_implicit_flow(field, p, backend);
      std::size_t on_sphere = 0, timed_out = 0;
      for (std::size_t i = 0; i < vol.samples(); ++i) {
        const ImplicitSample s = advect_sample(f, config, p.surfaces.data(), int(p.surfaces.size()), vol.position(i));
        ASSERT_EQ(vol.flag[i], std::uint8_t(s.flag)) << i;
        ASSERT_EQ(vol.surface[i], s.flag == ImplicitFlag::Terminated ? s.surface : kNoSurface) << i;
        ASSERT_EQ(vol.u[i], unorm16(s.u)) << i;
        ASSERT_EQ(vol.v[i], unorm16(s.v)) << i;
        ASSERT_EQ(vol.time[i], s.flag == ImplicitFlag::Terminated ? s.time : 0.f) << i;
        ASSERT_EQ(vol.max_speed[i], s.max_speed) << i;
        if (config.mean_of) {
          ASSERT_EQ(vol.mean[i], s.mean) << i;
        }
        on_sphere += vol.surface[i] == 9;
        timed_out += s.flag == ImplicitFlag::TimeLimit;
      }
      EXPECT_EQ(vol.mean.size(), config.mean_of ? vol.samples() : 0u);
      EXPECT_EQ(on_sphere > 0, p.surfaces.size() == 7);
      EXPECT_EQ(timed_out > 0, p.max_time > 0.f);
    }
  }
}

// The mean of a scalar along each path is its time average. Along v = (2 + x, 0, 0) from the
// inflow face x = -1, where the speed is 1, a path reaches x after T = ln(2 + x), at a speed of
// e^t on the way: its mean speed is (e^T - 1) / T = (1 + x) / ln(2 + x) (1 on the face itself).
// In a rigid rotation the vorticity is 2 everywhere: every path's mean, ended or not.
TEST(ImplicitFlow, TheMeanOfAScalarIsItsTimeAverageAlongThePath) {
  VectorField linear = uniform_field({17, 5, 5});
  for (std::size_t i = 0; i < linear.samples.size(); ++i) {
    const float x = linear.origin.x + linear.spacing.x * float(i % 17);
    linear.samples[i] = {2.f + x, 0.f, 0.f};
  }
  ImplicitParams p;
  p.surfaces.push_back(face(0, 0));
  p.mean = "velocity_magnitude";
  const ImplicitVolume vol = compute_implicit_flow(linear, p, cpu());
  EXPECT_EQ(vol.mean_of, "velocity_magnitude");
  ASSERT_EQ(vol.mean.size(), vol.samples());
  for (std::size_t i = 0; i < vol.samples(); ++i) {
    const float x = vol.position(i).x;
    ASSERT_EQ(vol.flag[i], std::uint8_t(ImplicitFlag::Terminated)) << i;
    EXPECT_NEAR(vol.time[i], std::log(2.f + x), 1e-3f) << x;
    const float expected = x == -1.f ? 1.f : (1.f + x) / std::log(2.f + x);
    EXPECT_NEAR(vol.mean[i], expected, 1e-4f * expected) << x;
  }

  ImplicitParams box;
  for (std::uint8_t f = 0; f < 6; ++f) box.surfaces.push_back(face(f, f));
  box.mean = "vorticity_magnitude";
  const ImplicitVolume spun = compute_implicit_flow(rotation_field({9, 9, 5}), box, cpu());
  std::size_t ended = 0, not_ended = 0;
  for (std::size_t i = 0; i < spun.samples(); ++i) {
    EXPECT_NEAR(spun.mean[i], 2.f, 1e-4f) << i << " flag " << int(spun.flag[i]);
    (spun.flag[i] == std::uint8_t(ImplicitFlag::Terminated) ? ended : not_ended) += 1;
  }
  EXPECT_GT(ended, 0u);
  EXPECT_GT(not_ended, 0u);  // circles inside the box run to the time limit

  // A field file's array: a density rho = x along the same paths, x = e^t - 2, has the mean
  // (e^T - 1 - 2 T) / T = (1 + x) / ln(2 + x) - 2 (-1 on the face itself).
  ImplicitParams density = p;
  density.mean = "density";
  std::vector<float> rho(linear.samples.size());
  for (std::size_t i = 0; i < rho.size(); ++i) rho[i] = linear.origin.x + linear.spacing.x * float(i % 17);
  const ImplicitVolume dense = compute_implicit_flow(linear, density, cpu(), {}, rho);
  EXPECT_EQ(dense.mean_of, "density");
  for (std::size_t i = 0; i < dense.samples(); ++i) {
    const float x = dense.position(i).x;
    EXPECT_NEAR(dense.mean[i], x == -1.f ? -1.f : (1.f + x) / std::log(2.f + x) - 2.f, 4e-4f) << x;
  }

  // Without a mean, none is stored; an array that did not come, or not one a sample, is refused.
  ImplicitParams no_mean = p;
  no_mean.mean.clear();
  EXPECT_TRUE(compute_implicit_flow(linear, no_mean, cpu()).mean.empty());
  auto error_of = [&](const std::vector<float>& values) {
    try {
      compute_implicit_flow(linear, density, cpu(), {}, values);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of({}),
            "implicit flow: mean: \"density\" is not velocity_magnitude, vorticity_magnitude or normalized_helicity, and no array of that name came with the field");
  EXPECT_EQ(error_of(std::vector<float>(5, 1.f)), "implicit flow: mean: the array \"density\" has 5 values for 425 field samples");
}

TEST(ImplicitFlow, BadParametersAreRefusedByName) {
  const VectorField field = uniform_field({5, 5, 5});
  auto error_of = [&](const ImplicitParams& p) {
    try {
      compute_implicit_flow(field, p, cpu());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ImplicitParams p;
  EXPECT_EQ(error_of(p), "implicit flow: no termination surface: every sample would run to the time limit");
  TerminationSurface s;
  s.kind = SurfaceKind::Sphere;
  p.surfaces = {s};
  EXPECT_EQ(error_of(p), "implicit flow: surface 0: the sphere needs a centre and a positive radius");
  p.surfaces = {face(0, 0)};
  p.dims = {1, 4, 4};
  EXPECT_EQ(error_of(p), "implicit flow: the grid needs at least 2 samples per axis");
  p.dims = {2048, 2048, 2048};
  EXPECT_EQ(error_of(p), "implicit flow: a grid of 2048x2048x2048 samples is over the limit of 2^28");
}

}  // namespace
}  // namespace fc
