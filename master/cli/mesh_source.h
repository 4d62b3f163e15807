#pragma once
// Where `flowcave extrude`, `render`, `run` and the benches get their scene spec: a scene file
// (config/scenes/) or the defaults, with every option given on the command line on top (an
// option left out keeps the file's value). Without --scene, the built-in glyph options make
// the extrusion.
#include <string>

#include <CLI/CLI.hpp>

#include "config/scene_spec.h"
#include "core/glyph.h"
#include "core/line_ao_params.h"
#include "core/mesh.h"
#include "gpu/backend/backend.h"
#include "master/cli/trace_options.h"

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
  const CLI::App* app = nullptr;  // where the options were added: which ones were given
};

void add_mesh_source_options(CLI::App& app, MeshSource& s);

// The scene file's spec (or the defaults) with the given options on top, checked as a scene
// file is. Throws CLI::ValidationError naming an option, InputError naming the scene file and
// JSON path, or ConfigError for a value or combination the spec refuses (its JSON path).
SceneSpec mesh_scene_spec(MeshSource& s);

struct BuiltMesh {
  std::size_t lines = 0, line_vertices = 0;
  Mesh mesh;
  Mesh focus_mesh;               // empty without a focus filter
  GlyphTransferFunction glyphs;  // what the mesh was extruded with (for distance tables)
};
// The spec's lines extruded (flowcave extrude); throws as mesh_scene_spec does.
BuiltMesh build_mesh(MeshSource& s, const Backend& backend);

}  // namespace fc
