#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/serialize.h"
#include "master/io/file_bytes.h"
#include "master/scene_cache.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

Scene tiny_scene(std::uint64_t version) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals.assign(3, {0, 0, 1});
  m.ring_of_vertex.assign(3, 0);
  m.indices = {0, 1, 2};
  m.ring_line = {0};
  m.ring_center = {{0, 0, 0}};
  m.ring_normal = {{0, 1, 0}};
  m.ring_binormal = {{1, 0, 0}};
  m.ring_t = {0};
  m.ring_value = {0.5f};
  m.ring_radius = {1};
  m.ring_opacity = {1};
  m.ring_ao = {1};
  return single_surface_scene(m, {}, {}, version);
}

std::filesystem::path fresh_dir(const char* name) {
  const auto dir = test::scratch_dir() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(SceneCache, StoresAndLoadsTheSameScene) {
  const SceneCache cache(fresh_dir("cache_round"));
  EXPECT_FALSE(cache.load(7).scene);
  EXPECT_TRUE(cache.load(7).problem.empty());
  cache.store(7, tiny_scene(3));
  const CacheLookup hit = cache.load(7);
  ASSERT_TRUE(hit.scene);
  EXPECT_EQ(*hit.scene, tiny_scene(3));
  EXPECT_FALSE(cache.load(8).scene);  // another key
}

TEST(SceneCache, CorruptOrForeignFilesAreReportedNotTrusted) {
  const SceneCache cache(fresh_dir("cache_corrupt"));
  cache.store(1, tiny_scene(1));
  std::string bytes = read_file(cache.file_for(1));
  bytes[bytes.size() / 2] ^= 0x20;
  write_file_atomic(cache.file_for(1), [&](std::ostream& o) { o << bytes; });
  CacheLookup hit = cache.load(1);
  EXPECT_FALSE(hit.scene);
  EXPECT_NE(hit.problem.find("checksum mismatch"), std::string::npos) << hit.problem;
  EXPECT_NE(hit.problem.find(cache.file_for(1).filename().string()), std::string::npos) << hit.problem;
  write_file_atomic(cache.file_for(2), [&](std::ostream& o) { o << "not a scene at all, just text of some length"; });
  hit = cache.load(2);
  EXPECT_FALSE(hit.scene);
  EXPECT_NE(hit.problem.find("wrong magic"), std::string::npos) << hit.problem;
  // A truncated file.
  bytes = read_file(cache.file_for(1));
  write_file_atomic(cache.file_for(3), [&](std::ostream& o) { o << bytes.substr(0, bytes.size() / 3); });
  EXPECT_FALSE(cache.load(3).scene);
  // Recomputed and stored again, it loads.
  cache.store(1, tiny_scene(1));
  EXPECT_TRUE(cache.load(1).scene);
}

// A writer killed half-way through leaves the previous cache file as it was, and no partial one.
TEST(SceneCache, AKilledWriterLeavesNoHalfWrittenFile) {
  const SceneCache cache(fresh_dir("cache_killed"));
  cache.store(5, tiny_scene(1));
  const std::vector<std::byte> next = serialize(tiny_scene(2));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_file_atomic(cache.file_for(5), [&](std::ostream& o) {
      o.write(reinterpret_cast<const char*>(next.data()), std::streamsize(next.size() / 2));
      o.flush();
      std::raise(SIGKILL);  // dies mid-write
    });
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const CacheLookup hit = cache.load(5);
  ASSERT_TRUE(hit.scene) << hit.problem;
  EXPECT_EQ(hit.scene->version, 1u);  // the old, complete file
}

// A FIFO at the cache file's path is reported at once (no hang), and the next store replaces it.
TEST(SceneCache, AFifoAtThePathIsReportedNotOpened) {
  const auto dir = fresh_dir("cache_fifo");
  const SceneCache cache(dir);
  std::filesystem::create_directories(dir);
  ASSERT_EQ(::mkfifo(cache.file_for(9).c_str(), 0600), 0);
  const CacheLookup hit = cache.load(9);
  EXPECT_FALSE(hit.scene);
  EXPECT_NE(hit.problem.find("not a regular file"), std::string::npos) << hit.problem;
  cache.store(9, tiny_scene(4));
  ASSERT_TRUE(cache.load(9).scene);
}

// Temporaries of writers that died are removed; a live writer's stays.
TEST(SceneCache, TemporariesOfDeadWritersAreRemoved) {
  const auto dir = fresh_dir("cache_stale");
  const SceneCache cache(dir);
  cache.store(1, tiny_scene(1));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // its pid is now free
  const std::string mine = temporary_suffix();
  const std::string dead = mine.substr(0, mine.rfind('-') + 1) + std::to_string(child);
  std::filesystem::path stale = cache.file_for(1), live = cache.file_for(2), other_host = cache.file_for(3);
  stale += dead;
  live += mine;
  other_host += ".tmp-another_machine-" + std::to_string(child);
  for (const auto& p : {stale, live, other_host}) std::ofstream(p) << "half a scene";
  EXPECT_EQ(cache.remove_stale_temporaries(), 1u);
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(other_host)) << "another machine's writer cannot be asked whether it lives";
  EXPECT_TRUE(cache.load(1).scene) << "the cache file itself stays";
}

// A file whose checksum holds but whose scene fails validation is recomputed, not fatal.
TEST(SceneCache, ValidChecksumWithInvalidContentsIsReported) {
  const auto dir = fresh_dir("cache_invalid");
  std::filesystem::create_directories(dir);
  const SceneCache cache(dir);
  Scene unknown = tiny_scene(1);
  unknown.surfaces[0].material.colormap = "rainbow_of_doom";
  Scene no_table = tiny_scene(1);
  no_table.surfaces[0].material.transparent = true;
  no_table.surfaces[0].material.sigma = 50.f;
  int key = 20;
  for (const auto& [scene, fragment] : {std::pair{unknown, "unknown colormap 'rainbow_of_doom'"},
                                        std::pair{no_table, "a volumetric material (sigma > 0) needs the surface's distance table"}}) {
    const std::vector<std::byte> bytes = serialize(scene);
    write_file_atomic(cache.file_for(std::uint64_t(key)), [&](std::ostream& o) { o.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())); });
    const CacheLookup hit = cache.load(std::uint64_t(key++));
    EXPECT_FALSE(hit.scene);
    EXPECT_NE(hit.problem.find(fragment), std::string::npos) << hit.problem;
  }
}

}  // namespace
}  // namespace fc
