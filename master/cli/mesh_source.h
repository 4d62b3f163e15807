#pragma once
// Where `flowcave extrude` and `flowcave render` get their mesh: lines from a file or traced
// with the trace options, extruded by a scene file's "extrusion" object or a built-in glyph.
#include <string>

#include <CLI/CLI.hpp>

#include "core/glyph.h"
#include "core/mesh.h"
#include "gpu/ao/line_ao.h"
#include "gpu/backend/backend.h"
#include "gpu/filter/filter_lines.h"
#include "master/cli/trace_options.h"
#include "master/scene_pipeline.h"

namespace fc {

struct MeshSource {
  TraceOptions trace;
  std::string lines_file, scene;
  std::string glyph = "circle";
  int glyph_vertices = 16;
  float radius = 0.004f;
  // Focus + context: the lines this keeps are extruded into `focus_mesh`, the rest into `mesh`.
  std::string focus;
  // Line AO on the lines before extrusion (it travels with the geometry).
  bool ao = false;
  LineAoParams ao_params;
};

void add_mesh_source_options(CLI::App& app, MeshSource& s);

struct BuiltMesh {
  std::size_t lines = 0, line_vertices = 0;
  Mesh mesh;
  Mesh focus_mesh;               // empty without a focus filter
  GlyphTransferFunction glyphs;  // what the mesh was extruded with (for distance tables)
};
// The lines and extrusion stages of the scene pipeline (master/scene_pipeline.h) for this
// source, keyed by the canonical text of their inputs; materials and lighting left default.
// Throws InputError / ConfigError naming the scene file and JSON path for a bad scene.
SceneRecipe mesh_recipe(MeshSource& s);

// The recipe's lines extruded (flowcave extrude); throws as mesh_recipe does.
BuiltMesh build_mesh(MeshSource& s, const Backend& backend);

}  // namespace fc
