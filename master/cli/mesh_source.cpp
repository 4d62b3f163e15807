#include "master/cli/mesh_source.h"

#include <nlohmann/json.hpp>

#include "config/glyph_json.h"
#include "gpu/attributes/curve_attributes.h"
#include "master/extrusion_json.h"
#include "master/io/field_file.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

void add_mesh_source_options(CLI::App& app, MeshSource& s) {
  add_trace_options(app, s.trace);
  app.add_option("--lines", s.lines_file, "line file to extrude (.vtk or .obj); default: trace --field");
  app.add_option("--scene", s.scene, "scene JSON whose \"extrusion\" object sets glyphs, kernels and radius");
  app.add_option("--glyph", s.glyph, "built-in glyph without --scene: circle, ellipse, triangle, quad, star, ribbon")->capture_default_str();
  app.add_option("--glyph-vertices", s.glyph_vertices, "vertices of the built-in glyph")->capture_default_str();
  app.add_option("--radius", s.radius, "glyph radius in world units without --scene")->capture_default_str();
}

BuiltMesh build_mesh(MeshSource& s, const Backend& backend) {
  finish_trace_options(s.trace);
  ExtrusionConfig config;
  std::string text;
  if (!s.scene.empty()) {
    text = read_file(s.scene);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(s.scene, std::string("invalid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("extrusion")) throw InputError(s.scene, "/extrusion: missing");
    try {
      config = parse_extrusion(j["extrusion"], "/extrusion");
    } catch (const std::exception& e) {
      throw InputError(s.scene, e.what());
    }
  } else {
    config.params.radius = s.radius;
    config.params.glyphs.stops[0].glyph = parse_glyph(nlohmann::json{{"shape", s.glyph}, {"vertices", s.glyph_vertices}}, "--glyph");
  }
  LineSet lines;
  if (!s.lines_file.empty()) {
    lines = read_line_file(s.lines_file);
    compute_curve_attributes(lines, backend);
    // A line file without the field: morph by t unless the file carries the attribute.
    if (!lines.find_vertex_attribute(config.params.glyph_attribute)) config.params.glyph_attribute = "t";
  } else {
    if (config.params.frames == FrameSource::Traced && s.trace.trace.frame == FrameMode::None) s.trace.trace.frame = FrameMode::Linearized;
    const VectorField field = load_field(s.trace.field);
    lines = trace_with_attributes(field, place_seeds(s.trace.seeds, field), s.trace.trace, s.trace.filters, backend).lines;
  }
  BuiltMesh out;
  out.lines = lines.line_count();
  out.line_vertices = lines.vertex_count();
  out.glyphs = config.params.glyphs;
  out.scene_json = text;
  auto extrude = [&](const LineSet& l) {
    return config.ribbons ? extrude_ribbons(l, config.params, backend) : extrude_lines(l, config.params, backend);
  };
  if (s.focus.empty()) {
    out.mesh = extrude(lines);
  } else {
    LineFilter f;
    try {
      f = parse_line_filter(s.focus);
      out.focus_mesh = extrude(filter_lines(lines, {f}, backend).lines);
      out.mesh = extrude(filter_lines(lines, {complement(f)}, backend).lines);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.scene.empty() ? "--focus" : s.scene, std::string("focus: ") + e.what());
    }
  }
  return out;
}

}  // namespace fc
