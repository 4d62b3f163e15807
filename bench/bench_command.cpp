// flowcave bench trace: times tracing and prints one JSON line (median of several runs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <epoxy/gl.h>
#include <memory>

#include <nlohmann/json.hpp>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/ao/line_ao.h"
#include "gpu/extrude/extrude.h"
#include "gpu/lines/line_geometry.h"
#include "master/fields/analytic_fields.h"
#include "master/io/vtk_legacy.h"
#include "renderer/gl/headless_context.h"
#include "renderer/renderer.h"
#include "gpu/seed/seeding.h"
#include "gpu/trace/trace.h"
#include "bench/bench_scenes.h"
#include "bench/bench_timing.h"
#include "bench/bench_commands.h"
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
  BackendOptions backend;
};

struct BenchRender {
  int width = 1920, height = 1080;
  int seeds = 353, max_steps = 500;
  int runs = 5;
  float radius = 0.004f;
  std::string write_mesh;  // also write the benchmark mesh (for the VTK peer)
  std::string only;        // just this mode
  int line_seeds = 1000, line_steps = 300;  // the dense-lines rows: traced both ways
  std::string halo = "invisible";
  bool exact_mode = false;  // every frame in exact mode, as wall tiles draw (View::exact)
  float alpha = 0.f;        // > 0: the tubes' constant opacity (VTK's peer draws 0.5), else volumetric
};

struct BenchExtrude {
  std::string only;  // run just this case
  int glyph_vertices = 16;
  int runs = 7;
  BackendOptions backend;
};

// The renderer's GPU time per pass and draw (GL timer queries) over the frames `draw_runs` times:
// {"total": ms, "<pass>": ms, ...}, the passes in frame order.
template <class F>
std::pair<std::pair<double, double>, nlohmann::json> time_frames(Renderer& renderer, int runs, F&& draw) {
  glFinish();
  renderer.take_pass_times();  // whatever came before
  const auto wall = time_runs(runs, draw);
  glFinish();
  const PassTimes t = renderer.take_pass_times();
  nlohmann::json gpu = nlohmann::json::object();
  gpu["total"] = t.draws ? t.total_ms() / t.draws : 0.0;
  for (const auto& [pass, ms] : ran_passes(t, true)) gpu[pass] = ms;
  return {wall, gpu};
}

std::size_t mesh_bytes(const Mesh& m) {
  return m.positions.size() * 12 + m.normals.size() * 12 + m.ring_of_vertex.size() * 4 + m.indices.size() * 4 +
         m.ring_count() * (4 + 3 * 12 + 5 * 4);
}


// The dense-lines rows of bench render: the tornado's lines traced both ways, line AO (the
// paper's 128 x 20 x 2), drawn as illuminated lines with invisible halos, transparent through
// MBOIT with 4 moments and opaque.
void bench_dense_lines(const BenchRender& rb, const VectorField& field, const std::string& renderer_name, const Backend& backend) {
  LineSet traced = traced_lines(field, rb.line_seeds, rb.line_steps, Direction::Both, backend);
  const auto ao_start = std::chrono::steady_clock::now();
  set_line_ao_attributes(traced, compute_line_ao(traced, LineAoParams{}, backend));
  const double ao_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - ao_start).count();
  LineSurface lines{line_geometry(traced, "velocity_magnitude", "velocity_magnitude", backend), {}, {}};
  lines.style.width = 2.f;
  lines.style.halo = rb.halo == "none" ? HaloMode::None : rb.halo == "opaque" ? HaloMode::Opaque : rb.halo == "colored" ? HaloMode::Colored : HaloMode::Invisible;
  lines.material.alpha = 0.7f;
  lines.material.ao_opacity_map = {1.f, 0.4f};
  const std::size_t segments = lines.lines.segment_count(), line_count = lines.lines.line_count();
  Bounds box;
  for (const glm::vec3& p : lines.lines.positions) box.add(p);
  const View framing = framing_view(box, rb.width, rb.height);
  for (const bool transparent : {true, false}) {
    const char* name = transparent ? "dense_lines" : "dense_lines_opaque";
    if (!rb.only.empty() && rb.only != name) continue;
    Scene scene;
    scene.version = 1;
    lines.material.transparent = transparent;
    scene.lines.push_back(lines);
    Renderer renderer;
    renderer.set_scene(std::make_shared<const Scene>(std::move(scene)));
    View v = framing;
    v.transparency = View::Transparency::Mboit;
    const auto [wall, gpu] = time_frames(renderer, rb.runs, [&] {
      renderer.draw(v);
      glFinish();
    });
    std::printf("%s\n", nlohmann::json{{"bench", "render"}, {"mode", name}, {"width", rb.width}, {"height", rb.height}, {"lines", line_count},
                                        {"segments", segments}, {"halo", rb.halo}, {"ao", "128x20x2"}, {"ao_seconds", ao_seconds},
                                        {"transparency", transparent ? "mboit4" : "opaque"}, {"median_ms", wall.first * 1e3}, {"min_ms", wall.second * 1e3},
                                        {"gpu_ms", gpu}, {"renderer", renderer_name}}.dump().c_str());
  }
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
  add_backend_options(*table, dt->backend);
  auto ex = std::make_shared<BenchExtrude>();
  CLI::App* extrude = bench->add_subcommand("extrude", "Time glyph extrusion on the paper's tornado sizes (and the distance tables)");
  extrude->add_option("--glyph-vertices", ex->glyph_vertices, "vertices per glyph")->capture_default_str()->check(CLI::Range(4, 256));
  extrude->add_option("--only", ex->only, "run one case: extrude_tornado_circle or extrude_dense_circle_to_ribbon");
  extrude->add_option("--runs", ex->runs, "timed runs (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  add_backend_options(*extrude, ex->backend);
  auto rb = std::make_shared<BenchRender>();
  CLI::App* render = bench->add_subcommand("render", "Time frames of the tornado tubes: opaque, MBOIT with 4/6/8 power and 4 trigonometric moments, blended, exact (depth peeling); then dense illuminated lines with halos and AO (MBOIT and opaque)");
  render->add_option("--width", rb->width, "image width")->capture_default_str();
  render->add_option("--height", rb->height, "image height")->capture_default_str();
  render->add_option("--seeds", rb->seeds, "tornado streamlines")->capture_default_str();
  render->add_option("--max-steps", rb->max_steps, "steps per line")->capture_default_str();
  render->add_option("--runs", rb->runs, "timed frames (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  render->add_option("--only", rb->only, "one mode: opaque, mboit4, mboit6, mboit8, mboit4_trigonometric, blended, exact, dense_lines or dense_lines_opaque");
  render->add_option("--line-seeds", rb->line_seeds, "dense-lines rows: tornado streamlines, traced both ways")->capture_default_str();
  render->add_option("--line-steps", rb->line_steps, "dense-lines rows: steps per direction")->capture_default_str();
  render->add_option("--halo", rb->halo, "dense-lines rows: none, invisible, opaque or colored")
      ->capture_default_str()->check(CLI::IsMember({"none", "invisible", "opaque", "colored"}));
  render->add_option("--write-mesh", rb->write_mesh, "also write the mesh as VTK (for bench/peers/vtk_render.py)");
  render->add_option("--alpha", rb->alpha, "a constant opacity for the tubes, as VTK's peer draws them (0.5), instead of the volumetric one (sigma 150)")
      ->check(CLI::Range(0.f, 1.f));
  render->add_flag("--exact-mode", rb->exact_mode, "draw in exact mode, as the tiles of a wall are drawn (bit for bit their part of the whole wall)");
  const CommandRun channels = add_bench_channels_command(*bench), broadcast = add_bench_broadcast_command(*bench),
                   ao = add_bench_ao_command(*bench), input = add_bench_input_command(*bench), edits = add_bench_edits_command(*bench),
                   implicit = add_bench_implicit_command(*bench);
  return [cmd, trace, dt, table, ex, extrude, rb, render, channels, broadcast, ao, input, edits, implicit]() -> int {
    if (const int rc = channels(); rc >= 0) return rc;
    if (const int rc = implicit(); rc >= 0) return rc;
    if (const int rc = edits(); rc >= 0) return rc;
    if (const int rc = ao(); rc >= 0) return rc;
    if (const int rc = input(); rc >= 0) return rc;
    if (const int rc = broadcast(); rc >= 0) return rc;
    if (render->parsed()) {
      const Backend backend = Backend::cpu(0);
      const VectorField field = tornado_field(glm::ivec3(64));
      const LineSet lines = traced_lines(field, rb->seeds, rb->max_steps, Direction::Forward, backend);
      Surface tubes = tube_surface(lines, rb->radius, backend);
      if (rb->alpha > 0.f) tubes.material.sigma = 0.f, tubes.material.alpha = rb->alpha;
      if (!rb->write_mesh.empty()) write_vtk_mesh(rb->write_mesh, tubes.mesh, VtkEncoding::Binary);
      const auto context = HeadlessContext::create();
      View v = framing_view(bounds_of(tubes.mesh), rb->width, rb->height);
      const std::size_t triangles = tubes.mesh.triangle_count();
      Renderer renderer;
      renderer.set_scene(std::make_shared<const Scene>(single_surface_scene(std::move(tubes.mesh), tubes.material, std::move(tubes.distance_table))));
      struct Mode {
        const char* name;
        View::Transparency transparency;
        int moments;
        bool trigonometric;
      };
      v.exact = rb->exact_mode;
      // Depth peeling to completion is the reference every transparent mode's error is measured
      // against (RMSE and largest difference over the image's colour channels).
      View reference_view = v;
      reference_view.transparency = View::Transparency::Exact;
      const Image reference = renderer.render(reference_view);
      for (const Mode& m : {Mode{"opaque", View::Transparency::Opaque, 4, false}, Mode{"mboit4", View::Transparency::Mboit, 4, false},
                            Mode{"mboit6", View::Transparency::Mboit, 6, false}, Mode{"mboit8", View::Transparency::Mboit, 8, false},
                            Mode{"mboit4_trigonometric", View::Transparency::Mboit, 4, true},
                            Mode{"mboit6_trigonometric", View::Transparency::Mboit, 6, true},
                            Mode{"mboit8_trigonometric", View::Transparency::Mboit, 8, true},
                            Mode{"blended", View::Transparency::Blended, 4, false}, Mode{"exact", View::Transparency::Exact, 4, false}}) {
        if (!rb->only.empty() && rb->only != m.name) continue;
        v.transparency = m.transparency;
        v.moments = m.moments;
        v.trigonometric_moments = m.trigonometric;
        // glFinish inside capture-free timing: draw, then wait for the GPU (or llvmpipe) to finish.
        const auto [wall, gpu] = time_frames(renderer, rb->runs, [&] {
          renderer.draw(v);
          glFinish();
        });
        nlohmann::json row{{"bench", "render"}, {"mode", m.name}, {"width", rb->width}, {"height", rb->height}, {"triangles", triangles},
                           {"median_ms", wall.first * 1e3}, {"min_ms", wall.second * 1e3}, {"gpu_ms", gpu}, {"exact_mode", v.exact},
                           {"opacity", rb->alpha > 0.f ? nlohmann::json(rb->alpha) : nlohmann::json("volumetric")},
                           {"renderer", context->info().renderer}};
        if (m.transparency != View::Transparency::Opaque && m.transparency != View::Transparency::Exact) {
          const auto [rmse, worst] = image_error(renderer.render(v), reference);
          row["rmse_vs_exact"] = rmse;
          row["max_error_vs_exact"] = worst;
        }
        std::printf("%s\n", row.dump().c_str());
      }
      if (rb->only.empty() || rb->only.starts_with("dense_lines")) bench_dense_lines(*rb, field, context->info().renderer, backend);
      return 0;
    }
    if (extrude->parsed()) {
      const Backend backend = open_backend(ex->backend);
      const VectorField field = tornado_field(glm::ivec3(64));
      const int n = ex->glyph_vertices % 2 ? ex->glyph_vertices + 1 : ex->glyph_vertices;
      // The write bandwidth the machine gives, for comparison: memset of a large buffer.
      std::vector<std::byte> buffer(std::size_t(256) << 20);
      const double set_med = time_runs(3, [&] {
        const std::int64_t parts = backend.threads(), chunk = std::int64_t(buffer.size()) / parts;
        parallel_for(backend, parts, 1, [&](std::int64_t i) { std::memset(buffer.data() + i * chunk, int(i), std::size_t(chunk)); });
      }).first;
      const double write_gb_s = double(buffer.size()) / set_med / 1e9;
      std::printf("%s\n", nlohmann::json{{"bench", "memset_bandwidth"}, {"gb_per_s", write_gb_s}, {"threads", backend.threads()}}.dump().c_str());
      for (const ExtrudeCase& k : paper_extrude_cases(n)) {
        if (!ex->only.empty() && ex->only != k.name) continue;
        LineSet lines = traced_lines(field, k.seeds, k.max_steps, Direction::Forward, backend);
        ExtrudeParams p;
        p.glyphs = k.glyphs;
        p.radius = 0.004f;
        Mesh mesh;  // reused across runs, as the master reuses it when parameters change
        const auto [med, mn] = time_runs(ex->runs, [&] { extrude_lines(lines, p, backend, mesh); });
        const double gb_s = double(mesh_bytes(mesh)) / med / 1e9;
        std::printf("%s\n", nlohmann::json{{"bench", k.name}, {"median_ms", med * 1e3}, {"min_ms", mn * 1e3},
                                            {"lines", lines.line_count()}, {"in_vertices", lines.vertex_count()},
                                            {"out_vertices", mesh.vertex_count()}, {"out_indices", mesh.indices.size()},
                                            {"glyph_vertices", n}, {"out_mb", double(mesh_bytes(mesh)) / 1e6},
                                            {"write_gb_per_s", gb_s}, {"fraction_of_memset", gb_s / write_gb_s},
                                            {"threads", backend.threads()}, {"backend", backend.name()}, {"device", backend.device()}}.dump().c_str());
      }
      const GlyphTransferFunction morph{{{0.f, make_circle(n)}, {1.f, make_ribbon(n)}}, MorphMode::Continuous, 0.f};
      const double t1 = time_runs(3, [&] { build_distance_table(make_circle(n), 512, backend); }).first;
      const double t16 = time_runs(3, [&] { build_distance_table(morph, 512, 16, backend); }).first;
      std::printf("%s\n", nlohmann::json{{"bench", "distance_table"}, {"size", 512}, {"layers", 1}, {"median_ms", t1 * 1e3}}.dump().c_str());
      std::printf("%s\n", nlohmann::json{{"bench", "distance_table_morph_stack"}, {"size", 512}, {"layers", 16}, {"median_ms", t16 * 1e3}}.dump().c_str());
      return 0;
    }
    if (table->parsed()) {
      const Backend backend = open_backend(dt->backend);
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
                                  {"entries_per_s", entries * layers / med}, {"threads", backend.threads()}, {"backend", backend.name()}, {"device", backend.device()}};
        std::printf("%s\n", j.dump().c_str());
      }
      return 0;
    }
    if (!trace->parsed()) return -1;
    BenchTrace& c = *cmd;
    finish_trace_options(c.opt);
    const VectorField field = load_field(c.opt.field);
    const std::vector<glm::vec3> seeds = place_seeds(c.opt.seeds, field);
    const Backend backend = open_backend(c.opt.backend);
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
        {"threads", backend.threads()}, {"backend", backend.name()}, {"device", backend.device()},
    };
    std::printf("%s\n", j.dump().c_str());
    return 0;
  };
}

}  // namespace fc
