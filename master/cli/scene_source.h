#pragma once
// Where `flowcave render`, `run`, `check-frustum` and the benches get their scene spec: the
// spec of the mesh source (master/cli/mesh_source.h) with the command line's render options on
// top; its scene is built or loaded from the cache by master/built_scene.h.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/scene_spec.h"
#include "core/scene.h"
#include "core/scene_style.h"
#include "gpu/backend/backend.h"
#include "master/cli/mesh_source.h"
#include "master/built_scene.h"
#include "master/scene_pipeline.h"
#include "master/session/session.h"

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
  int guard_band = -1;  // -1: the scene's (else the outline width, rounded up)
  bool legend = false;       // a colour legend (the scene's, else none)
  std::vector<float> range;  // lo, hi the colour map spans; empty: the scene's, else the data's
  std::string cache;    // geometry cache folder; "": the default (master/scene_cache.h), "none": off
};

void add_scene_source_options(CLI::App& app, SceneSource& s);

// The effective spec of the command line; throws as mesh_scene_spec does.
SceneSpec scene_spec_of(SceneSource& s);
// A session of that spec, with the command line's cache and threads (the rest at defaults).
SessionOptions session_options_of(SceneSource& s);

// "colour: curvature over 0.131 .. 20.5 (1st to 99th percentile of 0 .. 63.2)" on stderr: what
// the colour map spans, so a user knows which values the colours mean.
void report_color_range(const Scene& scene, const SceneSpec& spec);

// The spec of `s`, built (or loaded from its cache).
BuiltScene build_scene(SceneSource& s, const Backend& backend);

}  // namespace fc
