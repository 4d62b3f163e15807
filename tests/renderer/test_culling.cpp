// Culling per channel changes no pixel: back faces of closed tubes are culled only where nothing
// can show them (not from inside a tube, not where the near plane or the depth cut-off opens
// one), and the chunks outside a channel's frustum are not drawn at all; in exact mode too.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/mesh/mesh_chunks.h"
#include "renderer/surface_buffers.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"

namespace fc {
namespace {
using namespace fc::test;

// Three helical tubes about the z axis, cut into chunks of 64 triangles.
Mesh helices() {
  LineSet lines;
  for (int l = 0; l < 3; ++l) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 40; ++i) {
      const float a = 0.25f * float(i) + 2.1f * float(l);
      pts.push_back({0.6f * std::cos(a), 0.6f * std::sin(a), -1.f + 0.05f * float(i)});
    }
    append_line(lines, pts.data(), pts.size());
  }
  Mesh m = tubes(std::move(lines), make_circle(12), 0.12f);
  chunk_mesh(m, Backend::cpu(1), 64);
  return m;
}

// The same mesh drawn as it was before culling: one chunk, both sides of every triangle.
Mesh unculled(Mesh m) {
  m.closed = false;
  m.chunks.clear();
  return m;
}

std::shared_ptr<const Scene> scene_of(std::vector<Mesh> meshes) {
  Scene s;
  s.version = 1;
  for (Mesh& m : meshes) s.surfaces.push_back(Surface{std::move(m), {}, grey()});
  return std::make_shared<const Scene>(std::move(s));
}

float max_difference(const Image& a, const Image& b) {
  float worst = 0.f;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec4 d = glm::abs(a.pixels[i] - b.pixels[i]);
    worst = std::max({worst, d.r, d.g, d.b, d.a});
  }
  return worst;
}

bool shows_something(const Image& img, const glm::vec4& background) {
  return std::any_of(img.pixels.begin(), img.pixels.end(), [&](const glm::vec4& p) { return p != background; });
}

View looking_at(glm::vec3 eye, glm::vec3 target, float near, glm::vec3 up = {0, 0, 1}) {
  View v;
  v.width = 96;
  v.height = 64;
  v.eye = eye;
  v.view = glm::lookAt(eye, target, up);
  v.projection = glm::perspective(glm::radians(50.f), 1.5f, near, 20.f);
  return v;
}

// Draws `v` with both renderers and says how many triangles the culled one drew.
struct Pair {
  Renderer culled, whole;
  std::uint64_t compare(const View& v, float& difference) {
    const std::uint64_t before = culled.triangles_drawn();
    const Image a = culled.render(v);
    const std::uint64_t drawn = culled.triangles_drawn() - before;
    difference = max_difference(a, whole.render(v));
    EXPECT_TRUE(shows_something(a, v.background));
    return drawn;
  }
};

TEST(Culling, BackFacesCulledFromOutsideChangeNoPixel) {
  FC_REQUIRE_GL();
  const Mesh m = helices();
  ASSERT_TRUE(m.closed);
  ASSERT_GT(m.chunks.size(), 20u);
  Pair p;
  p.culled.set_scene(scene_of({m}));
  p.whole.set_scene(scene_of({unculled(m)}));
  View v = looking_at({2.5f, -3.f, 1.5f}, {0, 0, 0}, 0.5f);
  v.outlines = true;
  for (const bool exact : {false, true}) {
    v.exact = exact;
    float d = 0.f;
    EXPECT_EQ(p.compare(v, d), m.triangle_count()) << "the whole mesh is in view";
    EXPECT_EQ(d, 0.f) << (exact ? "exact mode" : "rasterized");
  }
}

// Exact mode draws, of the chunks a view keeps, only the triangles whose planes face the eye
// where a pass culls back faces (front_faces.comp): the opaque and the transparent (MBOIT)
// helices look as the rasterizer draws them with its own culling, to within the rounding that
// tells the two modes apart, and none of them is missing.
TEST(Culling, ExactModeDrawsTheFrontFacesTheRasterizerKeeps) {
  FC_REQUIRE_GL();
  Mesh m = helices();
  for (const bool transparent_tubes : {false, true}) {
    Scene s;
    s.version = 1;
    s.surfaces.push_back(Surface{m, {}, transparent_tubes ? transparent(0.5f, 0.f, "grey") : grey()});
    Renderer r;
    r.set_scene(std::make_shared<const Scene>(std::move(s)));
    View v = looking_at({2.5f, -3.f, 1.5f}, {0, 0, 0}, 0.5f);
    v.background = {0.f, 0.f, 0.f, 1.f};
    const Image rasterized = r.render(v);
    v.exact = true;
    const Image exact = r.render(v);
    int differ = 0;
    for (std::size_t i = 0; i < exact.pixels.size(); ++i) {
      const glm::vec4 d = glm::abs(exact.pixels[i] - rasterized.pixels[i]);
      differ += std::max({d.r, d.g, d.b}) > 0.02f;
    }
    // 2 and 3 silhouette pixels, where the modes' depths round apart; one triangle missing from
    // each chunk: 15 and 18.
    EXPECT_LE(differ, 6) << (transparent_tubes ? "transparent" : "opaque") << ": pixels that differ by more than rounding";
    EXPECT_TRUE(shows_something(exact, v.background));
  }
}

TEST(Culling, AnEyeInsideATubeSeesItsInside) {
  FC_REQUIRE_GL();
  Mesh tube = straight_tube(2.f, make_circle(12), 0.5f);
  chunk_mesh(tube, Backend::cpu(1), 16);
  Pair p;
  p.culled.set_scene(scene_of({tube}));
  p.whole.set_scene(scene_of({unculled(tube)}));
  for (const bool exact : {false, true}) {
    View v = looking_at({-1.f, 0.1f, 0.05f}, {1.f, 0.f, 0.f}, 0.05f);  // inside, looking along the axis
    v.exact = exact;
    float d = 0.f;
    p.compare(v, d);
    EXPECT_EQ(d, 0.f) << "its inner wall shows, as drawn unculled" << (exact ? " (exact mode)" : "");
  }
}

TEST(Culling, TheNearPlaneAndTheDepthCutOffOpenClosedTubes) {
  FC_REQUIRE_GL();
  const Mesh m = helices();
  Pair p;
  p.culled.set_scene(scene_of({m}));
  p.whole.set_scene(scene_of({unculled(m)}));
  // The near plane through the helices: their cut ends show the inner walls.
  View v = looking_at({1.2f, -1.2f, 0.2f}, {0, 0, 0}, 1.4f);
  float d = 0.f;
  p.compare(v, d);
  EXPECT_EQ(d, 0.f) << "near plane";
  // The depth cut-off through them, seen from outside.
  v = looking_at({2.5f, -3.f, 1.5f}, {0, 0, 0}, 0.5f);
  v.depth_cutoff = 4.2f;
  p.compare(v, d);
  EXPECT_EQ(d, 0.f) << "cut-off";
}

TEST(Culling, AChannelDrawsOnlyTheChunksItsFrustumMeets) {
  FC_REQUIRE_GL();
  Mesh left = straight_tube(1.f, make_circle(12), 0.2f), right = left;
  for (glm::vec3& q : left.positions) q.y -= 4.f;
  for (glm::vec3& q : right.positions) q.y += 4.f;
  for (Mesh* m : {&left, &right}) {
    for (glm::vec3& c : m->ring_center) c.y += m == &left ? -4.f : 4.f;
    chunk_mesh(*m, Backend::cpu(1), 32);
  }
  Pair p;
  p.culled.set_scene(scene_of({left, right}));
  p.whole.set_scene(scene_of({unculled(left), unculled(right)}));
  float d = 0.f;
  // Looking down at the left tube only, then at both.
  const glm::vec3 north(0, 1, 0);
  EXPECT_EQ(p.compare(looking_at({0.f, -4.f, 3.f}, {0.f, -4.f, 0.f}, 0.5f, north), d), left.triangle_count());
  EXPECT_EQ(d, 0.f);
  EXPECT_EQ(p.compare(looking_at({0.f, 0.f, 12.f}, {0.f, 0.f, 0.f}, 0.5f, north), d), left.triangle_count() + right.triangle_count());
  EXPECT_EQ(d, 0.f);
  // Half of the left tube: about half its chunks.
  const std::uint64_t half = p.compare(looking_at({1.f, -4.f, 1.f}, {1.f, -4.f, 0.f}, 0.5f, north), d);
  EXPECT_EQ(d, 0.f);
  EXPECT_GT(half, left.triangle_count() / 4);
  EXPECT_LT(half, left.triangle_count() * 3 / 4);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// Opaque passes draw the chunks they keep nearest first, so that the depth test rejects hidden
// fragments before they are shaded; transparent ones keep the index order. Four chunks on the
// view axis: chunks 2, 0, 1, 3 from the eye.
TEST(Culling, OpaqueChunksAreDrawnNearestFirst) {
  SurfaceBuffers b;  // no GL needed: culling is the CPU's
  b.closed = true;
  b.index_count = 4 * 3;
  const float z[] = {1.f, -1.f, 2.f, -2.f};  // the eye at z = 5 looks down -z
  for (std::uint32_t i = 0; i < 4; ++i) {
    MeshChunk c;
    c.first_index = 3 * i, c.index_count = 3;
    c.lo = c.pieces_lo = {-0.1f, -0.1f, z[i] - 0.1f};
    c.hi = c.pieces_hi = {0.1f, 0.1f, z[i] + 0.1f};
    b.chunks.push_back(c);
  }
  const View v = test::orthographic(64, 64);
  const glm::mat4 vp = v.projection * v.view;
  const glm::vec4 everything(-1.f, 1.f, -1.f, 1.f);
  auto order = [&](const DrawRuns& r) {
    std::vector<std::uintptr_t> firsts;
    for (std::size_t k = 0; k < r.offsets.size(); ++k)
      for (GLsizei n = 0; n < r.counts[k]; n += 3) firsts.push_back(reinterpret_cast<std::uintptr_t>(r.offsets[k]) / 12u + std::uintptr_t(n) / 3u);
    return firsts;
  };
  b.cull_to(vp, everything, glm::vec4(0.f), true);
  EXPECT_EQ(order(b.hidden_backs), (std::vector<std::uintptr_t>{2, 0, 1, 3}));
  b.cull_to(vp, everything, glm::vec4(0.f), false);
  EXPECT_EQ(order(b.hidden_backs), (std::vector<std::uintptr_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace fc
