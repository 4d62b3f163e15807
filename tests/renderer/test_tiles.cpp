// A frame split into tiles, each rendered as its window of the whole image (View::full_size
// and image_offset) with the guard band, stitches into exactly the image of the whole frustum:
// opaque shading, outlines and MBOIT alike. Without the guard band the outlines along tile borders differ,
// which is what the guard band is for.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/distance/traveled_distance.h"
#include "gpu/mesh/mesh_chunks.h"
#include "renderer/line_buffers.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"

namespace fc {
namespace {
using namespace fc::test;

// Crossing tubes: the first half opaque (with outlines), the rest transparent (volumetric);
// `triangles_per_chunk` > 0: cut into chunks that small, so that tiles cull most of them.
std::shared_ptr<const Scene> crossing_tubes(std::uint32_t triangles_per_chunk = 0) {
  const Backend backend = Backend::cpu(1);
  Scene scene;
  scene.version = 1;
  for (int part = 0; part < 2; ++part) {
    LineSet lines;
    for (int k = 0; k < 6; ++k) {
      const float a = 0.5f * float(k) + 0.2f * float(part), z = -0.4f + 0.16f * float(k) + 0.05f * float(part);
      const glm::vec3 pts[] = {{-std::cos(a), -std::sin(a), z}, {0, 0, z + 0.1f}, {std::cos(a), std::sin(a), z}};
      append_line(lines, pts, 3);
    }
    Surface s{tubes(std::move(lines), make_circle(16), 0.09f), {}, {}};
    if (triangles_per_chunk) chunk_mesh(s.mesh, backend, triangles_per_chunk);
    if (part == 1) {
      s.material = transparent(1.f, 5.f);
      s.distance_table = build_distance_table(make_circle(16), 128, backend);
    }
    scene.surfaces.push_back(std::move(s));
  }
  return std::make_shared<const Scene>(std::move(scene));
}

struct Comparison {
  float max_abs_diff = 0.f;
  int mismatched = 0;
};

// Renders `whole` in cols x rows tiles with `guard` pixels of guard band and compares the
// stitched image with the single render.
Comparison split_and_compare(Renderer& r, const View& whole, int cols, int rows, int guard, std::uint64_t* tile_triangles = nullptr) {
  const Image reference = r.render(whole);
  Comparison c;
  const std::uint64_t before = r.triangles_drawn();
  const int tw = whole.width / cols, th = whole.height / rows;
  for (int ty = 0; ty < rows; ++ty)
    for (int tx = 0; tx < cols; ++tx) {
      View tile = whole;
      tile.width = tw;
      tile.height = th;
      tile.guard_band = guard;
      // GL counts rows from the bottom; image rows (and ty) from the top.
      tile.full_size = {whole.width, whole.height};
      tile.image_offset = {tx * tw, whole.height - (ty + 1) * th};
      const Image img = r.render(tile);
      for (int y = 0; y < th; ++y)
        for (int x = 0; x < tw; ++x) {
          const glm::vec4 d = glm::abs(img.at(x, y) - reference.at(tx * tw + x, ty * th + y));
          const float m = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
          c.max_abs_diff = std::max(c.max_abs_diff, m);
          c.mismatched += m > 1.f / 255.f;
        }
    }
  if (tile_triangles) *tile_triangles = r.triangles_drawn() - before;
  return c;
}

// The crossing tubes from above, with outlines two pixels wide.
View view_of_crossing_tubes() {
  View whole;
  whole.width = 96;
  whole.height = 64;
  whole.eye = {0.3f, -2.6f, 1.4f};
  whole.view = glm::lookAt(whole.eye, glm::vec3(0), glm::vec3(0, 0, 1));
  whole.projection = glm::perspective(glm::radians(45.f), 1.5f, 0.5f, 10.f);
  whole.outlines = true;
  whole.outline_width = 2.f;
  return whole;
}

TEST(Tiles, StitchedTilesEqualTheWholeFrustum) {
  FC_REQUIRE_GL();
  Renderer r;
  r.set_scene(crossing_tubes());
  View whole = view_of_crossing_tubes();
  for (View::Transparency t : {View::Transparency::Opaque, View::Transparency::Mboit, View::Transparency::Exact}) {
    whole.transparency = t;
    const Comparison c = split_and_compare(r, whole, 3, 2, 2);
    EXPECT_LE(c.max_abs_diff, 1.f / 255.f) << "technique " << int(t) << ", " << c.mismatched << " pixels differ";
  }
  // The outline pass looks up to two pixels away: without a guard band, tile borders change it.
  whole.transparency = View::Transparency::Opaque;
  const Comparison bare = split_and_compare(r, whole, 3, 2, 0);
  EXPECT_GT(bare.mismatched, 0) << "the scene does not test the guard band";
}

// Tiles that cull most of the chunks (and the back faces of the opaque tubes) still stitch
// into the whole image, rasterized and in exact mode, whose fragments find their triangle's
// plane through the run's first triangle.
TEST(Tiles, TilesThatCullTheirChunksStitchIntoTheWholeFrustum) {
  FC_REQUIRE_GL();
  Renderer r;
  r.set_scene(crossing_tubes(16));
  View whole = view_of_crossing_tubes();
  const std::uint64_t before = r.triangles_drawn();
  r.draw(whole);
  const std::uint64_t all = r.triangles_drawn() - before;
  for (const bool exact : {false, true})
    for (View::Transparency t : {View::Transparency::Opaque, View::Transparency::Mboit, View::Transparency::Exact}) {
      whole.exact = exact;
      whole.transparency = t;
      std::uint64_t tiles = 0;
      const Comparison c = split_and_compare(r, whole, 3, 2, 2, &tiles);
      EXPECT_LE(c.max_abs_diff, 1.f / 255.f) << "technique " << int(t) << (exact ? ", exact mode, " : ", ") << c.mismatched << " pixels differ";
      EXPECT_LT(tiles, 4 * all) << "unculled, the six tiles would draw six times what the whole draws";
    }
}

// Illuminated lines cut into chunks of kSegmentsPerChunk segments: three chunks of 64 vertical
// lines, one per column of a 3 x 2 split, each chunk's last line 3 pixels short of its column's
// right border, so that its halo (5 pixels wide each side) reaches into the next column. A tile
// keeps a chunk whose strips can reach it, not only one whose lines lie in it: the stitched
// tiles equal the whole image, and each tile draws fewer segments than the whole.
TEST(Tiles, TilesKeepTheLineChunksWhoseHalosReachThem) {
  FC_REQUIRE_GL();
  LineSurface lines;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 64; ++k) {
      const float px = 32.f * float(c) + 4.f + 25.f * float(k) / 63.f;  // 4 .. 29 pixels into the column
      for (int i = 0; i <= 8; ++i) lines.lines.positions.push_back({px / 48.f - 1.f, -0.8f + 0.2f * float(i), 0.f});
      lines.lines.offsets.push_back(std::uint32_t(lines.lines.positions.size()));
    }
  ASSERT_EQ(lines.lines.segment_count(), 3 * kSegmentsPerChunk);
  const std::size_t n = lines.lines.positions.size();
  lines.lines.color_value.assign(n, 0.7f);
  lines.lines.opacity_value.assign(n, 1.f);
  for (std::size_t i = 0; i < n; ++i) lines.lines.arc_length.push_back(float(i % 9) * 0.2f);
  lines.material = grey();
  lines.style.width = 4.f;
  lines.style.halo = HaloMode::Colored;
  lines.style.halo_ratio = 2.5f;
  lines.style.halo_color = {1.f, 0.f, 0.f};
  Scene scene;
  scene.version = 1;
  scene.lines.push_back(lines);
  Renderer r;
  r.set_scene(std::make_shared<const Scene>(std::move(scene)));
  View whole = orthographic(96, 64);
  whole.transparency = View::Transparency::Opaque;
  for (const bool exact : {false, true}) {
    whole.exact = exact;
    const std::uint64_t before = r.segments_drawn();
    r.draw(whole);
    const std::uint64_t all = r.segments_drawn() - before;
    EXPECT_EQ(all, 3 * kSegmentsPerChunk);
    const std::uint64_t tiles_before = r.segments_drawn();
    const Comparison c = split_and_compare(r, whole, 3, 2, 2);
    const std::uint64_t tiles = r.segments_drawn() - tiles_before - all;  // split_and_compare draws the whole once more
    EXPECT_LE(c.max_abs_diff, 1.f / 255.f) << c.mismatched << " pixels differ" << (exact ? " (exact mode)" : "");
    // A strip may reach three of its half widths from its line (a mitre of two, a cap of one):
    // 6 pixels for these lines, whose count this is. Each column's tiles keep their own chunk
    // and their neighbours' (5 pixels away), none of the chunk beyond.
    EXPECT_EQ(tiles, 2 * (2 + 3 + 2) * kSegmentsPerChunk);
  }
}

// A tile's own sub-frustum (sub_projection) shows the same region as its window of the whole
// image; only the rasterizer's rounding may differ, at a few edge pixels.
TEST(Tiles, SubProjectionShowsTheSameRegion) {
  FC_REQUIRE_GL();
  const auto r = renderer_for(square());
  View whole = orthographic(64, 48);
  const Image reference = r->render(whole);
  View tile = whole;
  tile.width = 32;
  tile.height = 16;
  tile.projection = sub_projection(whole.projection, 64, 48, 16, 8, 32, 16);
  const Image img = r->render(tile);
  int differ = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) differ += glm::length(img.at(x, y) - reference.at(16 + x, 48 - 8 - 16 + y)) > 1e-3f;
  EXPECT_EQ(differ, 0);
}

TEST(Tiles, GuardBandKeepsTheImageWhereItWas) {
  FC_REQUIRE_GL();
  const auto r = renderer_for(square());
  View v = orthographic(40, 30);
  const Image plain = r->render(v);
  v.guard_band = 7;
  const Image guarded = r->render(v);
  ASSERT_EQ(guarded.width, 40);
  ASSERT_EQ(guarded.height, 30);
  float worst = 0.f;
  for (std::size_t i = 0; i < plain.pixels.size(); ++i) worst = std::max(worst, glm::length(plain.pixels[i] - guarded.pixels[i]));
  EXPECT_LE(worst, 1e-5f);
}

}  // namespace
}  // namespace fc
