// The CUDA backend against the CPU's (ctest -L cuda; skipped, saying why, without a device):
// the same element functions, so the same lines and the same implicit flow volume.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gpu/backend/backend.h"
#include "gpu/ao/line_ao.h"
#include "gpu/attributes/curve_attributes.h"
#include "gpu/cuda/cuda_context.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"
#include "gpu/filter/filter_lines.h"
#include "gpu/implicit/implicit_flow.h"
#include "gpu/trace/trace.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

// The CUDA backend, or the reason there is none.
std::optional<Backend> cuda_backend(std::string& why) {
  if (!find_cuda_device(why)) return std::nullopt;
  return Backend::create({BackendChoice::Cuda, 2});
}

#define FC_REQUIRE_CUDA(backend)                                   \
  std::string why_no_device;                                       \
  const std::optional<Backend> backend = cuda_backend(why_no_device); \
  if (!backend) GTEST_SKIP() << "no CUDA device: " << why_no_device

std::vector<glm::vec3> seeds_across(int n) {
  std::vector<glm::vec3> seeds;
  for (int i = 0; i < n; ++i) {
    const float s = (float(i) + 0.5f) / float(n);
    seeds.push_back({0.05f + 0.9f * s, 0.5f + 0.4f * std::sin(9.f * s), 0.05f + 0.9f * std::fmod(7.f * s, 1.f)});
  }
  seeds.push_back({2.f, 2.f, 2.f});  // outside: no line on either backend
  return seeds;
}

void expect_same_lines(const TraceResult& cpu, const TraceResult& gpu, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(cpu.lines.offsets, gpu.lines.offsets);
  EXPECT_EQ(cpu.seed_of_line, gpu.seed_of_line);
  EXPECT_EQ(cpu.seeds_outside, gpu.seeds_outside);
  EXPECT_EQ(cpu.seeds_stationary, gpu.seeds_stationary);
  for (std::size_t l = 0; l < cpu.ends.size(); ++l) {
    EXPECT_EQ(cpu.ends[l].start, gpu.ends[l].start) << "line " << l;
    EXPECT_EQ(cpu.ends[l].end, gpu.ends[l].end) << "line " << l;
  }
  ASSERT_EQ(cpu.lines.normals.size(), gpu.lines.normals.size());
  float worst = 0.f;
  for (std::size_t k = 0; k < cpu.lines.positions.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      worst = std::max(worst, std::abs(cpu.lines.positions[k][a] - gpu.lines.positions[k][a]) / std::max(1.f, std::abs(cpu.lines.positions[k][a])));
      if (!cpu.lines.normals.empty()) worst = std::max(worst, std::abs(cpu.lines.normals[k][a] - gpu.lines.normals[k][a]));
    }
  EXPECT_LE(worst, 1e-5f);
}

TEST(CudaBackend, TracesTheCpusLinesWithEveryIntegratorDirectionAndFrame) {
  FC_REQUIRE_CUDA(cuda);
  const Backend cpu = Backend::cpu(2);
  const VectorField field = tornado_field({40, 40, 40});
  const std::vector<glm::vec3> seeds = seeds_across(300);
  for (Integrator integrator : {Integrator::Rk4, Integrator::Rk45})
    for (Direction direction : {Direction::Forward, Direction::Backward, Direction::Both})
      for (FrameMode frame : {FrameMode::None, FrameMode::Linearized, FrameMode::Companion}) {
        TraceParams p;
        p.integrator = integrator;
        p.direction = direction;
        p.frame = frame;
        p.max_steps = 400;
        const std::string what = std::string(integrator == Integrator::Rk4 ? "rk4" : "rk45") + " direction " + std::to_string(int(direction)) +
                                 " frame " + std::to_string(int(frame));
        expect_same_lines(trace_lines(field, seeds, p, cpu), trace_lines(field, seeds, p, *cuda), what.c_str());
      }
}

float worst_difference(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  float worst = 0.f;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[k][c] - b[k][c]) / std::max(1.f, std::abs(a[k][c])));
  return worst;
}

// Tubes that morph from a circle to a star along the speed (split rings and caps), and ribbons
// on the traced frame: the same triangles, rings and per-ring data on both backends.
TEST(CudaBackend, ExtrudesTheCpusMesh) {
  FC_REQUIRE_CUDA(cuda);
  const Backend cpu = Backend::cpu(2);
  const VectorField field = tornado_field({40, 40, 40});
  TraceParams t;
  t.frame = FrameMode::Linearized;
  t.max_steps = 300;
  TraceResult traced = trace_lines(field, seeds_across(200), t, cpu);
  compute_curve_attributes(traced.lines, cpu);
  std::vector<float> speed(traced.lines.vertex_count());
  for (std::size_t i = 0; i < speed.size(); ++i) speed[i] = traced.lines.find_vertex_attribute("t")->values[i];
  traced.lines.set_vertex_attribute("velocity_magnitude", speed);
  for (MorphMode mode : {MorphMode::Continuous, MorphMode::Threshold}) {
    for (FrameSource frames : {FrameSource::RotationMinimizing, FrameSource::Traced}) {
      ExtrudeParams p;
      p.radius = 0.01f;
      p.frames = frames;
      p.glyphs = {{{0.f, make_circle(12)}, {0.5f, make_star(12)}, {1.f, make_circle(12)}}, mode, 0.f};
      const Mesh a = extrude_lines(traced.lines, p, cpu), b = extrude_lines(traced.lines, p, *cuda);
      SCOPED_TRACE(std::to_string(int(mode)) + " frames " + std::to_string(int(frames)));
      ASSERT_EQ(a.indices, b.indices);
      ASSERT_EQ(a.ring_of_vertex, b.ring_of_vertex);
      EXPECT_EQ(a.ring_line, b.ring_line);
      EXPECT_EQ(a.ring_t, b.ring_t);
      EXPECT_EQ(a.ring_value, b.ring_value);
      EXPECT_EQ(a.ring_radius, b.ring_radius);
      EXPECT_LE(worst_difference(a.positions, b.positions), 1e-5f);
      EXPECT_LE(worst_difference(a.normals, b.normals), 1e-5f);
      EXPECT_LE(worst_difference(a.ring_normal, b.ring_normal), 1e-5f);
      EXPECT_LE(worst_difference(a.ring_binormal, b.ring_binormal), 1e-5f);
    }
  }
}

// Every vertex and line attribute of the same lines, computed on each backend.
TEST(CudaBackend, ComputesTheCpusCurveAndFieldAttributes) {
  FC_REQUIRE_CUDA(cuda);
  const Backend cpu = Backend::cpu(2);
  const VectorField field = tornado_field({40, 40, 40});
  TraceParams t;
  t.direction = Direction::Both;
  LineSet a = trace_lines(field, seeds_across(200), t, cpu).lines, b = a;
  compute_curve_attributes(a, cpu);
  compute_field_attributes(a, field, cpu);
  compute_curve_attributes(b, *cuda);
  compute_field_attributes(b, field, *cuda);
  ASSERT_EQ(a.vertex_attributes.size(), b.vertex_attributes.size());
  ASSERT_EQ(a.line_attributes.size(), b.line_attributes.size());
  auto expect_close = [](const Attribute& x, const Attribute& y) {
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.values.size(), y.values.size());
    float worst = 0.f;
    for (std::size_t i = 0; i < x.values.size(); ++i) worst = std::max(worst, std::abs(x.values[i] - y.values[i]) / std::max(1.f, std::abs(x.values[i])));
    EXPECT_LE(worst, 1e-5f) << x.name;
  };
  for (std::size_t k = 0; k < a.vertex_attributes.size(); ++k) expect_close(a.vertex_attributes[k], b.vertex_attributes[k]);
  for (std::size_t k = 0; k < a.line_attributes.size(); ++k) expect_close(a.line_attributes[k], b.line_attributes[k]);
}

// A morphing stack of tables: the device's sine and cosine differ from the host's in the last
// bits, which moves a chord that grazes a vertex by as much; every other entry agrees to
// rounding.
TEST(CudaBackend, BuildsTheCpusTraveledDistanceTables) {
  FC_REQUIRE_CUDA(cuda);
  const GlyphTransferFunction tf{{{0.f, make_circle(16)}, {0.5f, make_star(16)}, {1.f, make_quad(16)}}, MorphMode::Continuous, 0.f};
  const DistanceTable a = build_distance_table(tf, 128, 6, Backend::cpu(2)), b = build_distance_table(tf, 128, 6, *cuda);
  ASSERT_EQ(a.distances.size(), b.distances.size());
  EXPECT_EQ(a.layer_values, b.layer_values);
  EXPECT_EQ(a.radius, b.radius);
  std::size_t close = 0;
  float worst = 0.f;
  for (std::size_t k = 0; k < a.distances.size(); ++k) {
    const float d = std::abs(a.distances[k] - b.distances[k]);
    close += d <= 1e-5f * a.radius;
    worst = std::max(worst, d);
  }
  EXPECT_GE(double(close), 0.999 * double(a.distances.size()));
  EXPECT_LE(worst, 1e-2f * a.radius);
}

// Filtering copies: the kept lines and every array of theirs are the CPU's exactly.
TEST(CudaBackend, FiltersTheCpusLines) {
  FC_REQUIRE_CUDA(cuda);
  const Backend cpu = Backend::cpu(2);
  TraceParams t;
  t.frame = FrameMode::Linearized;
  LineSet lines = trace_lines(tornado_field({40, 40, 40}), seeds_across(300), t, cpu).lines;
  compute_curve_attributes(lines, cpu);
  for (const std::vector<LineFilter>& filters :
       {std::vector<LineFilter>{{"length", Compare::GreaterEqual, 0.5f}}, {{"length", Compare::Less, 2.f}, {"curvature_max", Compare::Greater, 3.f}},
        {{"length", Compare::Less, 0.f}}}) {
    const FilterResult a = filter_lines(lines, filters, cpu), b = filter_lines(lines, filters, *cuda);
    EXPECT_EQ(a.kept, b.kept);
    EXPECT_EQ(a.lines, b.lines);
  }
}

// The exact method on both (the device sums a voxel's neighbours in another order), and the
// coarser grid's approximation: every vertex's six values within 1e-4.
TEST(CudaBackend, ComputesTheCpusLineAmbientOcclusion) {
  FC_REQUIRE_CUDA(cuda);
  const Backend cpu = Backend::cpu(2);
  TraceParams t;
  t.direction = Direction::Both;
  t.max_steps = 300;
  const LineSet lines = trace_lines(tornado_field({40, 40, 40}), seeds_across(400), t, cpu).lines;
  for (int coarsen : {1, 2}) {
    LineAoParams p;
    p.voxels = 64;
    p.max_distance = 8.f;
    p.subdivisions = 2;
    p.coarsen = coarsen;
    const LineAo a = compute_line_ao(lines, p, cpu), b = compute_line_ao(lines, p, *cuda);
    EXPECT_EQ(a.voxels_computed, b.voxels_computed);
    ASSERT_EQ(a.per_vertex.size(), b.per_vertex.size());
    float worst = 0.f, most = 0.f;
    for (std::size_t v = 0; v < a.per_vertex.size(); ++v)
      for (int h = 0; h < 6; ++h) {
        worst = std::max(worst, std::abs(a.per_vertex[v][std::size_t(h)] - b.per_vertex[v][std::size_t(h)]));
        most = std::max(most, a.per_vertex[v][std::size_t(h)]);
      }
    EXPECT_LE(worst, 1e-4f) << "coarsen " << coarsen;
    EXPECT_GT(most, 0.1f) << "the lines occlude each other";
  }
}

// A CUDA backend whose context may allocate nothing, as if its device were full: every stage's
// CUDA form fails at its first buffer, says so and runs on the CPU, with the CPU's results (on
// any machine: no device is needed to run out of its memory). Asked for by name, it is an error.
TEST(CudaBackend, EveryStageRunsOnTheCpuWhenItsCudaFormFails) {
  auto starved_context = std::make_shared<CudaContext>(CudaDeviceInfo{0, "a full device", 0, 8, 0});
  starved_context->limit_memory(0);
  const Backend starved = Backend::on_cuda(starved_context, 2, false), cpu = Backend::cpu(2);
  const VectorField field = tornado_field({24, 24, 24});
  TraceParams t;
  t.direction = Direction::Both;
  t.frame = FrameMode::Linearized;
  const TraceResult a = trace_lines(field, seeds_across(100), t, cpu), b = trace_lines(field, seeds_across(100), t, starved);
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.seed_of_line, b.seed_of_line);
  LineSet la = a.lines, lb = b.lines;
  compute_curve_attributes(la, cpu);
  compute_field_attributes(la, field, cpu);
  compute_curve_attributes(lb, starved);
  compute_field_attributes(lb, field, starved);
  EXPECT_EQ(la, lb);
  const std::vector<LineFilter> filters{{"length", Compare::GreaterEqual, 0.2f}};
  EXPECT_EQ(filter_lines(la, filters, cpu).lines, filter_lines(lb, filters, starved).lines);
  ExtrudeParams p;
  p.radius = 0.01f;
  p.glyphs = {{{0.f, make_circle(8)}, {1.f, make_star(8)}}, MorphMode::Threshold, 0.f};
  const Mesh ma = extrude_lines(la, p, cpu), mb = extrude_lines(lb, p, starved);
  EXPECT_EQ(ma.indices, mb.indices);
  EXPECT_EQ(ma.positions, mb.positions);
  EXPECT_EQ(build_distance_table(p.glyphs, 32, 4, cpu).distances, build_distance_table(p.glyphs, 32, 4, starved).distances);
  LineAoParams ao;
  ao.voxels = 32;
  ao.max_distance = 4.f;
  EXPECT_EQ(compute_line_ao(la, ao, cpu).per_vertex, compute_line_ao(lb, ao, starved).per_vertex);
  ImplicitParams ip;
  for (std::uint8_t f = 0; f < 6; ++f) ip.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
  EXPECT_EQ(compute_implicit_flow(field, ip, cpu), compute_implicit_flow(field, ip, starved));
  EXPECT_EQ(starved_context->reserved_bytes(), 0u);

  const Backend required = Backend::on_cuda(starved_context, 2, true);
  try {
    trace_lines(field, seeds_across(10), t, required);
    FAIL() << "no error";
  } catch (const CudaError& e) {
    EXPECT_NE(std::string(e.what()).find("over this context's limit"), std::string::npos) << e.what();
  }
}

TEST(CudaBackend, ReusesItsDeviceBuffersWhenAStageRunsAgain) {
  FC_REQUIRE_CUDA(cuda);
  const VectorField field = tornado_field({32, 32, 32});
  TraceParams p;
  trace_lines(field, seeds_across(200), p, *cuda);
  const std::size_t reserved = cuda->cuda()->reserved_bytes();
  EXPECT_GT(reserved, 0u);
  trace_lines(field, seeds_across(100), p, *cuda);  // smaller: fits in what is there
  EXPECT_EQ(cuda->cuda()->reserved_bytes(), reserved);
}

TEST(CudaBackend, AdvectsTheCpusImplicitFlowVolume) {
  FC_REQUIRE_CUDA(cuda);
  const VectorField field = tornado_field({24, 20, 28});
  ImplicitParams p;
  for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
  TerminationSurface sphere;
  sphere.kind = SurfaceKind::Sphere;
  sphere.id = 9;
  sphere.centre = {0.5f, 0.5f, 0.3f};
  sphere.radius = 0.1f;
  p.surfaces.push_back(sphere);
  p.max_speed = true;
  p.mean = "vorticity_magnitude";
  const ImplicitVolume a = compute_implicit_flow(field, p, Backend::cpu(2));
  const ImplicitVolume b = compute_implicit_flow(field, p, *cuda);
  ASSERT_EQ(a.samples(), b.samples());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.samples(); ++i) {
    differ += a.flag[i] != b.flag[i] || a.surface[i] != b.surface[i];
    if (a.flag[i] != b.flag[i] || a.surface[i] != b.surface[i]) continue;
    EXPECT_LE(std::abs(int(a.u[i]) - int(b.u[i])), 1) << i;
    EXPECT_LE(std::abs(int(a.v[i]) - int(b.v[i])), 1) << i;
    EXPECT_LE(std::abs(a.time[i] - b.time[i]), 1e-5f * std::max(1.f, a.time[i])) << i;
    EXPECT_LE(std::abs(a.max_speed[i] - b.max_speed[i]), 1e-5f * std::max(1.f, a.max_speed[i])) << i;
    EXPECT_LE(std::abs(a.mean[i] - b.mean[i]), 1e-4f * std::max(1.f, std::abs(a.mean[i]))) << i;
  }
  ASSERT_EQ(b.mean.size(), b.samples());
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace fc
