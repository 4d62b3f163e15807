#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gpu/trace/trace.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

const Backend& cpu() {
  static const Backend b = Backend::cpu(2);
  return b;
}

TraceParams world_rk4(float h, int steps) {
  TraceParams p;
  p.step = h;
  p.step_unit = StepUnit::World;
  p.max_steps = steps;
  p.frame = FrameMode::None;
  return p;
}

glm::vec3 last_point(const TraceResult& r, std::size_t line = 0) {
  return r.lines.positions[r.lines.offsets[line + 1] - 1];
}

// Rigid rotation is linear, so trilinear sampling is exact and only the integrator errs.
// Seed at radius 0.5: each step of length h turns by h / 0.5 radians.
float rk4_endpoint_error(float h) {
  const VectorField f = rotation_field({5, 5, 5});
  const int steps = int(std::lround(1.f / h));  // total angle 2 rad
  const TraceResult r = trace_lines(f, {{0.5f, 0.f, 0.f}}, world_rk4(h, steps), cpu());
  const double angle = steps * double(h) / 0.5;
  const glm::vec3 exact(float(0.5 * std::cos(angle)), float(0.5 * std::sin(angle)), 0.f);
  return glm::length(last_point(r) - exact);
}

TEST(TraceRk4, HalvingTheStepDividesTheErrorBySixteen) {
  const float e1 = rk4_endpoint_error(0.25f), e2 = rk4_endpoint_error(0.125f), e3 = rk4_endpoint_error(0.0625f);
  EXPECT_GT(e1, 1e-5f) << "error too small to measure the order";
  EXPECT_NEAR(e1 / e2, 16.f, 4.f) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.f, 4.f) << e2 << " " << e3;
}

TEST(TraceRk4, TracedCircleCloses) {
  const int steps = 200;
  const float h = float(2 * std::numbers::pi * 0.5 / steps);
  const TraceResult r = trace_lines(rotation_field({5, 5, 5}), {{0.5f, 0.f, 0.f}}, world_rk4(h, steps), cpu());
  ASSERT_EQ(r.lines.vertex_count(), std::size_t(steps + 1));
  EXPECT_LT(glm::length(last_point(r) - glm::vec3(0.5f, 0, 0)), 1e-5f);
  EXPECT_EQ(r.ends[0].end, StopReason::MaxSteps);
  for (const glm::vec3& p : r.lines.positions) EXPECT_NEAR(glm::length(p), 0.5f, 1e-5f);
}

TEST(Trace, LeavingTheDomainPutsTheLastVertexOnTheBoundary) {
  const VectorField f = uniform_field({4, 4, 4}, glm::normalize(glm::vec3(1, 1, 0)));
  const TraceResult r = trace_lines(f, {{0.5f, 0.8f, 0.3f}, {0.999f, 0.f, 0.f}}, world_rk4(0.03f, 1000), cpu());
  ASSERT_EQ(r.lines.line_count(), 2u);
  const glm::vec3 a = last_point(r, 0);
  EXPECT_EQ(a.y, 1.f);  // leaves through the y = 1 face first
  EXPECT_NEAR(a.x, 0.7f, 1e-5f);
  EXPECT_NEAR(a.z, 0.3f, 1e-6f);
  EXPECT_EQ(r.ends[0].end, StopReason::Boundary);
  // A seed closer to the boundary than a step: the RK4 stages leave; Euler to the face.
  const glm::vec3 b = last_point(r, 1);
  EXPECT_EQ(b.x, 1.f);
  EXPECT_NEAR(b.y, 0.001f, 1e-5f);
  EXPECT_EQ(r.ends[1].end, StopReason::Boundary);
}

TEST(Trace, CriticalPointStopsTheLine) {
  // A linear sink at the origin: v = -p.
  const VectorField f = sample_field({5, 5, 5}, Box{glm::vec3(-1), glm::vec3(1)}, [](glm::vec3 p) { return -p; });
  const float h = 0.02f;
  const TraceResult r = trace_lines(f, {{0.6f, 0.2f, -0.1f}}, world_rk4(h, 10000), cpu());
  ASSERT_EQ(r.lines.line_count(), 1u);
  EXPECT_EQ(r.ends[0].end, StopReason::CriticalPoint);
  EXPECT_LT(r.lines.vertex_count(), 100u);
  EXPECT_LT(glm::length(last_point(r)), h);
}

TEST(Trace, SeedOnACriticalPointGivesNoLine) {
  const TraceResult r = trace_lines(rotation_field({5, 5, 5}), {{0.f, 0.f, 0.3f}, {2.f, 0.f, 0.f}}, world_rk4(0.1f, 10), cpu());
  EXPECT_EQ(r.lines.line_count(), 0u);
  EXPECT_EQ(r.seeds_stationary, 1u);
  EXPECT_EQ(r.seeds_outside, 1u);
}

TEST(Trace, NanInTheFieldStopsTheLineCleanly) {
  VectorField f = uniform_field({9, 3, 3});
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y) f.samples[std::size_t(6 + 9 * (y + 3 * z))] = glm::vec3(NAN);  // x = 0.5 plane
  const TraceResult r = trace_lines(f, {{-0.9f, 0.f, 0.f}}, world_rk4(0.05f, 1000), cpu());
  ASSERT_EQ(r.lines.line_count(), 1u);
  EXPECT_EQ(r.ends[0].end, StopReason::InvalidField);
  for (const glm::vec3& p : r.lines.positions) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
  EXPECT_LT(last_point(r).x, 0.5f);
  EXPECT_GT(last_point(r).x, 0.2f);
}

TEST(Trace, MaxLengthEndsAtExactlyThatLength) {
  TraceParams p = world_rk4(0.03f, 1000);
  p.max_length = 0.5f;
  const TraceResult r = trace_lines(uniform_field({3, 3, 3}), {{-0.9f, 0.f, 0.f}}, p, cpu());
  EXPECT_NEAR(last_point(r).x, -0.4f, 1e-5f);
  EXPECT_EQ(r.ends[0].end, StopReason::MaxLength);
}

TEST(Trace, BothDirectionsJoinIntoOneLine) {
  TraceParams p = world_rk4(0.1f, 1000);
  p.direction = Direction::Both;
  const TraceResult r = trace_lines(uniform_field({3, 3, 3}), {{0.05f, 0.f, 0.f}}, p, cpu());
  ASSERT_EQ(r.lines.line_count(), 1u);
  const auto& pos = r.lines.positions;
  EXPECT_EQ(pos.front().x, -1.f);
  EXPECT_EQ(pos.back().x, 1.f);
  for (std::size_t i = 1; i < pos.size(); ++i) EXPECT_GT(pos[i].x, pos[i - 1].x);
  EXPECT_EQ(r.ends[0].start, StopReason::Boundary);
  EXPECT_EQ(r.ends[0].end, StopReason::Boundary);
  p.direction = Direction::Backward;
  const TraceResult b = trace_lines(uniform_field({3, 3, 3}), {{0.05f, 0.f, 0.f}}, p, cpu());
  EXPECT_EQ(b.lines.positions.front().x, -1.f);
  EXPECT_EQ(b.lines.positions.back().x, 0.05f);  // backward-only lines end at their seed
}

TEST(TraceRk45, AdaptiveStepsStayOnTheCircle) {
  TraceParams p;
  p.integrator = Integrator::Rk45;
  p.step_unit = StepUnit::World;
  p.step = 0.01f;
  p.min_step = 1e-4f;
  p.max_step = 0.5f;
  p.tolerance = 1e-6f;
  p.max_steps = 200;
  p.frame = FrameMode::None;
  const TraceResult r = trace_lines(rotation_field({5, 5, 5}), {{0.5f, 0.f, 0.f}}, p, cpu());
  ASSERT_EQ(r.lines.line_count(), 1u);
  for (const glm::vec3& q : r.lines.positions) EXPECT_NEAR(glm::length(q), 0.5f, 5e-5f);  // 200 steps of 1e-6
  // The step grows from 0.01 well beyond it: 200 steps cover more than a full turn.
  float length = 0;
  for (std::size_t i = 1; i < r.lines.positions.size(); ++i) length += glm::length(r.lines.positions[i] - r.lines.positions[i - 1]);
  EXPECT_GT(length, float(2 * std::numbers::pi * 0.5));
}

// Rotation about z plus axial drift: the flow map is a screw motion, so a perpendicular offset
// rotates rigidly with the particle: n_i = Rz(theta_i - theta_0) n_0.
void expect_normals_rotate_with_the_flow(TraceParams p) {
  const TraceResult r = trace_lines(helix_field({5, 5, 5}, 1.f, 0.2f), {{0.5f, 0.f, -0.5f}}, p, cpu());
  ASSERT_EQ(r.lines.normals.size(), r.lines.vertex_count());
  ASSERT_GT(r.lines.vertex_count(), 50u);
  const glm::vec3 n0 = r.lines.normals[0];
  for (std::size_t i = 0; i < r.lines.vertex_count(); i += 25) {
    const glm::vec3 q = r.lines.positions[i];
    const float th = std::atan2(q.y, q.x);
    const glm::vec3 expect(n0.x * std::cos(th) - n0.y * std::sin(th), n0.x * std::sin(th) + n0.y * std::cos(th), n0.z);
    const glm::vec3 n = r.lines.normals[i];
    EXPECT_NEAR(glm::length(n), 1.f, 1e-4f);
    EXPECT_GT(glm::dot(n, expect), 0.999f) << "vertex " << i;
    const glm::vec3 t = glm::normalize(glm::vec3(-q.y, q.x, 0.2f));
    EXPECT_LT(std::fabs(glm::dot(n, t)), 1e-3f) << "normal not perpendicular at vertex " << i;
  }
}

TEST(TraceFrame, LinearizedCompanionRotatesWithTheFlow) {
  TraceParams p = world_rk4(0.01f, 400);
  p.frame = FrameMode::Linearized;
  expect_normals_rotate_with_the_flow(p);
}

TEST(TraceFrame, CompanionParticleRotatesWithTheFlow) {
  TraceParams p = world_rk4(0.01f, 400);
  p.frame = FrameMode::Companion;
  p.frame_offset = 0.01f;
  expect_normals_rotate_with_the_flow(p);
}

TEST(TraceFrame, Rk45CompanionRotatesWithTheFlow) {
  TraceParams p = world_rk4(0.01f, 400);
  p.integrator = Integrator::Rk45;
  p.min_step = 1e-3f;
  p.max_step = 0.05f;
  p.tolerance = 1e-6f;
  p.frame = FrameMode::Linearized;  // RK45 traces a real companion in every frame mode
  p.frame_offset = 0.01f;
  expect_normals_rotate_with_the_flow(p);
}

TEST(TraceFrame, ModesAgreeOnTheTornado) {
  // The linearized companion is the limit of a real one as the offset shrinks.
  const VectorField f = tornado_field({32, 32, 32});
  TraceParams p;
  p.max_steps = 200;
  p.frame = FrameMode::Linearized;
  const TraceResult a = trace_lines(f, {{0.3f, 0.5f, 0.2f}, {0.6f, 0.4f, 0.7f}}, p, cpu());
  p.frame = FrameMode::Companion;
  p.frame_offset = 0.01f;
  const TraceResult b = trace_lines(f, {{0.3f, 0.5f, 0.2f}, {0.6f, 0.4f, 0.7f}}, p, cpu());
  ASSERT_EQ(a.lines.positions, b.lines.positions);
  float worst = 1.f;
  for (std::size_t i = 0; i < a.lines.normals.size(); ++i) worst = std::min(worst, glm::dot(a.lines.normals[i], b.lines.normals[i]));
  EXPECT_GT(worst, 0.99f);
}

TEST(Trace, BadParametersAreRejected) {
  TraceParams p;
  p.step = -1;
  EXPECT_THROW(trace_lines(uniform_field({3, 3, 3}), {{0, 0, 0}}, p, cpu()), std::invalid_argument);
  p = TraceParams{};
  p.max_steps = 0;
  EXPECT_THROW(trace_lines(uniform_field({3, 3, 3}), {{0, 0, 0}}, p, cpu()), std::invalid_argument);
}

TEST(Trace, ResultDoesNotDependOnThreadCount) {
  const VectorField f = tornado_field({24, 24, 24});
  std::vector<glm::vec3> seeds;
  for (int i = 0; i < 64; ++i) seeds.push_back({0.1f + 0.0125f * i, 0.5f, 0.05f + 0.014f * i});
  TraceParams p;
  p.max_steps = 300;
  const TraceResult a = trace_lines(f, seeds, p, Backend::cpu(1));
  const TraceResult b = trace_lines(f, seeds, p, cpu());
  EXPECT_EQ(a.lines, b.lines);
}

// The plain per-seed form (what a GPU thread runs) traces the lines the CPU's lockstep lanes do,
// bit for bit: RK4 with each frame mode and RK45, in each direction, on the tornado with seeds
// that leave the box, stall and run to the step limit.
TEST(Trace, ThePlainPerSeedFormEqualsTheLockstepLanes) {
  const VectorField f = tornado_field({24, 24, 24});
  std::vector<glm::vec3> seeds;
  for (int i = 0; i < 97; ++i) seeds.push_back({0.03f + 0.0097f * float(i), 0.5f + 0.3f * std::sin(0.7f * float(i)), 0.02f + 0.0099f * float(i)});
  seeds.push_back({2.f, 2.f, 2.f});  // outside: no line either way
  for (Integrator integrator : {Integrator::Rk4, Integrator::Rk45})
    for (FrameMode frame : {FrameMode::None, FrameMode::Linearized, FrameMode::Companion})
      for (Direction direction : {Direction::Forward, Direction::Backward, Direction::Both}) {
        if (integrator == Integrator::Rk45 && frame == FrameMode::Linearized) continue;  // RK45 frames are Companion
        SCOPED_TRACE("integrator " + std::to_string(int(integrator)) + ", frame " + std::to_string(int(frame)) + ", direction " +
                     std::to_string(int(direction)));
        TraceParams p;
        p.integrator = integrator;
        p.frame = frame;
        p.direction = direction;
        p.max_steps = 200;
        const TraceResult lanes = trace_lines(f, seeds, p, cpu(), {}, TraceForm::Lanes);
        const TraceResult plain = trace_lines(f, seeds, p, cpu(), {}, TraceForm::Plain);
        ASSERT_GT(lanes.lines.line_count(), 80u);
        EXPECT_EQ(plain.lines, lanes.lines);
        EXPECT_EQ(plain.seed_of_line, lanes.seed_of_line);
        EXPECT_EQ(plain.seeds_outside, 1u);
        ASSERT_EQ(plain.ends.size(), lanes.ends.size());
        for (std::size_t l = 0; l < plain.ends.size(); ++l) {
          EXPECT_EQ(plain.ends[l].start, lanes.ends[l].start) << l;
          EXPECT_EQ(plain.ends[l].end, lanes.ends[l].end) << l;
        }
      }
}

}  // namespace
}  // namespace fc
