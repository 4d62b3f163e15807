// Colour ranges and the colour legend in the renderer: a line shows the colour of the map at
// its value's place in the range the material's window spans; the legend's bar runs through
// the map from the bottom up, its text is drawn, and tiles of a larger image draw exactly
// their part of the legend the whole image draws; only the channels of the display's legend
// screen draw it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "config/display.h"
#include "core/colormap.h"
#include "master/scene_pipeline.h"
#include "renderer/display_frame.h"
#include "renderer/font_atlas.h"
#include "renderer/legend_layout.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"
#include "tests/test_paths.h"

namespace fc {
namespace {
using namespace fc::test;

// `map` (256 entries over [0, 1]) as a linearly filtered 256-texel texture reads it at x.
glm::vec3 sampled(const std::vector<glm::vec3>& map, float x) {
  const float c = std::clamp(x * float(map.size()) - 0.5f, 0.f, float(map.size() - 1));
  const std::size_t k = std::min(std::size_t(c), map.size() - 2);
  return map[k] + (map[k + 1] - map[k]) * (c - float(k));
}

// A horizontal line across the view with one normalized colour value, in a scene whose colour
// attribute "speed" spans 0 .. 10.
std::shared_ptr<const Scene> line_scene(float value, const Material& material) {
  static std::uint64_t version = 0;  // a renderer uploads each version once
  Scene scene;
  scene.version = ++version;
  LineSurface s{{}, material, {}};
  for (int i = 0; i <= 4; ++i) {
    s.lines.positions.push_back({-0.9f + 0.45f * float(i), 0.f, 0.f});
    s.lines.color_value.push_back(value);
    s.lines.opacity_value.push_back(value);
    s.lines.arc_length.push_back(0.45f * float(i));
  }
  s.lines.offsets = {0, 5};
  s.style.width = 6.f;
  scene.lines.push_back(std::move(s));
  scene.color_range = {"speed", 0.f, 10.f, 2.f, 4.f};
  return std::make_shared<const Scene>(std::move(scene));
}

// The headlit line's colour of base colour `base` (core/illuminated_lines.h, at s = t = 0).
glm::vec3 lit(glm::vec3 base) {
  const LineShading shading;
  return (shading.ambient + shading.diffuse) * base + glm::vec3(shading.specular);
}

TEST(ColourRange, ALineShowsTheMapAtItsValuesPlaceInTheRange) {
  FC_REQUIRE_GL();
  const std::vector<glm::vec3> map = colormap_table("viridis");
  // Value 3 of 0 .. 10 (normalized 0.3); the scene's values span 2 .. 4 robustly.
  const auto scene = line_scene(0.3f, Material{});
  SceneSpec spec;
  spec.render.lines = LineDrawing{};
  spec.render.lines->style.width = 6.f;
  Renderer r;
  r.set_scene(scene);
  View v = orthographic(64, 64);
  v.background = {0, 0, 0, 0};
  auto probe = [&](std::uint64_t version) {
    r.set_style(scene_style(spec, *scene, version));
    return glm::vec3(r.render(v).at(32, 31));
  };
  // The data's range: 3 is the middle of the map.
  glm::vec3 p = probe(2), e = lit(sampled(map, 0.5f));
  EXPECT_NEAR(p.r, e.r, 0.01f);
  EXPECT_NEAR(p.g, e.g, 0.01f);
  EXPECT_NEAR(p.b, e.b, 0.01f);
  // A range fixed at 3 .. 13 puts it at the low end, one at -7 .. 3 at the high end.
  spec.render.range = glm::vec2(3.f, 13.f);
  p = probe(3), e = lit(sampled(map, 0.f));
  EXPECT_NEAR(p.g, e.g, 0.01f);
  EXPECT_NEAR(p.b, e.b, 0.01f);
  spec.render.range = glm::vec2(-7.f, 3.f);
  p = probe(4), e = lit(sampled(map, 1.f));
  EXPECT_NEAR(p.r, e.r, 0.01f);
  EXPECT_NEAR(p.g, e.g, 0.01f);
  // 0 .. 10, the whole range: the map at 0.3.
  spec.render.range = glm::vec2(0.f, 10.f);
  EXPECT_NEAR(probe(5).g, lit(sampled(map, 0.3f)).g, 0.01f);
  // Below the window the value clamps to the low end.
  Material below;
  below.value_window = {0.5f, 1.f};
  r.set_scene(line_scene(0.3f, below));
  EXPECT_NEAR(glm::vec3(r.render(v).at(32, 31)).g, lit(sampled(map, 0.f)).g, 0.01f);
}

// The legend's layout for a view, as the renderer makes it.
std::vector<LegendQuad> legend_of(const View& v, const ColorLegend& legend) {
  const glm::ivec4 area(0, 0, v.full_size.x > 0 ? v.full_size.x : v.width, v.full_size.x > 0 ? v.full_size.y : v.height);
  return layout_legend(legend, area, v.legend_corner, rasterize_font(kLegendFontPath, legend_font_size({area.z, area.w})));
}

// A renderer of the line scene with the window 2 .. 4 of 0 .. 10 (the legend's range), and a
// view of it with the legend.
std::unique_ptr<Renderer> legend_renderer() {
  Material m;
  m.value_window = {0.2f, 0.4f};
  auto r = std::make_unique<Renderer>();
  r->set_scene(line_scene(0.3f, m));
  return r;
}
View legend_view(int width, int height) {
  View v = orthographic(width, height);
  v.legend = true;
  return v;
}

TEST(Legend, ItsBarRunsThroughTheColourMapFromTheBottomUp) {
  FC_REQUIRE_GL();
  const auto r = legend_renderer();
  View v = legend_view(640, 360);
  const Image img = r->render(v);
  const std::vector<LegendQuad> quads = legend_of(v, {"speed", 2.f, 4.f});
  const LegendQuad* bar = legend_bar(quads);
  ASSERT_NE(bar, nullptr);
  // In the bottom right corner, inside the image.
  EXPECT_GT(bar->rect.x, 320);
  EXPECT_LT(bar->rect.y, 180);
  EXPECT_GT(bar->rect.w - bar->rect.y, 40);
  const std::vector<glm::vec3> map = colormap_table("viridis");
  const int x = (bar->rect.x + bar->rect.z) / 2, rows = bar->rect.w - bar->rect.y;
  float last_luma = -1.f;
  for (int k = 0; k <= 8; ++k) {
    const int row = std::min(rows - 1, k * rows / 8);
    const int y = bar->rect.y + row;                      // from the bottom
    const glm::vec4 p = img.at(x, img.height - 1 - y);    // image rows from the top
    const glm::vec3 e = sampled(map, (float(row) + 0.5f) / float(rows));
    EXPECT_NEAR(p.r, e.r, 2e-3f) << "row " << row;
    EXPECT_NEAR(p.g, e.g, 2e-3f) << "row " << row;
    EXPECT_NEAR(p.b, e.b, 2e-3f) << "row " << row;
    const float luma = 0.2126f * p.r + 0.7152f * p.g + 0.0722f * p.b;
    EXPECT_GT(luma, last_luma) << "viridis brightens upwards, row " << row;
    last_luma = luma;
  }
  // The text: white where a glyph covers its pixel fully, and some of its pixels are.
  int white = 0;
  for (const LegendQuad& q : quads) {
    if (q.kind != LegendQuad::Kind::Glyph) continue;
    for (int gy = q.rect.y; gy < q.rect.w; ++gy)
      for (int gx = q.rect.x; gx < q.rect.z; ++gx) white += img.at(gx, img.height - 1 - gy).g > 0.95f;
  }
  EXPECT_GT(white, 30);
  // Off, nothing is drawn there.
  v.legend = false;
  EXPECT_LT(r->render(v).at(x, img.height - 1 - bar->rect.y).g, 0.1f);
}

TEST(Legend, TheTicksLabelTheWindowsRange) {
  const std::vector<std::string> labels = legend_labels({"speed", 2.f, 6.f});
  ASSERT_EQ(labels.size(), std::size_t(kLegendTicks));
  EXPECT_EQ(labels.front(), "2");
  EXPECT_EQ(labels[2], "4");
  EXPECT_EQ(labels.back(), "6");
  EXPECT_EQ(legend_labels({"x", -1.f, 1.f})[2], "0");  // not -5.96e-08
  EXPECT_EQ(legend_labels({"x", 0.f, 0.001234f})[4], "0.00123");
}

TEST(Legend, EachCornerKeepsItInsideTheArea) {
  const FontAtlas font = rasterize_font(kLegendFontPath, 12);
  for (RenderStyle::Corner c : {RenderStyle::Corner::BottomRight, RenderStyle::Corner::BottomLeft, RenderStyle::Corner::TopRight, RenderStyle::Corner::TopLeft}) {
    const glm::ivec4 area(100, 50, 400, 300);
    for (const LegendQuad& q : layout_legend({"velocity_magnitude", 0.f, 1.f}, area, c, font)) {
      EXPECT_GE(q.rect.x, area.x);
      EXPECT_GE(q.rect.y, area.y);
      EXPECT_LE(q.rect.z, area.x + area.z);
      EXPECT_LE(q.rect.w, area.y + area.w);
      EXPECT_LT(q.rect.x, q.rect.z);
      EXPECT_LT(q.rect.y, q.rect.w);
    }
  }
  EXPECT_THROW(rasterize_font("/no/such/font.ttf", 12), std::runtime_error);
}

// 2 x 2 tiles of a 90 x 96 image: the legend in the bottom right crosses both tile borders,
// and the stitched tiles are the whole image, pixel for pixel.
TEST(Legend, TilesDrawExactlyTheirPartOfTheWholeImagesLegend) {
  FC_REQUIRE_GL();
  const auto r = legend_renderer();
  const View whole = legend_view(90, 96);
  const Image reference = r->render(whole);
  const std::vector<LegendQuad> quads = legend_of(whole, {"speed", 2.f, 4.f});
  ASSERT_NE(legend_bar(quads), nullptr);
  ASSERT_LT(quads[0].rect.x, 45);  // the panel crosses the vertical border
  ASSERT_GT(quads[0].rect.w, 48);  // and the horizontal one
  int mismatched = 0;
  for (int ty = 0; ty < 2; ++ty)
    for (int tx = 0; tx < 2; ++tx) {
      View tile = whole;
      tile.width = 45, tile.height = 48;
      tile.full_size = {90, 96};
      tile.image_offset = {tx * 45, 96 - (ty + 1) * 48};
      const Image img = r->render(tile);
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 45; ++x) {
          const glm::vec4 d = glm::abs(img.at(x, y) - reference.at(tx * 45 + x, ty * 48 + y));
          mismatched += std::max(std::max(d.r, d.g), std::max(d.b, d.a)) > 1.f / 255.f;
        }
    }
  EXPECT_EQ(mismatched, 0);
}

// On a CAVE only the channels of the screen the display names draw the legend (both eyes, in
// its corner of the screen: on the screen's plane, so without parallax); on a wall every tile
// does, each in the wall's image.
TEST(Legend, OnlyTheChannelsOfTheLegendsScreenDrawIt) {
  const std::filesystem::path displays = test::data_file("..") / ".." / "config" / "displays";
  const Display cave = load_display((displays / "cave4.json").string());
  View style;
  style.legend = true;
  int drawn = 0, front = 0;
  for (std::size_t w = 0; w < cave.windows.size(); ++w)
    for (const EyeView& e : eye_views_of(cave, int(w))) {
      const int screen = cave.windows[w].channels[std::size_t(e.channel)].screen;
      const View v = eye_view(cave, cave.windows[w], e, cave.head, glm::mat4(1.f), Bounds{}, style);
      EXPECT_EQ(v.legend, cave.screens[std::size_t(screen)].name == "front");
      drawn += v.legend, front += cave.screens[std::size_t(screen)].name == "front";
    }
  EXPECT_EQ(drawn, 2);  // the front's two eyes
  EXPECT_EQ(front, 2);
  const Display wall = load_display((displays / "wall3x2.json").string());
  for (std::size_t w = 0; w < wall.windows.size(); ++w) {
    const View v = eye_view(wall, wall.windows[w], eye_views_of(wall, int(w))[0], wall.head, glm::mat4(1.f), Bounds{}, style);
    EXPECT_TRUE(v.legend);
    EXPECT_EQ(v.legend_area, glm::ivec4(0));  // the whole wall's corner
    EXPECT_GT(v.full_size.x, v.width);
  }
  style.legend = false;
  EXPECT_FALSE(eye_view(cave, cave.windows[0], eye_views_of(cave, 0)[0], cave.head, glm::mat4(1.f), Bounds{}, style).legend);
}

}  // namespace
}  // namespace fc
