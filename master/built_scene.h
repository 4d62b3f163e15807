#pragma once
// The scene a session starts with: loaded from the geometry cache (master/scene_cache.h), whose
// key is the spec's canonical JSON with this binary and the files it names, or built by the
// scene pipeline and stored there.
#include <cstdint>
#include <memory>
#include <string>

#include "config/scene_spec.h"
#include "core/scene.h"
#include "gpu/backend/backend.h"
#include "master/scene_pipeline.h"

namespace fc {

struct BuiltScene {
  std::shared_ptr<const Scene> scene;
  RenderStyle style;  // the spec's: technique, moments, background, outlines and guard band
  Bounds bounds;
  std::size_t triangles = 0;
  bool from_cache = false;
  std::uint64_t cache_key = 0;
  // The stages that built it (a fresh pipeline when it came from the cache): a changed spec
  // reruns only the stages whose inputs changed.
  std::shared_ptr<ScenePipeline> pipeline;
};

// The content hash of everything the scene is built from: this flowcave binary, the spec's
// canonical JSON, and the bytes of the files it names.
std::uint64_t scene_key(const SceneSpec& spec);

// `cache`: as SceneSource::cache. Throws what the stages throw for bad inputs.
BuiltScene build_scene(const SceneSpec& spec, const std::string& cache, const Backend& backend);

}  // namespace fc
