#include "master/cli/mesh_source.h"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/glyph_json.h"
#include "gpu/attributes/curve_attributes.h"
#include "gpu/attributes/feature_selection.h"
#include "master/extrusion_json.h"
#include "master/io/field_file.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/progress_bar.h"
#include "master/scene_file.h"

namespace fc {

void add_mesh_source_options(CLI::App& app, MeshSource& s) {
  add_trace_options(app, s.trace);
  app.add_option("--lines", s.lines_file, "line file to extrude (.vtk or .obj); default: trace --field");
  app.add_option("--scene", s.scene, "scene JSON whose \"extrusion\" object sets glyphs, kernels and radius");
  app.add_option("--glyph", s.glyph, "built-in glyph without --scene: circle, ellipse, triangle, quad, star, ribbon")->capture_default_str();
  app.add_option("--glyph-vertices", s.glyph_vertices, "vertices of the built-in glyph")->capture_default_str();
  app.add_option("--radius", s.radius, "glyph radius in world units without --scene")->capture_default_str();
  app.add_flag("--ao", s.ao, "line ambient occlusion on the lines (also the scene's \"render\": {\"ao\": {...}})");
  app.add_option("--ao-voxels", s.ao_params.voxels, "AO grid resolution per axis")->capture_default_str()->check(CLI::Range(2, 1024));
  app.add_option("--ao-distance", s.ao_params.max_distance, "AO maximum distance r, in voxels")->capture_default_str()->check(CLI::Range(1.0, 128.0));
  app.add_option("--ao-subdivisions", s.ao_params.subdivisions, "AO hemisphere subdivisions")->capture_default_str()->check(CLI::Range(0, 5));
  app.add_option("--ao-coarsen", s.ao_params.coarsen, "AO approximation: the grid and distance divided by this (1: exact)")->capture_default_str()->check(CLI::Range(1, 16));
}

namespace {
std::string ao_key(const LineAoParams& p) {
  std::ostringstream k;
  k.precision(9);
  k << "ao " << p.voxels << " " << p.max_distance << " " << p.subdivisions << " " << p.coarsen << "\n";
  return k.str();
}

// Canonical text of what the traced (or read) lines depend on.
std::string lines_key(const MeshSource& s) {
  std::ostringstream k;
  k.precision(9);
  if (!s.lines_file.empty()) {
    k << "lines file " << s.lines_file << " " << std::filesystem::file_size(s.lines_file) << " "
      << std::filesystem::last_write_time(s.lines_file).time_since_epoch().count() << "\n";
    for (const LineFilter& l : s.trace.filters) k << "filter " << l.attribute << " " << int(l.op) << " " << l.value << "\n";
    if (s.ao) k << ao_key(s.ao_params);
    return k.str();
  }
  const TraceOptions& t = s.trace;
  const FieldSource& f = t.field;
  k << "field " << f.name_or_path << " " << f.dims.x << "x" << f.dims.y << "x" << f.dims.z << " time " << f.time << " array " << f.read.array << " nan_as_zero " << f.read.nan_as_zero << "\n";
  std::error_code ec;
  if (std::filesystem::is_regular_file(f.name_or_path, ec)) {
    k << "field file " << std::filesystem::file_size(f.name_or_path) << " " << std::filesystem::last_write_time(f.name_or_path).time_since_epoch().count() << "\n";
  }
  const SeedSpec& d = t.seeds;
  k << "seeds " << int(d.placement) << " " << d.count << " " << d.random_seed << " box " << (d.box ? 1 : 0);
  if (d.box) k << " " << d.box->lower.x << " " << d.box->lower.y << " " << d.box->lower.z << " " << d.box->upper.x << " " << d.box->upper.y << " " << d.box->upper.z;
  for (const glm::vec3& v : {d.rake_from, d.rake_to, d.plane_origin, d.plane_u, d.plane_v}) k << " " << v.x << "," << v.y << "," << v.z;
  k << " " << d.plane_resolution.x << "x" << d.plane_resolution.y << " file " << d.file.string() << "\n";
  const TraceParams& p = t.trace;
  k << "trace " << int(p.integrator) << " " << int(p.direction) << " " << int(p.step_unit) << " " << p.step << " " << p.min_step << " "
    << p.max_step << " " << p.tolerance << " " << p.max_steps << " " << p.max_length << " " << p.min_speed << " " << int(p.frame) << " "
    << p.frame_offset << "\n";
  for (const LineFilter& l : t.filters) k << "filter " << l.attribute << " " << int(l.op) << " " << l.value << "\n";
  if (s.ao) k << ao_key(s.ao_params);
  return k.str();
}
}  // namespace

SceneRecipe mesh_recipe(MeshSource& s) {
  finish_trace_options(s.trace);
  SceneRecipe r;
  if (!s.scene.empty()) {
    SceneFile file = read_scene_file(s.scene);
    if (file.extrusion) r.extrusion = std::move(*file.extrusion);
    r.extrusion_key = std::move(file.extrusion_key);
  } else {
    r.extrusion.params.radius = s.radius;
    r.extrusion.params.glyphs.stops[0].glyph = parse_glyph(nlohmann::json{{"shape", s.glyph}, {"vertices", s.glyph_vertices}}, "--glyph");
    r.extrusion_key = "glyph " + s.glyph + " " + std::to_string(s.glyph_vertices) + " radius " + std::to_string(s.radius);
  }
  if (!s.focus.empty()) {
    try {
      parse_line_filter(s.focus);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.scene.empty() ? "--focus" : s.scene, std::string("focus: ") + e.what());
    }
  }
  r.focus = s.focus;
  r.lines_from_file = !s.lines_file.empty();
  if (!r.lines_from_file && r.extrusion.params.frames == FrameSource::Traced && s.trace.trace.frame == FrameMode::None) {
    s.trace.trace.frame = FrameMode::Linearized;
  }
  r.lines_key = lines_key(s);
  r.make_lines = [s](const Backend& backend) {
    LineSet lines;
    if (!s.lines_file.empty()) {
      lines = read_line_file(s.lines_file);
      compute_curve_attributes(lines, backend);
      compute_feature_selections(lines, backend);
      // --filter applies to file lines as to traced ones (and names an unknown attribute).
      if (!s.trace.filters.empty()) lines = filter_lines(lines, s.trace.filters, backend).lines;
    } else {
      const VectorField field = load_field(s.trace.field);
      lines = trace_with_attributes(field, place_seeds(s.trace.seeds, field), s.trace.trace, s.trace.filters, backend).lines;
    }
    if (s.ao) {
      ProgressBar bar("ambient occlusion", true);
      set_line_ao_attributes(lines, compute_line_ao(lines, s.ao_params, backend, [&](std::int64_t d, std::int64_t t) { bar.update(d, t); }));
    }
    return lines;
  };
  return r;
}

BuiltMesh build_mesh(MeshSource& s, const Backend& backend) {
  const SceneRecipe r = mesh_recipe(s);
  const LineSet lines = r.make_lines(backend);
  ExtrusionConfig config = r.extrusion;
  if (r.lines_from_file && !lines.find_vertex_attribute(config.params.glyph_attribute)) config.params.glyph_attribute = "t";
  BuiltMesh out;
  out.lines = lines.line_count();
  out.line_vertices = lines.vertex_count();
  out.glyphs = config.params.glyphs;
  ExtrudedLines e = extrude_with_focus(lines, config, r.focus, backend);
  out.mesh = std::move(e.mesh);
  out.focus_mesh = std::move(e.focus_mesh);
  return out;
}

}  // namespace fc
