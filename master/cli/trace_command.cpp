#include <chrono>
// flowcave trace: trace lines through a field, compute their attributes, write them to a VTK
// file, print a one-line summary.
#include <cstdio>
#include <memory>

#include "gpu/ao/line_ao.h"
#include "master/cli/commands.h"
#include "master/cli/trace_options.h"
#include "master/io/field_file.h"
#include "master/io/seed_file.h"
#include "master/io/vtk_legacy.h"
#include "master/progress_bar.h"

namespace fc {

namespace {
struct TraceCommand {
  TraceOptions opt;
  std::string out = "tornado_lines.vtk";
  bool ascii = false;
  bool quiet = false;
  std::string write_field, write_seeds;
  bool ao = false;
  LineAoParams ao_params;
};
}  // namespace

CommandRun add_trace_command(CLI::App& app) {
  auto cmd = std::make_shared<TraceCommand>();
  CLI::App* sub = app.add_subcommand("trace", "Trace integral lines through a vector field and write them as VTK POLYDATA");
  add_trace_options(*sub, cmd->opt);
  sub->add_option("-o,--out", cmd->out, "output line file (.vtk)")->capture_default_str();
  sub->add_flag("--ascii", cmd->ascii, "write ASCII VTK instead of binary");
  sub->add_option("--write-field", cmd->write_field, "also write the sampled field (.vtk, .vti or .json)");
  sub->add_option("--write-seeds", cmd->write_seeds, "also write the seeds (text)");
  sub->add_flag("-q,--quiet", cmd->quiet, "no progress bar");
  sub->add_flag("--ao", cmd->ao, "line ambient occlusion (dense-lines paper 6.3): six per-vertex attributes ao_px, ao_nx, ao_py, ao_ny, ao_pz, ao_nz");
  sub->add_option("--ao-voxels", cmd->ao_params.voxels, "AO grid resolution per axis")->capture_default_str()->check(CLI::Range(2, 1024));
  sub->add_option("--ao-distance", cmd->ao_params.max_distance, "AO maximum distance r, in voxels")->capture_default_str()->check(CLI::Range(1.0, 128.0));
  sub->add_option("--ao-coarsen", cmd->ao_params.coarsen, "AO approximation: the grid and distance divided by this (1: exact)")->capture_default_str()->check(CLI::Range(1, 16));
  sub->add_option("--ao-subdivisions", cmd->ao_params.subdivisions, "AO hemisphere subdivisions (ray bins: 4 x 4^s)")
      ->capture_default_str()->check(CLI::Range(0, 5));
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    TraceCommand& c = *cmd;
    finish_trace_options(c.opt);
    const VectorField field = load_field(c.opt.field);
    const std::vector<glm::vec3> seeds = place_seeds(c.opt.seeds, field);
    if (!c.write_field.empty()) write_field_file(c.write_field, field);
    if (!c.write_seeds.empty()) write_seed_file(c.write_seeds, seeds);
    const Backend backend = open_backend(c.opt.backend);
    ProgressBar trace_bar("tracing " + std::to_string(seeds.size()) + " seeds", !c.quiet);
    ProgressBar attribute_bar("attributes", !c.quiet);
    TraceProgress progress;
    progress.trace = [&](std::int64_t d, std::int64_t t) { trace_bar.update(d, t); };
    progress.attributes = [&](std::int64_t d, std::int64_t t) {
      trace_bar.finish();
      attribute_bar.update(d, t);
    };
    TracedLines r = trace_with_attributes(field, seeds, c.opt.trace, c.opt.filters, backend, progress);
    trace_bar.finish();
    attribute_bar.finish();
    double ao_seconds = 0.0;
    if (c.ao) {
      ProgressBar ao_bar("ambient occlusion", !c.quiet);
      const auto t0 = std::chrono::steady_clock::now();
      const LineAo ao = compute_line_ao(r.lines, c.ao_params, backend, [&](std::int64_t d, std::int64_t t) { ao_bar.update(d, t); });
      ao_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ao_bar.finish();
      set_line_ao_attributes(r.lines, ao);
      std::fprintf(stderr, "flowcave: ambient occlusion of %zu voxels (%d^3, r %.0f, %d subdivisions) in %.2f s\n", ao.voxels_computed,
                   c.ao_params.voxels, double(c.ao_params.max_distance), c.ao_params.subdivisions, ao_seconds);
    }
    ProgressBar write_bar("writing " + c.out, !c.quiet);
    write_vtk_polydata(c.out, r.lines, c.ascii ? VtkEncoding::Ascii : VtkEncoding::Binary,
                       [&](std::int64_t d, std::int64_t t) { write_bar.update(d, t); });
    write_bar.finish();
    std::printf("traced %zu seeds -> %zu lines, %zu vertices (%zu seeds outside, %zu stationary, %zu filtered out) "
                "in %.3f s (trace %.3f, attributes %.3f) on %u threads; wrote %s\n",
                r.seeds, r.lines.line_count(), r.lines.vertex_count(), r.seeds_outside, r.seeds_stationary,
                r.filtered_out, r.trace_seconds + r.attribute_seconds + r.filter_seconds, r.trace_seconds, r.attribute_seconds,
                backend.threads(), c.out.c_str());
    return 0;
  };
}

}  // namespace fc
