#pragma once
// The master's stages, each rerun only when its inputs changed (a stage per step, as the
// papers list them): lines (field, seeds, tracing; or a line file) -> filter -> line AO ->
// meshes (extrusion and focus split; or the lines as drawn lines) -> the distance table (when
// the opacity is volumetric) -> the Scene. A stage's key is the canonical JSON of the spec's
// parts it reads (and the stamps of the files they name); a build that changes a key gives a
// new scene version, one that changes none gives the same scene back. The look (materials,
// lights, render style) is not the pipeline's: scene_style() makes it, for any scene version.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/scene_spec.h"
#include "core/implicit_volume.h"
#include "core/line_set.h"
#include "core/scene.h"
#include "core/scene_style.h"
#include "core/vector_field.h"
#include "gpu/backend/backend.h"

namespace fc {

// The canonical inputs of each stage (each includes the ones before it).
struct StageKeys {
  std::string lines, filter, ao, meshes, table;
  std::string implicit, flow_surfaces;  // the implicit flow's advection and its surfaces; empty: none
  bool operator==(const StageKeys&) const = default;
};
// Throws std::invalid_argument for a file that cannot be stat'ed.
StageKeys stage_keys(const SceneSpec& spec);

// What a long build reports, and how a newer edit stops it (at the next stage boundary).
struct BuildHooks {
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const char* stage, std::int64_t done, std::int64_t total)> progress;
  bool quiet = false;  // no progress bars on the terminal
};

class ScenePipeline {
 public:
  // The scene `spec` describes. Returns null when `hooks.cancel` was set at a stage boundary;
  // the stages that finished keep their results for the next build. Throws (with the stage's
  // message) for inputs the stages refuse; the previous results stay.
  std::shared_ptr<const Scene> build(const SceneSpec& spec, const Backend& backend, const BuildHooks& hooks = {});

  struct Runs {
    int lines = 0, filters = 0, ao = 0, meshes = 0, tables = 0, scenes = 0, implicit = 0, flow_surfaces = 0;
    int fields = 0, mean_scalars = 0;  // field files read (or built-in fields made), and arrays for the mean
  };
  const Runs& runs() const { return runs_; }
  // Milliseconds each stage took in the last build (0: it did not run).
  struct StageTimes {
    double lines = 0, filter = 0, ao = 0, meshes = 0, table = 0, scene = 0, implicit = 0, flow_surfaces = 0;
  };
  const StageTimes& last_times() const { return times_; }
  // The next scene it builds is numbered after `version` (a scene from the cache came first).
  void start_versions_after(std::uint64_t version) { version_ = std::max(version_, version); }
  std::uint64_t last_version() const { return version_; }  // of the last scene it numbered
  // The lines the meshes were made from (filtered, with AO), shared with readers such as line
  // picking, which keep them while the pipeline builds the next version.
  std::shared_ptr<const LineSet> lines() const { return lines_; }
  // The per-line attributes of the traced lines before any filter (what a front end shows
  // filter histograms of); null before the first trace (a scene from the cache).
  std::shared_ptr<const std::vector<Attribute>> traced_line_attributes() const { return traced_attributes_; }
  // The implicit flow of the last build with one (null: the scene has none).
  std::shared_ptr<const ImplicitVolume> implicit_volume() const { return implicit_; }

 private:
  // The field the lines and the implicit flow are made from, and the field file's array the
  // implicit flow averages, each kept with the key it was made for (the data spec without the
  // line file, and the file's stamp): a reseed or another tracing step or grid reads nothing.
  const VectorField& field_for(const SceneSpec& spec);
  const std::vector<float>& mean_scalar_for(const SceneSpec& spec, const std::string& name);

  Runs runs_;
  StageTimes times_;
  StageKeys keys_;
  std::string field_key_, mean_key_;
  std::optional<VectorField> field_;
  std::vector<float> mean_scalar_;
  LineSet traced_, filtered_;
  Bounds domain_;
  std::shared_ptr<const LineSet> lines_;
  std::shared_ptr<const std::vector<Attribute>> traced_attributes_;
  Mesh mesh_, focus_mesh_;
  LineGeometry drawn_, focus_drawn_;  // with render.lines
  DistanceTable table_;
  std::shared_ptr<const ImplicitVolume> implicit_;  // the implicit flow (implicit-flow-volumes paper §3)
  std::vector<Mesh> flow_meshes_;                    // its stream and time surfaces (§6)
  std::shared_ptr<const Scene> scene_;
  bool scene_stale_ = true;    // a stage reran since scene_ was made
  bool geometry_in_scene_ = false;  // the meshes (or drawn lines) were moved into scene_
  bool tables_built_ = false;
  std::uint64_t version_ = 0;
};

// The look of `scene` under `spec`: surface 0 (and line surface 0) is the context, with the
// spec's material; the others are the focus, the same material opaque. A volumetric material
// on a surface without a distance table (its table is still being built) is drawn with its
// constant alpha until the new scene arrives.
SceneStyle scene_style(const SceneSpec& spec, const Scene& scene, std::uint64_t version);

// The attributes the lines' colour and opacity transfer functions read (the same one for tubes).
std::pair<std::string, std::string> mapped_attributes(const SceneSpec& spec, const LineSet& lines);

// The line-drawing spec with its attributes resolved: the extrusion's glyph (or colour)
// attribute, or "t" for lines read from a file.
LineDrawing resolved_line_drawing(const SceneSpec& spec);

// The illuminated-lines stage on its own: `lines` as drawn lines, split by `focus` when given.
struct DrawnLines {
  LineGeometry lines, focus_lines;
};
DrawnLines drawn_with_focus(const LineSet& lines, const LineDrawing& drawing, const std::string& focus, const Backend& backend);

// The extrusion stage on its own: `lines` extruded by `extrusion`, split by `focus` when given.
struct ExtrudedLines {
  Mesh mesh, focus_mesh;
};
ExtrudedLines extrude_with_focus(const LineSet& lines, const ExtrusionSpec& extrusion, const std::string& focus, const Backend& backend);

// The lines stage on its own: traced through the spec's field from its seeds (or read from its
// line file), with curve, feature and field attributes; no filters yet.
// `domain`: set to the field's box, or the bounds of the lines read.
LineSet make_lines(const SceneSpec& spec, const Backend& backend, const BuildHooks& hooks = {}, Bounds* domain = nullptr);

}  // namespace fc
