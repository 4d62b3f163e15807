// flowcave_stage_bench: the master's stages timed on the CPU pool and, where a device is present,
// on the CUDA backend, side by side: the issue 18 goals' sizes (tracing the tornado 128^3 with
// 100k seeds x 500 steps, the paper's extrusion cases, line AO 128 x 20 x 2 and 256 x 40 x 2,
// a morphing distance-table stack, the implicit flow at 128^3). It needs only core/, gpu/ and
// the analytic fields, so it builds on a GPU machine without the project's Debian packages
// (CMake's FLOWCAVE_STAGES_ONLY; bench/gpu-check). JSON lines out, medians of the runs.
//   flowcave_stage_bench [--quick] [--backend cpu|cuda|both]
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/bench_timing.h"
#include "gpu/ao/line_ao.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"
#include "gpu/implicit/implicit_flow.h"
#include "gpu/seed/seeding.h"
#include "gpu/trace/trace.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

struct Sizes {
  int trace_dims = 128, trace_seeds = 100000, trace_steps = 500;
  int implicit_dims = 128;
  int ao_lines = 1000, ao_steps = 500;
  bool ao_large = true;  // the 256 x 40 x 2 row (minutes on a CPU: CUDA only)
  int table_size = 512;
  int extrude_seeds_scale = 1;  // the extrusion cases' seeds divided by this
  int runs = 5;
};

Sizes quick_sizes() {
  Sizes s;
  s.trace_dims = 24, s.trace_seeds = 200, s.trace_steps = 50;
  s.implicit_dims = 12;
  s.ao_lines = 50, s.ao_steps = 50;
  s.ao_large = false;
  s.table_size = 32;
  s.extrude_seeds_scale = 10;
  s.runs = 1;
  return s;
}

void row(const Backend& b, const char* bench, const std::string& fields, double median_s) {
  std::printf("{\"bench\":\"%s\",\"backend\":\"%.*s\",\"device\":\"%s\",\"threads\":%u,%s,\"median_ms\":%.4f}\n", bench, int(b.name().size()), b.name().data(),
              b.device().c_str(), b.threads(), fields.c_str(), median_s * 1e3);
  std::fflush(stdout);
}

void run_all(const Backend& b, const Sizes& s) {
  {
    const VectorField field = tornado_field(glm::ivec3(s.trace_dims));
    const std::vector<glm::vec3> seeds = seed_stratified(bounds(field), std::size_t(s.trace_seeds), 1);
    TraceParams p;
    p.max_steps = s.trace_steps;
    std::size_t vertices = 0;
    const double t = time_runs(s.runs, [&] { vertices = trace_lines(field, seeds, p, b).lines.vertex_count(); }).first;
    row(b, "trace", "\"dims\":" + std::to_string(s.trace_dims) + ",\"seeds\":" + std::to_string(s.trace_seeds) + ",\"max_steps\":" +
                        std::to_string(s.trace_steps) + ",\"vertices\":" + std::to_string(vertices), t);
  }
  {
    const VectorField field = tornado_field(glm::ivec3(64));
    for (const ExtrudeCase& k : paper_extrude_cases(16)) {
      const LineSet lines = traced_lines(field, k.seeds / s.extrude_seeds_scale, k.max_steps, Direction::Forward, b);
      ExtrudeParams p;
      p.glyphs = k.glyphs;
      p.radius = 0.004f;
      Mesh mesh;
      const double t = time_runs(s.runs, [&] { extrude_lines(lines, p, b, mesh); }).first;
      row(b, k.name, "\"lines\":" + std::to_string(lines.line_count()) + ",\"triangles\":" + std::to_string(mesh.triangle_count()), t);
    }
  }
  {
    const VectorField field = tornado_field(glm::ivec3(64));
    const LineSet lines = traced_lines(field, s.ao_lines, s.ao_steps, Direction::Both, b);
    struct AoRow {
      int voxels;
      float radius;
    };
    std::vector<AoRow> rows{{128, 20.f}};
    if (s.ao_large && b.kind() == BackendKind::Cuda) rows.push_back({256, 40.f});
    for (const AoRow& r : rows) {
      LineAoParams p;
      p.voxels = r.voxels;
      p.max_distance = r.radius;
      const double t = time_runs(s.runs, [&] { compute_line_ao(lines, p, b); }).first;
      row(b, "line_ao", "\"voxels\":" + std::to_string(r.voxels) + ",\"radius\":" + std::to_string(int(r.radius)) + ",\"subdiv\":2,\"lines\":" +
                            std::to_string(lines.line_count()), t);
    }
  }
  {
    const GlyphTransferFunction tf{{{0.f, make_circle(64)}, {1.f, make_star(64)}}, MorphMode::Continuous, 0.f};
    const double t = time_runs(s.runs, [&] { build_distance_table(tf, s.table_size, 16, b); }).first;
    row(b, "distance_table_morph_stack", "\"size\":" + std::to_string(s.table_size) + ",\"layers\":16", t);
  }
  {
    const VectorField field = tornado_field(glm::ivec3(s.implicit_dims));
    ImplicitParams p;
    for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
    const double t = time_runs(s.runs == 1 ? 1 : 3, [&] { compute_implicit_flow(field, p, b); }).first;
    row(b, "implicit_advection", "\"dims\":" + std::to_string(s.implicit_dims), t);
  }
}

}  // namespace
}  // namespace fc

int main(int argc, char** argv) {
  using namespace fc;
  Sizes sizes;
  std::string which = "both";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) sizes = quick_sizes();
    else if (!std::strcmp(argv[i], "--backend") && i + 1 < argc) which = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--backend cpu|cuda|both]\n", argv[0]);
      return 2;
    }
  }
  if (which != "cpu" && which != "cuda" && which != "both") {
    std::fprintf(stderr, "--backend: %s not in {cpu,cuda,both}\n", which.c_str());
    return 2;
  }
  try {
    if (which != "cuda") run_all(Backend::cpu(), sizes);
    if (which != "cpu") {
      const Backend cuda = Backend::create({which == "cuda" ? BackendChoice::Cuda : BackendChoice::Auto, 0});
      std::fprintf(stderr, "flowcave_stage_bench: backend %s\n", cuda.note().c_str());
      if (cuda.kind() == BackendKind::Cuda) run_all(cuda, sizes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flowcave_stage_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
