// flowcave extrude: lines (from a file, or traced like `flowcave trace`) extruded into glyph
// geometry, written as a VTK mesh for ParaView.
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "config/glyph_json.h"
#include "gpu/attributes/curve_attributes.h"
#include "master/cli/commands.h"
#include "master/cli/trace_options.h"
#include "master/extrusion_json.h"
#include "master/io/field_file.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/io/vtk_legacy.h"

namespace fc {

namespace {
struct ExtrudeCommand {
  TraceOptions opt;
  std::string lines_file, scene, out = "mesh.vtk";
  std::string glyph = "circle";
  int glyph_vertices = 16;
  float radius = 0.004f;
  bool ascii = false;
};
}  // namespace

CommandRun add_extrude_command(CLI::App& app) {
  auto cmd = std::make_shared<ExtrudeCommand>();
  CLI::App* sub = app.add_subcommand("extrude", "Extrude lines into glyph geometry and write it as a VTK mesh");
  add_trace_options(*sub, cmd->opt);
  sub->add_option("--lines", cmd->lines_file, "line file to extrude (.vtk or .obj); default: trace --field");
  sub->add_option("--scene", cmd->scene, "scene JSON whose \"extrusion\" object sets glyphs, kernels and radius");
  sub->add_option("--glyph", cmd->glyph, "built-in glyph without --scene: circle, ellipse, triangle, quad, star, ribbon")->capture_default_str();
  sub->add_option("--glyph-vertices", cmd->glyph_vertices, "vertices of the built-in glyph")->capture_default_str();
  sub->add_option("--radius", cmd->radius, "glyph radius in world units without --scene")->capture_default_str();
  sub->add_option("-o,--out", cmd->out, "output mesh (.vtk)")->capture_default_str();
  sub->add_flag("--ascii", cmd->ascii, "write ASCII VTK instead of binary");
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    ExtrudeCommand& c = *cmd;
    finish_trace_options(c.opt);
    ExtrusionConfig config;
    if (!c.scene.empty()) {
      const std::string text = read_file(c.scene);
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text);
      } catch (const nlohmann::json::parse_error& e) {
        throw InputError(c.scene, std::string("invalid JSON: ") + e.what());
      }
      if (!j.contains("extrusion")) throw InputError(c.scene, "/extrusion: missing");
      try {
        config = parse_extrusion(j["extrusion"], "/extrusion");
      } catch (const std::exception& e) {
        throw InputError(c.scene, e.what());
      }
    } else {
      config.params.radius = c.radius;
      config.params.glyphs.stops[0].glyph =
          parse_glyph(nlohmann::json{{"shape", c.glyph}, {"vertices", c.glyph_vertices}}, "--glyph");
    }
    const Backend backend = Backend::cpu(c.opt.threads);
    LineSet lines;
    if (!c.lines_file.empty()) {
      lines = read_line_file(c.lines_file);
      compute_curve_attributes(lines, backend);
      if (!lines.find_vertex_attribute(config.params.glyph_attribute)) {
        // A line file without the field: morph by t unless the file carries the attribute.
        config.params.glyph_attribute = "t";
      }
    } else {
      if (config.params.frames == FrameSource::Traced && c.opt.trace.frame == FrameMode::None) c.opt.trace.frame = FrameMode::Linearized;
      const VectorField field = load_field(c.opt.field);
      lines = trace_with_attributes(field, place_seeds(c.opt.seeds, field), c.opt.trace, c.opt.filters, backend).lines;
    }
    const Mesh mesh = config.ribbons ? extrude_ribbons(lines, config.params, backend) : extrude_lines(lines, config.params, backend);
    write_vtk_mesh(c.out, mesh, c.ascii ? VtkEncoding::Ascii : VtkEncoding::Binary);
    std::printf("extruded %zu lines (%zu vertices) -> %zu triangles, %zu vertices, %zu rings; wrote %s\n", lines.line_count(),
                lines.vertex_count(), mesh.triangle_count(), mesh.vertex_count(), mesh.ring_count(), c.out.c_str());
    return 0;
  };
}

}  // namespace fc
