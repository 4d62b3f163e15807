// flowcave bench implicit: the implicit flow's backward advection (gpu/implicit/implicit_flow.h)
// of the tornado on its own grid at each size asked for, with the whole box as termination
// surfaces (the paper's Fig. 1a); JSON lines out, the median of the runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench_commands.h"
#include "gpu/implicit/implicit_flow.h"
#include "master/fields/analytic_fields.h"

namespace fc {

namespace {
struct BenchImplicit {
  std::vector<int> dims{64, 128};
  int runs = 1;
  unsigned threads = 0;
  float tolerance = ImplicitParams{}.tolerance;
};
}  // namespace

CommandRun add_bench_implicit_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchImplicit>();
  CLI::App* sub = bench.add_subcommand("implicit", "Time the implicit flow's backward advection of the tornado (whole box as inflow) at each grid size");
  sub->add_option("--dims", cmd->dims, "grid sizes (samples per axis; the field and the samples share the grid)")->capture_default_str()->check(CLI::Range(2, 512));
  sub->add_option("--runs", cmd->runs, "timed runs per size (the median is reported; no warm-up: one run is long enough)")->capture_default_str()->check(CLI::Range(1, 100));
  sub->add_option("--threads", cmd->threads, "worker threads (0: all cores)");
  sub->add_option("--tolerance", cmd->tolerance, "RK45 tolerance, cells")->capture_default_str()->check(CLI::PositiveNumber);
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    const BenchImplicit& c = *cmd;
    const Backend backend = Backend::cpu(c.threads);
    for (int n : c.dims) {
      const VectorField field = tornado_field(glm::ivec3(n));
      ImplicitParams p;
      for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
      p.tolerance = c.tolerance;
      std::vector<double> secs;
      std::size_t terminated = 0, samples = 0;
      for (int r = 0; r < c.runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const ImplicitVolume vol = compute_implicit_flow(field, p, backend);
        secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        samples = vol.samples();
        terminated = std::size_t(std::count(vol.flag.begin(), vol.flag.end(), std::uint8_t(ImplicitFlag::Terminated)));
      }
      std::sort(secs.begin(), secs.end());
      const double median = secs.size() % 2 ? secs[secs.size() / 2] : 0.5 * (secs[secs.size() / 2 - 1] + secs[secs.size() / 2]);
      std::printf("%s\n", nlohmann::json{{"bench", "implicit_advection"},
                                         {"dims", n},
                                         {"samples", samples},
                                         {"seconds", median},
                                         {"samples_per_s", double(samples) / median},
                                         {"threads", backend.threads()},
                                         {"runs", c.runs},
                                         {"tolerance", c.tolerance},
                                         {"terminated", double(terminated) / double(samples)}}
                              .dump()
                              .c_str());
      std::fflush(stdout);
    }
    return 0;
  };
}

}  // namespace fc
