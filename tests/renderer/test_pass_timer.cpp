// The GPU time per pass: each draw times exactly the passes its view runs, once each, and the
// times come back once the GPU has them, never twice.
#include <gtest/gtest.h>

#include "renderer/pass_timer.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"

namespace fc {
namespace {
using namespace fc::test;

// An opaque square with a transparent one in front of it.
std::unique_ptr<Renderer> opaque_and_transparent() {
  Mesh front = square();
  for (glm::vec3& p : front.positions) p.z = 0.5f;
  Scene scene;
  scene.version = 1;
  scene.surfaces.push_back(Surface{square(), {}, grey()});
  scene.surfaces.push_back(Surface{front, {}, transparent(0.5f)});
  auto r = std::make_unique<Renderer>();
  r->set_scene(std::make_shared<const Scene>(std::move(scene)));
  return r;
}

std::vector<std::string> names(const PassTimes& t) {
  std::vector<std::string> out;
  for (const auto& [name, ms] : ran_passes(t, false)) out.push_back(name);
  return out;
}

TEST(PassTimer, EachDrawTimesThePassesItsViewRuns) {
  FC_REQUIRE_GL();
  const auto r = opaque_and_transparent();
  View v = orthographic(64, 48);
  v.outlines = true;
  r->draw(v);
  r->draw(v);
  glFinish();
  const PassTimes t = r->take_pass_times();
  EXPECT_EQ(t.draws, 2);
  EXPECT_EQ(names(t), (std::vector<std::string>{"opaque", "outlines", "moments", "resolve", "composite"}));
  for (std::size_t i = 0; i < kPassCount; ++i) {
    EXPECT_EQ(t.runs[i], t.runs[i] ? 2 : 0) << pass_name(Pass(i));
    if (!t.runs[i]) {
      EXPECT_EQ(t.ms[i], 0.0) << pass_name(Pass(i)) << " did not run";
    }
  }
  EXPECT_GT(t.total_ms(), 0.0) << "two draws of two squares take some GPU time";
  EXPECT_EQ(r->take_pass_times().draws, 0) << "taken: nothing new";

  v.outlines = false;
  v.transparency = View::Transparency::Blended;
  r->draw(v);
  v.transparency = View::Transparency::Exact;  // depth peeling, in exact mode (wall tiles)
  v.exact = true;
  r->draw(v);
  v.exact = false;
  v.transparency = View::Transparency::Opaque;
  r->draw(v);
  glFinish();
  const PassTimes u = r->take_pass_times();
  EXPECT_EQ(u.draws, 3);
  EXPECT_EQ(names(u), (std::vector<std::string>{"planes", "opaque", "blended", "peeling"}));
  EXPECT_EQ(u.runs[std::size_t(Pass::Opaque)], 3);
  EXPECT_EQ(u.runs[std::size_t(Pass::Planes)], 1) << "only exact mode (View::exact) makes the triangles' planes";
}

TEST(PassTimer, PerDrawTimesAreTheSumsOverTheDraws) {
  PassTimes t;
  t.draws = 4;
  t.ms[std::size_t(Pass::Moments)] = 8.0;
  t.runs[std::size_t(Pass::Moments)] = 4;
  t.runs[std::size_t(Pass::Halos)] = 4;  // ran, took no measurable time: still named
  const auto per_draw = ran_passes(t, true);
  ASSERT_EQ(per_draw.size(), 2u);
  EXPECT_EQ(per_draw[0].first, "halos");
  EXPECT_EQ(per_draw[0].second, 0.0);
  EXPECT_EQ(per_draw[1].first, "moments");
  EXPECT_DOUBLE_EQ(per_draw[1].second, 2.0);
  EXPECT_DOUBLE_EQ(ran_passes(t, false)[1].second, 8.0);
}

}  // namespace
}  // namespace fc
