// The console's draw lists drawn with GL: a rectangle covers exactly its pixels in its
// colour, clip rectangles clip, and the console itself draws its window and nothing beside it.
#include <gtest/gtest.h>

#include "console/console.h"
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/gui_pass.h"
#include "renderer/renderer.h"
#include "tests/renderer/gl_test_context.h"

namespace fc {
namespace {

// A white 1x1 font atlas and a quad of one colour from (x0, y0) to (x1, y1).
GuiDrawList quad(glm::ivec2 size, glm::vec4 rect, std::uint32_t rgba, glm::vec4 clip) {
  GuiDrawList l;
  l.size = size;
  auto font = std::make_shared<GuiFontAtlas>();
  font->width = font->height = 1;
  font->rgba = {255, 255, 255, 255};
  font->version = 1;
  l.font = font;
  l.vertices = {{{rect.x, rect.y}, {0.5f, 0.5f}, rgba}, {{rect.z, rect.y}, {0.5f, 0.5f}, rgba}, {{rect.z, rect.w}, {0.5f, 0.5f}, rgba}, {{rect.x, rect.w}, {0.5f, 0.5f}, rgba}};
  l.indices = {0, 1, 2, 0, 2, 3};
  l.commands = {{clip, 0, 6}};
  return l;
}

TEST(GuiPass, AQuadCoversExactlyItsPixelsAndItsClipRectangle) {
  FC_REQUIRE_GL();
  GuiPass pass;
  // Opaque red from (4, 2) to (12, 10), clipped to x < 8, in a 16 x 12 target.
  pass.draw_to_texture(quad({16, 12}, {4.f, 2.f, 12.f, 10.f}, 0xff0000ffu, {0.f, 0.f, 8.f, 12.f}));
  const Image img = pass.capture_texture();
  ASSERT_EQ(img.width, 16);
  ASSERT_EQ(img.height, 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool inside = x >= 4 && x < 8 && y >= 2 && y < 10;
      const glm::vec4 p = img.at(x, y);
      EXPECT_EQ(p, inside ? glm::vec4(1.f, 0.f, 0.f, 1.f) : glm::vec4(0.f)) << x << ", " << y;
    }
  }
}

TEST(GuiPass, HalfTransparentGuiBlendsInSrgbOverTheImage) {
  FC_REQUIRE_GL();
  GuiPass pass;
  pass.draw_to_texture(quad({2, 1}, {0.f, 0.f, 1.f, 1.f}, 0x80ffffffu, {0.f, 0.f, 2.f, 1.f}));  // white at alpha 128/255 on pixel 0
  Image image;
  image.width = 2, image.height = 1;
  image.pixels = {glm::vec4(0.f, 0.f, 0.f, 1.f), glm::vec4(0.5f, 0.25f, 0.125f, 1.f)};
  composite_gui(image, pass.capture_texture());
  // sRGB 128/255 over black is sRGB 0.502: linear 0.216.
  EXPECT_NEAR(image.pixels[0].r, 0.216f, 0.004f);
  EXPECT_EQ(image.pixels[1], glm::vec4(0.5f, 0.25f, 0.125f, 1.f));  // untouched beside it
}

TEST(GuiPass, TheConsoleDrawsItsWindowAndLeavesTheSceneBesideIt) {
  FC_REQUIRE_GL();
  Console console;
  ConsoleState state;
  GuiPass pass;
  for (int p = 0; p < kConsolePanelCount; ++p) {
    console.select(ConsolePanel(p));
    pass.draw_to_texture(console.frame(state, {}, {800, 500}, 1.f / 60.f).draw);
    const Image img = pass.capture_texture();
    int covered = 0, beside = 0, bright = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const glm::vec4 c = img.at(x, y);
        if (x < 460 && c.a > 0.5f) ++covered;
        if (x > 480 && c.a > 0.f) ++beside;
        if (x < 460 && c.r + c.g + c.b > 0.5f) ++bright;  // text and widgets
      }
    }
    EXPECT_GT(covered, 460 * 500 * 9 / 10) << kConsolePanelNames[p];
    EXPECT_EQ(beside, 0) << kConsolePanelNames[p];
    EXPECT_GT(bright, 500) << kConsolePanelNames[p];
  }
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(RoomPanelPass, ThePanelIsDrawnOpaqueWhereItsQuadProjects) {
  FC_REQUIRE_GL();
  GuiPass pass;
  // A panel texture: opaque red in its top left quarter, nothing (the panel's ground) elsewhere.
  const GLuint texture = pass.draw_to_texture(quad({64, 32}, {0.f, 0.f, 32.f, 16.f}, 0xff0000ffu, {0.f, 0.f, 64.f, 32.f}));
  Renderer r;
  r.set_scene(std::make_shared<const Scene>());
  View v;
  v.width = 80, v.height = 40;
  v.view = glm::mat4(1.f);
  v.projection = glm::ortho(-2.f, 2.f, -1.f, 1.f, 0.1f, 10.f);
  v.background = {0.f, 0.f, 1.f, 1.f};
  v.panel_texture = texture;
  v.panel_corners = {glm::vec3(-1, -0.5f, -1), glm::vec3(1, -0.5f, -1), glm::vec3(1, 0.5f, -1), glm::vec3(-1, 0.5f, -1)};
  const Image img = r.render(v);
  // The quad spans x in [20, 60) and y in [10, 30) of the 80 x 40 image (rows top down): the
  // GUI's top left quarter is its top left.
  EXPECT_EQ(img.at(5, 20), v.background);
  EXPECT_EQ(img.at(30, 14), glm::vec4(1.f, 0.f, 0.f, 1.f));
  EXPECT_NE(img.at(30, 26), glm::vec4(1.f, 0.f, 0.f, 1.f));
  const glm::vec4 ground = img.at(50, 20);
  EXPECT_NEAR(ground.r, 0.0031f, 0.001f);  // sRGB 0.04: the panel's own dark ground
  EXPECT_EQ(ground.a, 1.f);
  EXPECT_EQ(img.at(30, 5), v.background);
}

}  // namespace
}  // namespace fc

#include "config/display.h"
#include "console/room_panel.h"
#include "renderer/display_frame.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

// The console's panel seen by both eyes on the CAVE's front wall: each eye's image shows the
// panel's left edge where the line from that eye through the edge meets the wall, within half
// a pixel, so the stereo pair puts the panel at its depth (and at the wall's plane, with zero
// parallax, when it lies on the wall).
TEST(RoomPanelPass, BothEyesSeeThePanelAtItsDepth) {
  FC_REQUIRE_GL();
  const Display d = scaled_display(load_display(std::string(FC_TEST_DATA_DIR) + "/../../config/displays/cave4.json"), 0.25f);
  int front_window = -1;
  for (std::size_t w = 0; w < d.windows.size(); ++w)
    if (d.screens[std::size_t(d.windows[w].channels[0].screen)].name == "front") front_window = int(w);
  ASSERT_GE(front_window, 0);
  const Window& window = d.windows[std::size_t(front_window)];
  const Screen& screen = d.screens[std::size_t(window.channels[0].screen)];
  GuiPass pass;
  const GLuint texture = pass.draw_to_texture(quad({64, 48}, {0.f, 0.f, 64.f, 48.f}, 0xff00ff00u, {0.f, 0.f, 64.f, 48.f}));  // green
  Renderer r;
  r.set_scene(std::make_shared<const Scene>());
  for (const float offset : {0.4f, 0.f}) {  // in front of the wall, and on it
    RoomPanel panel = default_room_panel(d);
    panel.centre = panel.centre - (0.4f - offset) * screen.normal();
    Bounds room;
    for (const glm::vec3& c : panel.corners()) room.add(c);
    View style;
    style.background = {0.f, 0.f, 0.f, 1.f};
    style.panel_texture = texture;
    style.panel_corners = panel.corners();
    std::vector<float> edges(2, -1.f);  // left, right
    for (const EyeView& v : eye_views(window, d.stereo)) {
      if (v.eye == Eye::Mono) continue;
      const Image img = r.render(eye_view(d, window, v, d.head, glm::mat4(1.f), room, style));
      // Where the line from the eye through the panel's left edge (at the panel's centre
      // height) meets the wall, in the image's pixels.
      const glm::vec3 eye = eye_position(d.head, v.eye, d.stereo.eye_separation);
      const glm::vec3 edge = panel.centre - 0.5f * panel.width * panel.right;
      const float t = glm::dot(screen.bottom_left - eye, screen.normal()) / glm::dot(edge - eye, screen.normal());
      const glm::vec3 on_wall = eye + t * (edge - eye);
      const float x = glm::dot(on_wall - screen.bottom_left, screen.right()) / screen.width() * float(img.width);
      const float y = (1.f - glm::dot(on_wall - screen.bottom_left, screen.up()) / screen.height()) * float(img.height);
      const int row = int(y);
      int first = -1;
      for (int c = 0; c < img.width && first < 0; ++c)
        if (img.at(c, row).g > 0.5f) first = c;
      ASSERT_GE(first, 0) << "eye " << int(v.eye) << ": no panel on row " << row;
      // The first pixel whose centre the edge passes lies within half a pixel of it.
      EXPECT_LE(std::abs(float(first) - x), 0.5f + 1e-3f) << "eye " << int(v.eye) << ", panel " << offset << " m in front of the wall";
      edges[v.eye == Eye::Left ? 0 : 1] = float(first);
    }
    ASSERT_GE(edges[0], 0.f);
    ASSERT_GE(edges[1], 0.f);
    if (offset == 0.f) EXPECT_EQ(edges[0], edges[1]) << "a panel on the wall has zero parallax";
    else EXPECT_GT(edges[0], edges[1]) << "a panel in front of the wall has crossed disparity (the left eye sees it further right)";
  }
}

}  // namespace
}  // namespace fc
