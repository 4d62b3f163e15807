// flowcave bench ao: line ambient occlusion (gpu/ao/line_ao.h) timed for the paper's parameter
// rows (voxels x radius x subdivisions) on traced lines; JSON lines out.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/ao/line_ao.h"
#include "bench/bench_commands.h"
#include "master/cli/trace_options.h"
#include "master/trace_job.h"

namespace fc {

namespace {
// The dense-lines paper's run times (its own line set, a dual-core 1.6 GHz laptop). Tables 1
// (voxels and distance together) and 2 (subdivisions) are the `--paper-rows`; Table 3 varies
// the distance alone.
struct PaperRow {
  int table;
  int voxels;
  float radius;
  int subdivisions;
  double seconds;
};
constexpr PaperRow kPaperRows[] = {
    {1, 8, 2.f, 2, 0.14},      {1, 16, 4.f, 2, 0.16},     {1, 32, 8.f, 2, 0.88},     {1, 64, 16.f, 2, 27.93},
    {1, 128, 32.f, 2, 1313.24}, {2, 128, 20.f, 0, 374.27}, {2, 128, 20.f, 1, 420.63}, {2, 128, 20.f, 2, 490.62},
    {2, 128, 20.f, 3, 530.42},  {3, 128, 1.f, 2, 1.47},    {3, 128, 2.f, 2, 2.55},    {3, 128, 4.f, 2, 8.76},
    {3, 128, 8.f, 2, 46.22},    {3, 128, 16.f, 2, 282.06},
};

struct BenchAo {
  TraceOptions trace;
  int voxels = 128, subdivisions = 2, coarsen = 1;
  float radius = 20.f;
  bool paper_rows = false;
  int runs = 1;
};
}  // namespace

CommandRun add_bench_ao_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchAo>();
  CLI::App* sub = bench.add_subcommand("ao", "Time line ambient occlusion (voxels x radius x subdivisions) on traced lines");
  add_trace_options(*sub, cmd->trace);
  sub->add_option("--voxels", cmd->voxels, "grid resolution")->capture_default_str()->check(CLI::Range(2, 1024));
  sub->add_option("--radius", cmd->radius, "maximum distance, voxels")->capture_default_str()->check(CLI::Range(1.0, 128.0));
  sub->add_option("--subdiv", cmd->subdivisions, "hemisphere subdivisions")->capture_default_str()->check(CLI::Range(0, 5));
  sub->add_option("--coarsen", cmd->coarsen, "time the approximation on a grid this many times coarser, and report its difference from the exact method")
      ->capture_default_str()->check(CLI::Range(1, 16));
  sub->add_flag("--paper-rows", cmd->paper_rows, "the paper's rows: 8x2, 16x4, 32x8, 64x16, 128x32 (2 subdivisions), 128x20 with 0-3");
  sub->add_option("--runs", cmd->runs, "timed runs per row (the median is reported)")->capture_default_str()->check(CLI::Range(1, 100));
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    BenchAo& c = *cmd;
    finish_trace_options(c.trace);
    const Backend backend = open_backend(c.trace.backend);
    const VectorField field = load_field(c.trace.field);
    const LineSet lines = trace_with_attributes(field, place_seeds(c.trace.seeds, field), c.trace.trace, c.trace.filters, backend).lines;
    std::vector<LineAoParams> rows;
    if (c.paper_rows) {
      for (const PaperRow& paper : kPaperRows)
        if (paper.table <= 2) rows.push_back({paper.voxels, paper.radius, paper.subdivisions});
    } else {
      rows.push_back({c.voxels, c.radius, c.subdivisions});
    }
    for (LineAoParams& p : rows) p.coarsen = c.coarsen;
    for (const LineAoParams& p : rows) {
      // No warm-up run: one AO run is long enough to time on its own.
      std::size_t computed = 0;
      std::vector<double> secs;
      for (int r = 0; r < c.runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        computed = compute_line_ao(lines, p, backend).voxels_computed;
        secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::sort(secs.begin(), secs.end());
      nlohmann::json row{{"bench", "line_ao"}, {"voxels", p.voxels}, {"radius", p.max_distance}, {"subdiv", p.subdivisions}, {"coarsen", p.coarsen},
                         {"lines", lines.line_count()}, {"vertices", lines.vertex_count()}, {"voxels_computed", computed},
                         {"seconds", secs[secs.size() / 2]}, {"threads", backend.threads()}, {"backend", backend.name()}, {"device", backend.device()}};
      for (const PaperRow& paper : kPaperRows)
        if (p.coarsen == 1 && paper.voxels == p.voxels && paper.radius == p.max_distance && paper.subdivisions == p.subdivisions) {
          row["paper_seconds"] = paper.seconds;
          row["paper_over_ours"] = paper.seconds / secs[secs.size() / 2];
        }
      if (p.coarsen > 1) {  // how far the approximation is from the exact method (untimed)
        LineAoParams exact_params = p;
        exact_params.coarsen = 1;
        const LineAo exact = compute_line_ao(lines, exact_params, backend), approx = compute_line_ao(lines, p, backend);
        double sum = 0.0, worst = 0.0;
        for (std::size_t v = 0; v < exact.per_vertex.size(); ++v)
          for (std::size_t h = 0; h < 6; ++h) {
            const double d = std::abs(double(exact.per_vertex[v][h]) - double(approx.per_vertex[v][h]));
            sum += d, worst = std::max(worst, d);
          }
        row["mean_abs_diff"] = exact.per_vertex.empty() ? 0.0 : sum / double(6 * exact.per_vertex.size());
        row["max_abs_diff"] = worst;
      }
      std::printf("%s\n", row.dump().c_str());
      std::fflush(stdout);
    }
    return 0;
  };
}

}  // namespace fc
