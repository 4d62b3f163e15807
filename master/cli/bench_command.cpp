// flowcave bench trace: times tracing and prints one JSON line (median of several runs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "gpu/trace/trace.h"
#include "master/cli/commands.h"
#include "master/cli/trace_options.h"

namespace fc {

namespace {
struct BenchTrace {
  TraceOptions opt;
  int runs = 5;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

CommandRun add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks; each prints JSON lines");
  bench->require_subcommand(1);
  auto cmd = std::make_shared<BenchTrace>();
  CLI::App* trace = bench->add_subcommand("trace", "Time tracing (RK4 or RK45; --frame adds ribbon normals) on a field");
  add_trace_options(*trace, cmd->opt);
  trace->add_option("--runs", cmd->runs, "timed runs (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  return [cmd, trace]() -> int {
    if (!trace->parsed()) return -1;
    BenchTrace& c = *cmd;
    finish_trace_options(c.opt);
    const VectorField field = load_field(c.opt.field);
    const std::vector<glm::vec3> seeds = place_seeds(c.opt.seeds, field);
    const Backend backend = Backend::cpu(c.opt.threads);
    std::vector<double> secs;
    std::size_t lines = 0, vertices = 0;
    trace_lines(field, seeds, c.opt.trace, backend);  // warm-up: page faults, caches
    for (int i = 0; i < c.runs; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const TraceResult r = trace_lines(field, seeds, c.opt.trace, backend);
      secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      lines = r.lines.line_count();
      vertices = r.lines.vertex_count();
    }
    const double med = median(secs);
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
        {"seconds_min", *std::min_element(secs.begin(), secs.end())},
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
