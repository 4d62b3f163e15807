// Off-axis projection math: CAVE walls from the centre and off centre, eyes, a turning head,
// and the seams between walls.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "renderer/channel_frustum.h"
#include "renderer/display_frame.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

Display cave() { return load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/cave4.json").string()); }

TEST(ChannelFrustum, CubeCentreGivesSymmetricNinetyDegreeFrusta) {
  const Display d = cave();
  const glm::vec3 centre(0.f, 1.5f, 0.f);
  for (const Screen& s : d.screens) {
    const ChannelFrustum f = off_axis_frustum(s, centre, 0.1f, 10.f);
    EXPECT_NEAR(f.left, -f.right, 1e-6f) << s.name;
    EXPECT_NEAR(f.bottom, -f.top, 1e-6f) << s.name;
    EXPECT_NEAR(f.right / f.near, 1.f, 1e-5f) << s.name << ": half angle 45 degrees";
    EXPECT_NEAR(f.top / f.near, 1.f, 1e-5f) << s.name;
    // The screen's centre is straight ahead.
    const glm::vec3 c = 0.5f * (s.bottom_left + s.top_right());
    const glm::vec3 ndc = project_to_channel(f, c);
    EXPECT_NEAR(ndc.x, 0.f, 1e-5f);
    EXPECT_NEAR(ndc.y, 0.f, 1e-5f);
  }
}

TEST(ChannelFrustum, OffCentreHeadGivesTheFrustumComputedByHand) {
  const Screen front = cave().screens[1];  // screens are sorted by name: floor, front, left, right
  ASSERT_EQ(front.name, "front");
  const glm::vec3 eye(0.5f, 1.2f, -0.3f);
  const float n = 0.1f, d = 1.2f;  // the front wall is at z = -1.5
  const ChannelFrustum f = off_axis_frustum(front, eye, n, 20.f);
  EXPECT_NEAR(f.left, (-1.5f - 0.5f) * n / d, 1e-6f);
  EXPECT_NEAR(f.right, (1.5f - 0.5f) * n / d, 1e-6f);
  EXPECT_NEAR(f.bottom, (0.f - 1.2f) * n / d, 1e-6f);
  EXPECT_NEAR(f.top, (3.f - 1.2f) * n / d, 1e-6f);
  // The screen's corners land on the frustum's corners.
  EXPECT_NEAR(project_to_channel(f, front.bottom_left).x, -1.f, 1e-5f);
  EXPECT_NEAR(project_to_channel(f, front.top_right()).y, 1.f, 1e-5f);
  EXPECT_THROW(off_axis_frustum(front, glm::vec3(0.f, 1.f, -2.f), n, 20.f), std::invalid_argument);  // behind the wall
}

// People walk out of CAVEs: a head behind a screen (or on it) sees through it from 1 cm in
// front, and every channel still gets a frustum.
TEST(ChannelFrustum, AHeadBehindAScreenSeesFromJustInFrontOfIt) {
  const Display d = cave();
  const Screen& front = d.screens[1];
  EXPECT_NEAR(eye_distance(front, glm::vec3(0.f, 1.f, -1.f)), 0.5f, 1e-6f);
  EXPECT_NEAR(eye_distance(front, glm::vec3(0.f, 1.f, -2.f)), -0.5f, 1e-6f);
  const glm::vec3 moved = eye_in_front(front, glm::vec3(0.2f, 1.f, -2.f));
  EXPECT_NEAR(eye_distance(front, moved), kMinEyeDistance, 1e-6f);
  EXPECT_NEAR(moved.x, 0.2f, 1e-6f) << "moved along the screen's normal only";
  EXPECT_EQ(eye_in_front(front, glm::vec3(0.f, 1.f, 0.f)), glm::vec3(0.f, 1.f, 0.f)) << "an eye in front stays where it is";
  // Every eye view of the CAVE renders with the head outside it.
  HeadPose out;
  out.position = glm::vec3(0.f, 1.7f, -2.5f);  // a metre behind the front screen
  Bounds world;
  world.add(glm::vec3(-1.f));
  world.add(glm::vec3(1.f));
  for (std::size_t w = 0; w < d.windows.size(); ++w)
    for (const EyeView& v : eye_views_of(d, int(w))) {
      const ChannelFrustum f = eye_view_frustum(d, d.windows[w], v, out, fit_scene_to_room(world, d), world);
      EXPECT_TRUE(std::isfinite(f.left) && std::isfinite(f.right) && std::isfinite(f.top) && f.near > 0.f) << "window " << w;
    }
}

TEST(ChannelFrustum, EyesSitHalfTheSeparationAlongTheHeadsRight) {
  HeadPose head;
  head.position = {0.2f, 1.6f, 0.1f};
  head.orientation = glm::angleAxis(glm::radians(30.f), glm::vec3(0, 1, 0));
  const glm::vec3 l = eye_position(head, Eye::Left, 0.064f), r = eye_position(head, Eye::Right, 0.064f);
  EXPECT_NEAR(glm::length(r - l), 0.064f, 1e-6f);
  const glm::vec3 right = head.orientation * glm::vec3(1, 0, 0);
  EXPECT_NEAR(glm::dot(glm::normalize(r - l), right), 1.f, 1e-6f);
  EXPECT_NEAR(glm::length(0.5f * (l + r) - head.position), 0.f, 1e-6f);
  EXPECT_EQ(eye_position(head, Eye::Mono, 0.064f), head.position);
}

TEST(ChannelFrustum, TurningTheHeadKeepsTheScreensFixedInTheRoom) {
  const Display d = cave();
  // A point on a screen shows at the same place for either eye and any head orientation.
  for (float degrees : {0.f, 25.f, -60.f}) {
    HeadPose head;
    head.position = {0.1f, 1.7f, 0.2f};
    head.orientation = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
    for (const Screen& s : d.screens) {
      const glm::vec3 p = s.bottom_left + 0.3f * (s.bottom_right - s.bottom_left) + 0.6f * (s.top_left - s.bottom_left);
      for (Eye e : {Eye::Left, Eye::Right}) {
        const glm::vec3 ndc = project_to_channel(off_axis_frustum(s, eye_position(head, e, 0.064f), 0.1f, 10.f), p);
        EXPECT_NEAR(ndc.x, -0.4f, 1e-4f) << s.name << " " << degrees;
        EXPECT_NEAR(ndc.y, 0.2f, 1e-4f) << s.name << " " << degrees;
      }
    }
  }
}

// Where a projected point lies on the screen, in room coordinates.
glm::vec3 on_screen(const Screen& s, const glm::vec3& ndc) {
  return s.bottom_left + 0.5f * (ndc.x + 1.f) * (s.bottom_right - s.bottom_left) + 0.5f * (ndc.y + 1.f) * (s.top_left - s.bottom_left);
}

TEST(ChannelFrustum, LinesMeetThemselvesAtCaveSeams) {
  const Display d = cave();
  const Screen &front = d.screens[1], &left = d.screens[2], &floor = d.screens[0];
  HeadPose head;
  head.position = {0.3f, 1.6f, 0.4f};
  const glm::vec3 eye = eye_position(head, Eye::Left, 0.064f);
  const ChannelFrustum f = off_axis_frustum(front, eye, 0.05f, 10.f), l = off_axis_frustum(left, eye, 0.05f, 10.f),
                       b = off_axis_frustum(floor, eye, 0.05f, 10.f);
  // A line in the room whose points' rays cross the front-left seam (x = z = -1.5) at every
  // height: each such point appears on both walls at the same room position, on the seam.
  for (float height : {0.2f, 1.0f, 2.4f}) {
    const glm::vec3 seam(-1.5f, height, -1.5f);
    const glm::vec3 p = eye + 0.6f * (seam - eye);  // inside the CAVE, in front of the seam
    const glm::vec3 a = project_to_channel(f, p), c = project_to_channel(l, p);
    EXPECT_NEAR(a.x, -1.f, 1e-5f);
    EXPECT_NEAR(c.x, 1.f, 1e-5f);
    EXPECT_NEAR(glm::length(on_screen(front, a) - seam), 0.f, 1e-5f);
    EXPECT_NEAR(glm::length(on_screen(left, c) - seam), 0.f, 1e-5f);
  }
  // The front-floor seam too.
  const glm::vec3 seam(0.7f, 0.f, -1.5f);
  const glm::vec3 p = eye + 0.4f * (seam - eye);
  EXPECT_NEAR(glm::length(on_screen(front, project_to_channel(f, p)) - seam), 0.f, 1e-5f);
  EXPECT_NEAR(glm::length(on_screen(floor, project_to_channel(b, p)) - seam), 0.f, 1e-5f);
}

TEST(ChannelFrustum, DepthRangeHoldsTheSceneAndAgreesAcrossAPlane) {
  const Display d = load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/wall3x2.json").string());
  const glm::vec3 eye(0.f, 1.7f, 0.f), centre(0.f, 1.7f, -2.f);
  const glm::vec2 a = depth_range(d.screens[0], eye, centre, 0.5f), b = depth_range(d.screens[5], eye, centre, 0.5f);
  EXPECT_EQ(a, b);
  EXPECT_LE(a.x, 1.5f);
  EXPECT_GE(a.y, 2.5f);
}

}  // namespace
}  // namespace fc
