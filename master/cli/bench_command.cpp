// flowcave bench trace: times tracing and prints one JSON line (median of several runs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "gpu/distance/traveled_distance.h"
#include "gpu/trace/trace.h"
#include "master/cli/commands.h"
#include "master/cli/trace_options.h"

namespace fc {

namespace {
struct BenchTrace {
  TraceOptions opt;
  int runs = 5;
};

struct BenchDistanceTable {
  int size = 512;
  int intermediates = 16;
  int vertices = 64;
  int runs = 5;
  unsigned threads = 0;
};

// Median seconds of `runs` calls of f after one warm-up call.
template <class F>
std::pair<double, double> time_runs(int runs, F&& f) {
  f();
  std::vector<double> secs;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double min = *std::min_element(secs.begin(), secs.end());
  std::sort(secs.begin(), secs.end());
  const std::size_t n = secs.size();
  return {n % 2 ? secs[n / 2] : 0.5 * (secs[n / 2 - 1] + secs[n / 2]), min};
}

}  // namespace

CommandRun add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks; each prints JSON lines");
  bench->require_subcommand(1);
  auto cmd = std::make_shared<BenchTrace>();
  CLI::App* trace = bench->add_subcommand("trace", "Time tracing (RK4 or RK45; --frame adds ribbon normals) on a field");
  add_trace_options(*trace, cmd->opt);
  trace->add_option("--runs", cmd->runs, "timed runs (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  auto dt = std::make_shared<BenchDistanceTable>();
  CLI::App* table = bench->add_subcommand("distance-table", "Time traveled-distance tables: one glyph, and a morph stack");
  table->add_option("--size", dt->size, "entries per angle")->capture_default_str()->check(CLI::Range(2, 8192));
  table->add_option("--intermediates", dt->intermediates, "shapes between the two stops of the morph stack")
      ->capture_default_str()->check(CLI::Range(2, 256));
  table->add_option("--vertices", dt->vertices, "glyph vertex count")->capture_default_str()->check(CLI::Range(4, kMaxTableGlyphVertices));
  table->add_option("--runs", dt->runs, "timed runs (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  table->add_option("--threads", dt->threads, "worker threads (0: all cores)")->capture_default_str();
  return [cmd, trace, dt, table]() -> int {
    if (table->parsed()) {
      const Backend backend = Backend::cpu(dt->threads);
      const int n = dt->vertices % 2 ? dt->vertices + 1 : dt->vertices;  // the ribbon needs an even count
      const Glyph circle = make_circle(n);
      const GlyphTransferFunction tf{{{0.f, circle}, {1.f, make_ribbon(n)}}, MorphMode::Continuous, 0.f};
      const auto [single, single_min] = time_runs(dt->runs, [&] { build_distance_table(circle, dt->size, backend); });
      const auto [stack, stack_min] = time_runs(dt->runs, [&] { build_distance_table(tf, dt->size, dt->intermediates, backend); });
      const double entries = double(dt->size) * dt->size;
      for (const auto& [name, layers, med, mn] : {std::tuple{"distance_table", 1, single, single_min},
                                                  std::tuple{"distance_table_morph_stack", dt->intermediates, stack, stack_min}}) {
        const nlohmann::json j = {{"bench", name}, {"size", dt->size}, {"layers", layers}, {"glyph_vertices", n},
                                  {"runs", dt->runs}, {"median_ms", med * 1e3}, {"min_ms", mn * 1e3},
                                  {"entries_per_s", entries * layers / med}, {"threads", backend.threads()}};
        std::printf("%s\n", j.dump().c_str());
      }
      return 0;
    }
    if (!trace->parsed()) return -1;
    BenchTrace& c = *cmd;
    finish_trace_options(c.opt);
    const VectorField field = load_field(c.opt.field);
    const std::vector<glm::vec3> seeds = place_seeds(c.opt.seeds, field);
    const Backend backend = Backend::cpu(c.opt.threads);
    std::size_t lines = 0, vertices = 0;
    const auto [med, min] = time_runs(c.runs, [&] {
      const TraceResult r = trace_lines(field, seeds, c.opt.trace, backend);
      lines = r.lines.line_count();
      vertices = r.lines.vertex_count();
    });
    const nlohmann::json j = {
        {"bench", "trace"},
        {"field", c.opt.field.name_or_path},
        {"dims", {field.dims.x, field.dims.y, field.dims.z}},
        {"seeds", seeds.size()},
        {"integrator", c.opt.integrator},
        {"step", c.opt.trace.step},
        {"step_unit", c.opt.step_unit},
        {"max_steps", c.opt.trace.max_steps},
        {"frame", c.opt.frame},
        {"runs", c.runs},
        {"seconds", med},
        {"seconds_min", min},
        {"lines", lines},
        {"vertices", vertices},
        {"vertices_per_s", med > 0 ? double(vertices) / med : 0.0},
        {"threads", backend.threads()},
    };
    std::printf("%s\n", j.dump().c_str());
    return 0;
  };
}

}  // namespace fc
