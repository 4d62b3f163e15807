#include "master/built_scene.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "core/serialize.h"
#include "master/io/file_bytes.h"
#include "master/scene_cache.h"

namespace fc {

std::uint64_t scene_key(const SceneSpec& spec) {
  std::string text = "flowcave scene cache, format " + std::to_string(kSerializationVersion) + "\n";
  auto file_hash = [&](const std::string& path) {
    std::error_code ec;
    if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return;
    const std::string bytes = read_file(path);
    text += "file " + path + " " + std::to_string(bytes.size()) + " " + std::to_string(checksum64(std::as_bytes(std::span(bytes.data(), bytes.size())))) + "\n";
  };
  // The binary itself: any change to the code that builds scenes makes a new key.
  file_hash("/proc/self/exe");
  text += to_json(spec).dump() + "\n";
  file_hash(spec.data.field);
  file_hash(spec.data.lines);
  file_hash(spec.seeding.file);
  return checksum64(std::as_bytes(std::span(text.data(), text.size())));
}

BuiltScene build_scene(const SceneSpec& spec, const std::string& cache_dir, const Backend& backend) {
  BuiltScene out;
  out.pipeline = std::make_shared<ScenePipeline>();
  std::optional<SceneCache> cache;
  if (cache_dir != "none") cache.emplace(cache_dir.empty() ? default_cache_dir() : std::filesystem::path(cache_dir));
  if (cache) {
    if (const std::size_t n = cache->remove_stale_temporaries()) std::fprintf(stderr, "flowcave: cache: removed %zu temporaries of writers that died\n", n);
    out.cache_key = scene_key(spec);
    CacheLookup hit = cache->load(out.cache_key);
    if (!hit.problem.empty()) std::fprintf(stderr, "flowcave: cache: %s; recomputing\n", hit.problem.c_str());
    if (hit.scene) {
      std::fprintf(stderr, "flowcave: loaded the scene from the cache (%s)\n", cache->file_for(out.cache_key).c_str());
      out.scene = std::make_shared<const Scene>(std::move(*hit.scene));
      out.from_cache = true;
      out.pipeline->start_versions_after(out.scene->version);
    }
  }
  if (!out.scene) {
    out.scene = out.pipeline->build(spec, backend);
    if (cache) {
      try {
        cache->store(out.cache_key, *out.scene);
        std::fprintf(stderr, "flowcave: cached the scene in %s\n", cache->file_for(out.cache_key).c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "flowcave: cache: %s; going on without it\n", e.what());
      }
    }
  }
  out.style = render_style(spec.render);
  out.bounds = bounds_of(*out.scene);
  out.triangles = triangle_count(*out.scene);
  return out;
}

}  // namespace fc
