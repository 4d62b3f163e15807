// The console's draw lists drawn with GL: a rectangle covers exactly its pixels in its
// colour, clip rectangles clip, and the console itself draws its window and nothing beside it.
#include <gtest/gtest.h>

#include "console/console.h"
#include "renderer/gui_pass.h"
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
