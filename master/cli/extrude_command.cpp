// flowcave extrude: lines (from a file, or traced like `flowcave trace`) extruded into glyph
// geometry, written as a VTK mesh for ParaView.
#include <cstdio>
#include <memory>

#include "master/cli/commands.h"
#include "master/cli/mesh_source.h"
#include "master/io/vtk_legacy.h"

namespace fc {

namespace {
struct ExtrudeCommand {
  MeshSource source;
  std::string out = "mesh.vtk";
  bool ascii = false;
};
}  // namespace

CommandRun add_extrude_command(CLI::App& app) {
  auto cmd = std::make_shared<ExtrudeCommand>();
  CLI::App* sub = app.add_subcommand("extrude", "Extrude lines into glyph geometry and write it as a VTK mesh");
  add_mesh_source_options(*sub, cmd->source);
  sub->add_option("-o,--out", cmd->out, "output mesh (.vtk)")->capture_default_str();
  sub->add_flag("--ascii", cmd->ascii, "write ASCII VTK instead of binary");
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    const Backend backend = open_backend(cmd->source.trace.backend);
    const BuiltMesh b = build_mesh(cmd->source, backend);
    write_vtk_mesh(cmd->out, b.mesh, cmd->ascii ? VtkEncoding::Ascii : VtkEncoding::Binary);
    std::printf("extruded %zu lines (%zu vertices) -> %zu triangles, %zu vertices, %zu rings; wrote %s\n", b.lines, b.line_vertices,
                b.mesh.triangle_count(), b.mesh.vertex_count(), b.mesh.ring_count(), cmd->out.c_str());
    return 0;
  };
}

}  // namespace fc
