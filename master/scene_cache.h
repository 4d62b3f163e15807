#pragma once
// The geometry cache on disk: a Scene's byte image (core/serialize.h) stored under the content
// hash of everything it was built from, so a second start with the same inputs loads instead of
// recomputing. Writes are atomic (a temporary file, then a rename: a killed writer leaves no
// half-written cache file); a load checks the image's format, size and checksum, and a corrupt
// or foreign file is reported and recomputed, never trusted; so is one whose checksum holds but
// whose contents fail validation (an unknown colormap, a volumetric surface without its
// table). Only regular files are opened, without blocking (a FIFO at the path cannot hang
// start-up).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/scene.h"

namespace fc {

struct CacheLookup {
  std::optional<Scene> scene;  // empty: not cached, or not usable
  std::string problem;         // why a cache file that exists was not used ("" when none)
};

class SceneCache {
 public:
  explicit SceneCache(std::filesystem::path dir) : dir_(std::move(dir)) {}
  // Temporaries of writers that died mid-write, removed (at start); how many there were.
  std::size_t remove_stale_temporaries() const;
  std::filesystem::path file_for(std::uint64_t key) const;
  CacheLookup load(std::uint64_t key) const;
  // Throws std::runtime_error naming the file when it cannot be written.
  void store(std::uint64_t key, const Scene& scene) const;

 private:
  std::filesystem::path dir_;
};

// $XDG_CACHE_HOME/flowcave, else $HOME/.cache/flowcave, else .flowcave-cache.
std::filesystem::path default_cache_dir();

}  // namespace fc
