// The MBOIT shaders against the CPU reference (core/moment_oit, double precision) and against
// exact depth peeling: 4, 6 and 8 power moments and trigonometric moments, on stacks of known
// layers and on the tornado scene.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/moment_oit.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/seed/seeding.h"
#include "gpu/trace/trace.h"
#include "master/fields/analytic_fields.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"

namespace fc {
namespace {
using namespace fc::test;

struct Layer {
  float z, alpha, grey;
};

// Parallel squares facing +z, one ring each: the ring's opacity is the layer's alpha and its
// value the grey level.
Mesh squares(const std::vector<Layer>& layers) {
  Mesh m;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (glm::vec2 c : {glm::vec2(-0.5f, -0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(0.5f, 0.5f), glm::vec2(-0.5f, 0.5f)}) {
      m.positions.push_back({c.x, c.y, layers[k].z});
      m.normals.push_back({0, 0, 1});
      m.ring_of_vertex.push_back(std::uint32_t(k));
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    m.ring_line.push_back(0);
    m.ring_center.push_back({0, 0, layers[k].z});
    m.ring_normal.push_back({0, 1, 0});
    m.ring_binormal.push_back({1, 0, 0});
    m.ring_t.push_back(0);
    m.ring_value.push_back(layers[k].grey);
    m.ring_radius.push_back(1);
    m.ring_opacity.push_back(layers[k].alpha);
    m.ring_ao.push_back(1);
  }
  return m;
}

const std::vector<std::vector<Layer>> kStacks{
    {{0.6f, 0.3f, 1.f}, {0.1f, 0.4f, 0.2f}, {-0.5f, 0.6f, 0.6f}},
    {{0.8f, 0.4f, 0.f}, {0.4f, 0.4f, 1.f}, {0.f, 0.4f, 0.f}, {-0.4f, 0.4f, 1.f}, {-0.8f, 0.4f, 0.f}},
    {{0.7f, 0.6f, 0.3f}, {0.1f, 0.2f, 1.f}, {-0.3f, 0.5f, 0.1f}, {-0.9f, 0.7f, 0.8f}},
};

struct Technique {
  int moments;
  bool trigonometric;
};

// What the CPU reference composites for the stack at the image centre, given each layer's
// shaded colour: sum c a T / sum a T over the layers, covering 1 - prod(1 - a).
template <class Moments>
glm::vec3 reference_composite(Moments m, const std::vector<Layer>& layers, const std::vector<glm::vec3>& colors, const glm::vec2& range,
                              double bias) {
  std::vector<double> z;
  for (const Layer& l : layers) {
    z.push_back(moment_depth(5.f - l.z, range.x, range.y));  // orthographic from z = 5
    add_fragment(m, z.back(), l.alpha);
  }
  glm::dvec3 sum(0.0);
  double weight = 0, total = 1;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const double t = transmittance_at(m, z[k], bias);
    sum += glm::dvec3(colors[k]) * double(layers[k].alpha) * t;
    weight += layers[k].alpha * t;
    total *= 1.0 - layers[k].alpha;
  }
  return glm::vec3(sum / weight * (1.0 - total));
}

glm::vec3 reference_for(Technique t, const std::vector<Layer>& layers, const std::vector<glm::vec3>& colors, const glm::vec2& range) {
  const double bias = moment_bias(t.moments, t.trigonometric);
  if (t.trigonometric) {
    TrigonometricMoments m;
    m.n = t.moments / 2;
    return reference_composite(m, layers, colors, range, bias);
  }
  PowerMoments m;
  m.n = t.moments / 2;
  return reference_composite(m, layers, colors, range, bias);
}

TEST(MboitShaders, MatchTheCpuReferenceAndApproachDepthPeeling) {
  FC_REQUIRE_GL();
  View v = orthographic(16, 16);
  v.background = {0, 0, 0, 0};
  const Technique techniques[] = {{4, false}, {6, false}, {8, false}, {4, true}, {6, true}, {8, true}};
  double error[6] = {0};  // against depth peeling, summed over the stacks
  for (const std::vector<Layer>& layers : kStacks) {
    std::vector<glm::vec3> colors;
    for (const Layer& l : layers) colors.push_back(glm::vec3(renderer_for(squares({{l.z, 1.f, l.grey}}), grey())->render(v).at(8, 8)));
    const Mesh mesh = squares(layers);
    const glm::vec2 range = moment_depth_range(bounds_of(mesh), v.eye, {0, 0, -1}, true);
    const auto r = renderer_for(mesh, transparent(1.f, 0.f, "grey"));
    v.transparency = View::Transparency::Exact;
    const glm::vec4 exact = r->render(v).at(8, 8);
    v.transparency = View::Transparency::Mboit;
    for (int i = 0; i < 6; ++i) {
      const Technique t = techniques[i];
      v.moments = t.moments;
      v.trigonometric_moments = t.trigonometric;
      const glm::vec4 gpu = r->render(v).at(8, 8);
      const glm::vec3 cpu = reference_for(t, layers, colors, range);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(gpu[c], cpu[c], 2e-3f) << t.moments << (t.trigonometric ? " trigonometric" : " power") << " moments, channel " << c;
        error[i] += std::fabs(double(gpu[c]) - double(exact[c]));
      }
      EXPECT_NEAR(gpu.a, exact.a, 1e-4f);  // total coverage is exact whatever the moments
    }
  }
  RecordProperty("power_errors_4_6_8", std::to_string(error[0]) + " " + std::to_string(error[1]) + " " + std::to_string(error[2]));
  RecordProperty("trigonometric_errors_4_6_8", std::to_string(error[3]) + " " + std::to_string(error[4]) + " " + std::to_string(error[5]));
  EXPECT_LT(error[1], error[0]);
  EXPECT_LT(error[2], error[1]);
  EXPECT_LT(error[4], error[3]);
  EXPECT_LT(error[5], error[4]);
}

// The tornado's volumetric tubes, many layers deep: every moment set stays within a stated
// bound of depth peeling (mean 0.01 per channel), and the error shrinks from 4 to 6 to 8
// power moments.
TEST(MboitShaders, TornadoErrorShrinksWithMoreMoments) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(0);
  const VectorField field = tornado_field(glm::ivec3(32));
  TraceParams tp;
  tp.max_steps = 300;
  TraceResult traced = trace_lines(field, seed_stratified(bounds(field), 250, 1), tp, backend);
  compute_curve_attributes(traced.lines, backend);
  compute_field_attributes(traced.lines, field, backend);
  ExtrudeParams p;
  p.radius = 0.012f;
  p.glyphs = {{{0.f, make_circle(12)}}, MorphMode::Continuous, 0.f};
  const Mesh mesh = extrude_lines(traced.lines, p, backend);
  View v = framing_view(bounds_of(mesh), 96, 72);
  v.background = {0, 0, 0, 0};
  const auto r = renderer_for(mesh, transparent(1.f, 120.f), build_distance_table(make_circle(12), 128, backend));
  v.transparency = View::Transparency::Exact;
  const Image exact = r->render(v);
  v.transparency = View::Transparency::Mboit;
  double mean[6] = {0};  // power 4, 6, 8, trigonometric 4, 6, 8
  for (int i = 0; i < 6; ++i) {
    v.moments = 4 + 2 * (i % 3);
    v.trigonometric_moments = i >= 3;
    const Image img = r->render(v);
    int covered = 0;
    for (std::size_t k = 0; k < img.pixels.size(); ++k) {
      if (exact.pixels[k].a <= 0.f) continue;
      ++covered;
      for (int c = 0; c < 3; ++c) mean[i] += std::fabs(double(img.pixels[k][c]) - double(exact.pixels[k][c])) / 3.0;
    }
    ASSERT_GT(covered, 500);
    mean[i] /= covered;
  }
  RecordProperty("tornado_mean_errors_4_6_8", std::to_string(mean[0]) + " " + std::to_string(mean[1]) + " " + std::to_string(mean[2]));
  RecordProperty("tornado_trigonometric_mean_errors_4_6_8",
                 std::to_string(mean[3]) + " " + std::to_string(mean[4]) + " " + std::to_string(mean[5]));
  for (double m : mean) EXPECT_LT(m, 0.01);
  EXPECT_LT(mean[1], mean[0]);
  EXPECT_LT(mean[2], mean[1]);
}

}  // namespace
}  // namespace fc
