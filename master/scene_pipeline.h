#pragma once
// The master's stages, each rerun only when its inputs changed: lines (field, seeds, tracing)
// -> meshes (extrusion, focus split; or the lines as drawn lines) -> the distance table (glyphs, when the opacity is
// volumetric) -> the Scene (materials, lighting). Every build that changes anything gives a
// new scene version; one that changes nothing gives the same scene back.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/line_set.h"
#include "core/scene.h"
#include "gpu/backend/backend.h"
#include "master/extrusion_json.h"

namespace fc {

// Lines drawn as illuminated lines instead of extruded tubes: their style, and the vertex
// attributes the colour and the opacity transfer functions read.
struct LineDrawing {
  LineStyle style;
  std::string color_attribute, opacity_attribute;
  bool operator==(const LineDrawing&) const = default;
};

// What a scene is built from. Each key is the canonical text of a stage's inputs: a stage
// reruns when its key (or an earlier stage's) differs from the last build's.
struct SceneRecipe {
  std::string lines_key;
  std::function<LineSet(const Backend&)> make_lines;
  bool lines_from_file = false;  // morph by t when the file lacks the glyph attribute
  std::string extrusion_key;
  ExtrusionConfig extrusion;
  std::string focus;   // a line filter: lines that pass become an opaque surface of their own
  Material material;   // the (context) surface's; the focus surface is the same, opaque
  std::optional<LineDrawing> lines;  // draw the lines themselves; no extrusion
  Lighting lighting;
};

class ScenePipeline {
 public:
  std::shared_ptr<const Scene> build(const SceneRecipe& recipe, const Backend& backend);

  struct Runs {
    int lines = 0, meshes = 0, tables = 0, scenes = 0;
  };
  const Runs& runs() const { return runs_; }
  const LineSet& lines() const { return lines_; }

 private:
  Runs runs_;
  std::string lines_key_, mesh_key_, table_key_;
  LineSet lines_;
  Mesh mesh_, focus_mesh_;
  LineGeometry drawn_, focus_drawn_;  // with LineDrawing
  DistanceTable table_;
  std::shared_ptr<const Scene> scene_;
  Material material_;
  LineStyle style_;
  std::uint64_t version_ = 0;
};

// The illuminated-lines stage on its own: `lines` as drawn lines, split by `focus` when given.
struct DrawnLines {
  LineGeometry lines, focus_lines;
};
DrawnLines drawn_with_focus(const LineSet& lines, const LineDrawing& drawing, const std::string& focus, const Backend& backend);

// The extrusion stage on its own: `lines` extruded by `config`, split by `focus` when given.
struct ExtrudedLines {
  Mesh mesh, focus_mesh;
};
ExtrudedLines extrude_with_focus(const LineSet& lines, const ExtrusionConfig& config, const std::string& focus, const Backend& backend);

}  // namespace fc
