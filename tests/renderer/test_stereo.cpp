// Stereo from images: small squares behind, on and in front of the desktop screen; the
// parallax between the eyes' images is zero on the screen plane, positive (uncrossed) behind
// it, negative (crossed) in front, and as large as the geometry says. Then the stereo layouts.
#include <cmath>

#include <gtest/gtest.h>

#include "renderer/display_frame.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"
#include "tests/test_paths.h"

namespace fc {
namespace {
using namespace fc::test;

Display desktop() { return load_display((std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays/desktop.json").string()); }

// A square of side 0.02 m facing +z centred at (0, 1.2, z).
Mesh disc_at(float z) {
  Mesh m = square();
  for (glm::vec3& p : m.positions) p = glm::vec3(0.02f * p.x, 1.2f + 0.02f * p.y, z);
  m.ring_center = {{0.f, 1.2f, z}};
  return m;
}

// Mean x of the pixels that differ from the background.
float centroid_x(const Image& img, const glm::vec4& background) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != background) sum += x + 0.5, ++n;
  EXPECT_GT(n, 0);
  return float(sum / std::max(n, 1));
}

TEST(Stereo, ParallaxIsZeroOnTheScreenAndChangesSignAcrossIt) {
  FC_REQUIRE_GL();
  const Display d = desktop();
  const Screen& screen = d.screens[0];
  const int width = 512, height = 288;  // the monitor's 16:9
  View style;
  for (float z : {-0.2f, 0.f, 0.2f}) {
    const auto r = renderer_for(disc_at(z));
    float x[2];
    for (int e = 0; e < 2; ++e) {
      const glm::vec3 eye = eye_position(d.head, e ? Eye::Right : Eye::Left, d.stereo.eye_separation);
      const View v = channel_view(off_axis_frustum(screen, eye, 0.05f, 5.f), glm::mat4(1.f), width, height, style);
      x[e] = centroid_x(r->render(v), style.background);
    }
    const float parallax_px = x[1] - x[0];
    // On the screen the eyes' rays through the square's centre are d_object / D apart.
    const float D = 0.6f, distance = 0.6f - z;
    const float expected_m = d.stereo.eye_separation * (distance - D) / distance;
    const float expected_px = expected_m / screen.width() * float(width);
    EXPECT_NEAR(parallax_px, expected_px, 0.5f) << "square at z = " << z;
    if (z < 0.f) {
      EXPECT_GT(parallax_px, 3.f);
    } else if (z == 0.f) {
      EXPECT_NEAR(parallax_px, 0.f, 0.25f);
    } else {
      EXPECT_LT(parallax_px, -3.f);
    }
  }
}

TEST(Stereo, LayoutsPutEachEyeWhereTheModeSays) {
  FC_REQUIRE_GL();
  Display d = desktop();
  d.windows[0].size = {256, 144};
  d.windows[0].channels[0].viewport = {0, 0, 256, 144};
  const auto r = renderer_for(disc_at(0.1f), grey());
  View style;
  style.background = {0, 0, 0, 1};
  const Bounds bounds = bounds_of(disc_at(0.1f));
  // Side by side: two half-width eye images, the left eye in the left half.
  d.stereo.mode = StereoMode::SideBySide;
  const WindowFrame sbs = render_window(*r, d, 0, d.head, glm::mat4(1.f), bounds, style);
  ASSERT_EQ(sbs.eye_images.size(), 2u);
  EXPECT_EQ(sbs.eye_images[0].width, 128);
  for (int y = 0; y < 144; ++y)
    for (int x = 0; x < 128; ++x) {
      ASSERT_EQ(sbs.image.at(x, y), sbs.eye_images[0].at(x, y));
      ASSERT_EQ(sbs.image.at(128 + x, y), sbs.eye_images[1].at(x, y));
    }
  // Top-bottom: the left eye on top.
  d.stereo.mode = StereoMode::TopBottom;
  const WindowFrame tb = render_window(*r, d, 0, d.head, glm::mat4(1.f), bounds, style);
  EXPECT_EQ(tb.image.at(100, 30), tb.eye_images[0].at(100, 30));
  EXPECT_EQ(tb.image.at(100, 72 + 30), tb.eye_images[1].at(100, 30));
  // Anaglyph: red from the left eye, green and blue from the right.
  d.stereo.mode = StereoMode::Anaglyph;
  const WindowFrame ag = render_window(*r, d, 0, d.head, glm::mat4(1.f), bounds, style);
  for (int y = 0; y < 144; y += 7)
    for (int x = 0; x < 256; x += 5) {
      ASSERT_EQ(ag.image.at(x, y).r, ag.eye_images[0].at(x, y).r);
      ASSERT_EQ(ag.image.at(x, y).g, ag.eye_images[1].at(x, y).g);
      ASSERT_EQ(ag.image.at(x, y).b, ag.eye_images[1].at(x, y).b);
    }
  // Quad-buffered: a left and a right image of the whole window.
  d.stereo.mode = StereoMode::QuadBuffer;
  const WindowFrame quad = render_window(*r, d, 0, d.head, glm::mat4(1.f), bounds, style);
  EXPECT_EQ(quad.image.pixels, quad.eye_images[0].pixels);
  EXPECT_EQ(quad.right.pixels, quad.eye_images[1].pixels);
  EXPECT_NE(quad.image.pixels, quad.right.pixels);
}

// Two channels in one window, each a screen in its own viewport: each half of the window shows
// its channel, and a square straddling the two screens is cut exactly at the seam.
TEST(Stereo, SeveralViewportsInOneWindow) {
  FC_REQUIRE_GL();
  Display d;
  d.screens = {Screen{"a", {-0.2f, 1.f, -1.f}, {0.f, 1.f, -1.f}, {-0.2f, 1.2f, -1.f}},
               Screen{"b", {0.f, 1.f, -1.f}, {0.2f, 1.f, -1.f}, {0.f, 1.2f, -1.f}}};
  Window w;
  w.size = {128, 64};
  w.channels = {Channel{0, {0, 0, 64, 64}, Eye::Mono}, Channel{1, {64, 0, 64, 64}, Eye::Mono}};
  d.windows = {w};
  d.head.position = {0.f, 1.1f, 0.f};
  Mesh m = square();  // 0.1 m wide, centred on the seam, half-way to the screens
  for (glm::vec3& p : m.positions) p = glm::vec3(0.1f * p.x, 1.1f + 0.1f * p.y, -0.5f);
  const auto r = renderer_for(m, grey());
  View style;
  style.background = {0, 0, 0, 1};
  const WindowFrame f = render_window(*r, d, 0, d.head, glm::mat4(1.f), bounds_of(m), style);
  ASSERT_EQ(f.eye_images.size(), 2u);
  int covered_left = 0, covered_right = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(f.image.at(x, y), f.eye_images[0].at(x, y));
      ASSERT_EQ(f.image.at(64 + x, y), f.eye_images[1].at(x, y));
      covered_left += f.image.at(x, y) != style.background;
      covered_right += f.image.at(64 + x, y) != style.background;
    }
  // The square, 0.1 m at 0.5 m from the eye, covers 0.2 m of the screens 1 m away: 32 columns on
  // each side of the seam and all 64 rows.
  EXPECT_EQ(covered_left, 32 * 64);
  EXPECT_EQ(covered_right, 32 * 64);
  for (int y = 0; y < 64; ++y) {
    EXPECT_NE(f.image.at(63, y), style.background);
    EXPECT_NE(f.image.at(64, y), style.background);
  }
}

}  // namespace
}  // namespace fc
