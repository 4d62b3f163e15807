#include "master/scene_cache.h"

#include <cstdio>
#include <cstdlib>
#include <span>

#include "core/serialize.h"
#include "master/io/file_bytes.h"

namespace fc {

std::filesystem::path SceneCache::file_for(std::uint64_t key) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.fcscene", static_cast<unsigned long long>(key));
  return dir_ / name;
}

CacheLookup SceneCache::load(std::uint64_t key) const {
  CacheLookup out;
  const std::filesystem::path path = file_for(key);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return out;
  try {
    const std::string bytes = read_file(path);
    out.scene = deserialize_scene(std::as_bytes(std::span(bytes.data(), bytes.size())));
  } catch (const std::exception& e) {
    out.scene.reset();
    out.problem = path.string() + ": " + e.what();
  }
  return out;
}

std::size_t SceneCache::remove_stale_temporaries() const { return fc::remove_stale_temporaries(dir_); }

void SceneCache::store(std::uint64_t key, const Scene& scene) const {
  std::filesystem::create_directories(dir_);
  const std::vector<std::byte> bytes = serialize(scene);
  write_file_atomic(file_for(key), [&](std::ostream& out) { out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())); });
}

std::filesystem::path default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "flowcave";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "flowcave";
  return ".flowcave-cache";
}

}  // namespace fc
