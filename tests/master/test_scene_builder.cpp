#include <memory>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "master/session/scene_builder.h"

namespace fc {
namespace {

// The tornado, small: its builds take milliseconds.
SceneSpec small_tornado(float radius) {
  SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"dims": 16}, "seeding": {"count": 40},
                                                                "tracing": {"max_steps": 40}})"));
  s.extrusion.params.radius = radius;
  return s;
}

// A pipeline that has built its first scene (version 1), as a session's has.
std::shared_ptr<ScenePipeline> built_pipeline() {
  auto p = std::make_shared<ScenePipeline>();
  EXPECT_EQ(p->build(small_tornado(0.01f), Backend::cpu(1))->version, 1u);
  return p;
}

// Request r's scene is version 1 + r, whether the requests before it finished, failed or were
// superseded before they got that far: how fast a build runs does not change the numbers.
TEST(SceneBuilder, RequestsNumberTheirScenes) {
  SceneBuilder b(built_pipeline(), {BackendChoice::Cpu, 1}, /*quiet=*/true);
  SceneSpec missing = small_tornado(0.01f);
  missing.data.field = "/no/such/field.vti";
  EXPECT_EQ(b.request(missing), 1u);
  b.wait_idle();
  const std::optional<SceneBuilder::Result> failed = b.take();
  ASSERT_TRUE(failed);
  EXPECT_FALSE(failed->scene);
  EXPECT_NE(failed->error.find("/no/such/field.vti"), std::string::npos) << failed->error;
  EXPECT_EQ(b.request(small_tornado(0.02f)), 2u);
  b.wait_idle();
  const std::optional<SceneBuilder::Result> second = b.take();
  ASSERT_TRUE(second && second->scene);
  EXPECT_EQ(second->scene->version, 3u);
  for (int i = 3; i <= 6; ++i) b.request(small_tornado(0.01f + 0.002f * float(i)));
  b.wait_idle();
  const std::optional<SceneBuilder::Result> last = b.take();
  ASSERT_TRUE(last && last->scene);
  EXPECT_EQ(last->request, 6u);
  EXPECT_EQ(last->scene->version, 7u);
  EXPECT_EQ(last->spec.extrusion.params.radius, 0.01f + 0.002f * 6.f);
  EXPECT_FALSE(b.take());  // taken
}

// Ordered (played back), a newer request does not supersede one in flight: each is built and
// taken by its number, however soon the next one came.
TEST(SceneBuilder, OrderedBuildsEveryRequestAndGivesEachByItsNumber) {
  SceneBuilder b(built_pipeline(), {BackendChoice::Cpu, 1}, /*quiet=*/true, /*ordered=*/true);
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(b.request(small_tornado(0.01f + 0.002f * float(i))), std::uint64_t(i));
  const std::optional<SceneBuilder::Result> first = b.take(1);
  ASSERT_TRUE(first && first->scene);
  EXPECT_EQ(first->scene->version, 2u);
  EXPECT_EQ(first->spec.extrusion.params.radius, 0.012f);
  const std::optional<SceneBuilder::Result> third = b.take(3);  // the second is dropped with it
  ASSERT_TRUE(third && third->scene);
  EXPECT_EQ(third->scene->version, 4u);
  EXPECT_EQ(third->spec.extrusion.params.radius, 0.01f + 0.002f * 3.f);
  EXPECT_FALSE(b.take(2));
  EXPECT_FALSE(b.take(4));  // never requested: none, once the builder is idle
}

}  // namespace
}  // namespace fc
