#pragma once
// Where `flowcave render`, `run` and `check-frustum` get their Scene: the mesh source (lines
// traced or read, extruded by the scene file), the scene file's "render" settings, and the
// command line's overrides of them, assembled into one immutable Scene (focus + context gives
// two surfaces) with the distance table volumetric opacity needs.
#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/scene.h"
#include "gpu/backend/backend.h"
#include "master/cli/mesh_source.h"
#include "master/render_json.h"
#include "master/scene_pipeline.h"

namespace fc {

struct SceneSource {
  MeshSource mesh;
  std::string colormap;  // empty: the scene's
  std::string transparency;
  float sigma = 0.f;
  bool outlines = false;
  int moments = 0;  // 0: the scene's
  bool trigonometric = false;
  bool illuminated = false;  // draw the lines as illuminated lines (the scene's style, else the default)
  std::string halo;          // none, invisible, opaque or colored; empty: the scene's
  int guard_band = -1;  // -1: the outline width, rounded up
  std::string cache;    // geometry cache folder; "": the default (master/scene_cache.h), "none": off
  std::vector<const CLI::Option*> key_options;  // the options the scene depends on (the cache key)
};

void add_scene_source_options(CLI::App& app, SceneSource& s);

struct BuiltScene {
  std::shared_ptr<const Scene> scene;
  View style;  // technique, moments, background, outlines and guard band; no camera yet
  Bounds bounds;
  std::size_t triangles = 0;
  bool from_cache = false;
  std::uint64_t cache_key = 0;
  // The stages that built it and their recipe (empty when loaded from the cache): a changed
  // recipe rebuilds only the stages whose inputs changed.
  std::shared_ptr<ScenePipeline> pipeline;
  SceneRecipe recipe;
};

// The content hash of everything the scene is built from: this flowcave binary, the options
// that shape the scene, and the bytes of the files they name.
std::uint64_t scene_key(const SceneSource& s);

// Throws InputError / ConfigError naming the scene file and JSON path for a bad scene.
BuiltScene build_scene(SceneSource& s, const Backend& backend);

}  // namespace fc
