#include "master/cli/mesh_source.h"

#include <nlohmann/json.hpp>

#include "config/glyph_json.h"
#include "core/line_filter.h"
#include "gpu/ao/line_ao.h"
#include "gpu/filter/filter_lines.h"
#include "master/progress_bar.h"
#include "master/scene_file.h"
#include "master/scene_pipeline.h"

namespace fc {

void add_mesh_source_options(CLI::App& app, MeshSource& s) {
  s.app = &app;
  add_trace_options(app, s.trace);
  app.add_option("--lines", s.lines_file, "line file to extrude (.vtk or .obj); default: trace --field");
  app.add_option("--scene", s.scene, "scene file (config/scenes/): data, seeding, tracing, filters, extrusion and render; options given here win");
  app.add_option("--glyph", s.glyph, "built-in glyph without --scene: circle, ellipse, triangle, quad, star, ribbon")->capture_default_str();
  app.add_option("--glyph-vertices", s.glyph_vertices, "vertices of the built-in glyph")->capture_default_str();
  app.add_option("--radius", s.radius, "glyph radius in world units without --scene")->capture_default_str();
  app.add_flag("--ao", s.ao, "line ambient occlusion on the lines (also the scene's \"render\": {\"ao\": {...}})");
  app.add_option("--ao-voxels", s.ao_params.voxels, "AO grid resolution per axis")->capture_default_str()->check(CLI::Range(2, 1024));
  app.add_option("--ao-distance", s.ao_params.max_distance, "AO maximum distance r, in voxels")->capture_default_str()->check(CLI::Range(1.0, 128.0));
  app.add_option("--ao-subdivisions", s.ao_params.subdivisions, "AO hemisphere subdivisions")->capture_default_str()->check(CLI::Range(0, 5));
  app.add_option("--ao-coarsen", s.ao_params.coarsen, "AO approximation: the grid and distance divided by this (1: exact)")->capture_default_str()->check(CLI::Range(1, 16));
}

SceneSpec mesh_scene_spec(MeshSource& s) {
  SceneSpec spec;
  if (!s.scene.empty()) spec = read_scene_file(s.scene);
  const bool whole = s.scene.empty();
  finish_trace_options(s.trace, whole);
  auto given = [&](const char* option) {
    const CLI::Option* o = s.app ? s.app->get_option_no_throw(option) : nullptr;
    return o && o->count() > 0;
  };
  const TraceOptions& t = s.trace;
  DataSpec& d = spec.data;
  if (given("--field")) d.field = t.field.name_or_path;
  if (given("--dims")) d.dims = t.field.dims;
  if (given("--time")) d.time = t.field.time;
  if (given("--array")) d.array = t.field.read.array;
  if (given("--nan-as-zero")) d.nan_as_zero = t.field.read.nan_as_zero;
  if (given("--lines")) d.lines = s.lines_file;
  SeedingSpec& g = spec.seeding;
  if (given("--seeding")) g.placement = t.seeds.placement;
  if (given("--seeds")) g.count = t.seeds.count;
  if (given("--random-seed")) g.random_seed = t.seeds.random_seed;
  if (given("--seed-box")) g.box = std::array<float, 6>{t.box[0], t.box[1], t.box[2], t.box[3], t.box[4], t.box[5]};
  if (given("--rake")) g.rake = std::array<float, 6>{t.rake[0], t.rake[1], t.rake[2], t.rake[3], t.rake[4], t.rake[5]};
  if (given("--plane")) {
    std::array<float, 9> p{};
    std::copy(t.plane.begin(), t.plane.end(), p.begin());
    g.plane = p;
  }
  if (given("--plane-res")) g.plane_resolution = t.seeds.plane_resolution;
  if (given("--seed-file")) g.file = t.seeds.file.string();
  TraceParams& r = spec.tracing;
  if (given("--integrator")) r.integrator = t.trace.integrator;
  if (given("--direction")) r.direction = t.trace.direction;
  if (given("--step")) r.step = t.trace.step;
  if (given("--step-unit")) r.step_unit = t.trace.step_unit;
  if (given("--tolerance")) r.tolerance = t.trace.tolerance;
  if (given("--min-step")) r.min_step = t.trace.min_step;
  if (given("--max-step")) r.max_step = t.trace.max_step;
  if (given("--max-steps")) r.max_steps = t.trace.max_steps;
  if (given("--max-length")) r.max_length = t.trace.max_length;
  if (given("--min-speed")) r.min_speed = t.trace.min_speed;
  if (given("--frame")) r.frame = t.trace.frame;
  if (given("--frame-offset")) r.frame_offset = t.trace.frame_offset;
  if (given("--filter")) spec.filters = t.filter_texts;  // the command line's filters replace the file's
  if (s.scene.empty()) {
    ExtrudeParams& e = spec.extrusion.params;
    e.radius = s.radius;
    e.glyphs.stops[0].glyph = parse_glyph(nlohmann::json{{"shape", s.glyph}, {"vertices", s.glyph_vertices}}, "--glyph");
  }
  if (given("--focus")) spec.render.focus = s.focus;
  if (s.ao && !spec.render.ao) spec.render.ao = LineAoParams{};
  if (spec.render.ao) {
    LineAoParams& a = *spec.render.ao;
    if (given("--ao-voxels")) a.voxels = s.ao_params.voxels;
    if (given("--ao-distance")) a.max_distance = s.ao_params.max_distance;
    if (given("--ao-subdivisions")) a.subdivisions = s.ao_params.subdivisions;
    if (given("--ao-coarsen")) a.coarsen = s.ao_params.coarsen;
  }
  // The options' values pass the checks a scene file's do (ranges, JSON paths), so whatever
  // the command line gives, `scene --print` writes a file that reads back.
  return scene_spec_from_json(to_json(spec));
}

BuiltMesh build_mesh(MeshSource& s, const Backend& backend) {
  const SceneSpec spec = mesh_scene_spec(s);
  LineSet lines = make_lines(spec, backend);
  if (!spec.filters.empty()) {
    std::vector<LineFilter> filters;
    for (const std::string& f : spec.filters) filters.push_back(parse_line_filter(f));
    lines = filter_lines(lines, filters, backend).lines;
  }
  if (spec.render.ao) {
    ProgressBar bar("ambient occlusion", true);
    set_line_ao_attributes(lines, compute_line_ao(lines, *spec.render.ao, backend, [&](std::int64_t d, std::int64_t t) { bar.update(d, t); }));
  }
  ExtrusionSpec e = spec.extrusion;
  if (!spec.data.lines.empty() && !lines.find_vertex_attribute(e.params.glyph_attribute)) e.params.glyph_attribute = "t";
  BuiltMesh out;
  out.lines = lines.line_count();
  out.line_vertices = lines.vertex_count();
  out.glyphs = e.params.glyphs;
  ExtrudedLines x = extrude_with_focus(lines, e, spec.render.focus, backend);
  out.mesh = std::move(x.mesh);
  out.focus_mesh = std::move(x.focus_mesh);
  return out;
}

}  // namespace fc
