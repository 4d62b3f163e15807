// Illuminated lines in the renderer: strips of the width asked for (pixels, or world units
// scaled by depth), shading from the texture that matches the analytic Phong model, halos that
// cut lines behind next to the line in front, transparency, per-segment pulses, colour by
// depth, and tiles that stitch into the whole frustum with halos.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/colormap.h"
#include "core/illuminated_lines.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"

namespace fc {
namespace {
using namespace fc::test;

// A straight polyline from a to b in n segments, every value `value`, arc length from a.
void add_line(LineGeometry& g, glm::vec3 a, glm::vec3 b, int n, float value = 1.f) {
  for (int i = 0; i <= n; ++i) {
    const float f = float(i) / float(n);
    g.positions.push_back(a + (b - a) * f);
    g.color_value.push_back(value);
    g.opacity_value.push_back(value);
    g.arc_length.push_back(glm::length(b - a) * f);
  }
  g.offsets.push_back(std::uint32_t(g.positions.size()));
}

Material grey_lines(bool transparent_lines = false, float alpha = 1.f) {
  Material m = grey();
  m.transparent = transparent_lines;
  m.alpha = alpha;
  return m;
}

std::unique_ptr<Renderer> renderer_for_lines(std::vector<LineSurface> lines, Lighting lighting = {}) {
  Scene scene;
  scene.version = 1;
  scene.lines = std::move(lines);
  scene.lighting = std::move(lighting);
  auto r = std::make_unique<Renderer>();
  r->set_scene(std::make_shared<const Scene>(std::move(scene)));
  return r;
}

View black_orthographic(int size) {
  View v = orthographic(size, size);
  v.background = {0, 0, 0, 0};
  return v;
}

int covered_rows(const Image& img, int column) {
  int rows = 0;
  for (int y = 0; y < img.height; ++y) rows += img.at(column, y).a > 0.f;
  return rows;
}

// A line along x through y = 0 is a strip of exactly `width` pixel rows: in the 64-pixel
// orthographic view y = 0 is the border between rows 31 and 32.
TEST(IlluminatedLines, StripIsAsWideAsAskedInPixels) {
  FC_REQUIRE_GL();
  for (float width : {2.f, 4.f, 10.f}) {
    LineSurface s{{}, grey_lines(), {}};
    add_line(s.lines, {-0.8f, 0, 0}, {0.8f, 0, 0}, 8);
    s.style.width = width;
    const Image img = renderer_for_lines({s})->render(black_orthographic(64));
    for (int x = 8; x < 56; x += 7) {
      EXPECT_EQ(covered_rows(img, x), int(width)) << "width " << width << " column " << x;
      EXPECT_GT(img.at(x, 31).a, 0.f);
      EXPECT_GT(img.at(x, 32).a, 0.f);
    }
    // Square caps reach half the width past the end vertices: x = 0.8 is column 57.6.
    EXPECT_EQ(img.at(58 + int(width / 2.f) + 1, 31).a, 0.f);
  }
}

// World width: 0.25 units is 8 pixels in a 2-unit, 64-pixel orthographic view; in perspective a
// line twice as far is half as wide.
TEST(IlluminatedLines, WorldWidthScalesWithDepth) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(), {}};
  add_line(s.lines, {-0.8f, 0, 0}, {0.8f, 0, 0}, 4);
  s.style.width = 0.25f;
  s.style.world_width = true;
  EXPECT_EQ(covered_rows(renderer_for_lines({s})->render(black_orthographic(64)), 32), 8);

  View v = black_orthographic(128);
  v.eye = {0, 0, 5};
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = glm::perspective(glm::radians(40.f), 1.f, 0.1f, 50.f);
  auto rows_at = [&](float z) {
    LineSurface at{{}, grey_lines(), s.style};
    add_line(at.lines, {-0.3f, 0, z}, {0.3f, 0, z}, 4);
    return float(covered_rows(renderer_for_lines({at})->render(v), 64));
  };
  const float near = rows_at(0.f), far = rows_at(-5.f);  // eye distances 5 and 10
  // 0.25 units at distance 5 with a 40-degree field over 128 pixels: 8.8 pixels.
  EXPECT_NEAR(near, 0.25f / (2.f * 5.f * std::tan(glm::radians(20.f))) * 128.f, 1.f);
  EXPECT_NEAR(far, near / 2.f, 1.f);
}

// Shading from the texture against the analytic model (core/illuminated_lines.h): a white line
// along x lit by a point light above it, seen orthographically (V.T = 0); the headlight off.
// Each pixel's s = L.T follows from its x, and its value is ambient + (diffuse + specular)
// times the radiance over the squared distance, within the texture's resolution.
TEST(IlluminatedLines, TextureShadingMatchesAnalyticPhong) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(), {}};
  add_line(s.lines, {-1.f, 0, 0}, {1.f, 0, 0}, 16);
  s.style.width = 4.f;
  s.style.shading.diffuse_exponent = 4.f;
  s.style.shading.shininess = 8.f;
  Lighting lighting;
  lighting.headlight = false;
  const glm::vec3 light(0.3f, 0.f, 0.6f);
  lighting.lights.push_back(PointLight{light, glm::vec3(1.f), 1.f});
  const Image img = renderer_for_lines({s}, lighting)->render(black_orthographic(128));
  const LineShading& k = s.style.shading;
  float worst = 0.f;
  for (int x = 4; x < 124; x += 5) {
    const glm::vec3 p((float(x) + 0.5f) / 64.f - 1.f, 0.f, 0.f);
    const glm::vec3 to_light = light - p;
    const float d2 = glm::dot(to_light, to_light);
    const glm::vec2 model = line_shading(k, to_light.x / std::sqrt(d2), 0.f);
    const float expected = k.ambient + (model.x - k.ambient + model.y) / d2;
    const float got = img.at(x, 63).r;
    worst = std::max(worst, std::abs(got - expected) / expected);
  }
  EXPECT_LT(worst, 0.01f);
  // Headlight on, light along the view: s = t = 0, the brightest diffuse and the mirror peak.
  LineSurface lit = s;
  const Image head = renderer_for_lines({lit})->render(black_orthographic(128));
  EXPECT_NEAR(head.at(64, 63).r, k.ambient + k.diffuse + k.specular, 2e-3f);
}

// Halos: a front line along x (z = 0.5) over a back line along y (z = -0.5). Next to the front
// line, on the back line, invisible halos show the background and opaque ones too (their
// colour is the background's); coloured ones their colour; without halos the back line shows.
// A crossing line at the front line's own depth is not cut (the halo sits behind its line).
TEST(IlluminatedLines, HalosCutLinesBehindNextToTheLineInFront) {
  FC_REQUIRE_GL();
  const View v = black_orthographic(64);
  auto render = [&](HaloMode mode, float back_z) {
    LineSurface front{{}, grey_lines(), {}}, back{{}, grey_lines(), {}};
    add_line(front.lines, {-0.9f, 0, 0.5f}, {0.9f, 0, 0.5f}, 6);
    add_line(back.lines, {0, -0.9f, back_z}, {0, 0.9f, back_z}, 6);
    for (LineSurface* l : {&front, &back}) {
      l->style.width = 4.f;
      l->style.halo = mode;
      l->style.halo_ratio = 4.f;  // 16 pixels: 6 beyond each side of the line
      l->style.halo_color = {1.f, 0.f, 0.f};
    }
    return renderer_for_lines({front, back})->render(v);
  };
  // Column 31 and 32 hold the back line; rows 30..33 the front line; row 27 is in the halo.
  const Image none = render(HaloMode::None, -0.5f);
  ASSERT_GT(none.at(31, 27).a, 0.f);
  ASSERT_GT(none.at(31, 31).a, 0.f);
  const Image invisible = render(HaloMode::Invisible, -0.5f);
  EXPECT_EQ(invisible.at(31, 27), v.background);
  EXPECT_EQ(invisible.at(31, 36), v.background);
  EXPECT_EQ(invisible.at(31, 10), none.at(31, 10));  // far from the front line: untouched
  EXPECT_EQ(invisible.at(31, 31), none.at(31, 31));  // the front line itself
  EXPECT_EQ(invisible.at(10, 27), v.background);     // halos alone show nothing
  const Image opaque = render(HaloMode::Opaque, -0.5f);
  EXPECT_EQ(opaque.at(31, 27), v.background);
  const Image colored = render(HaloMode::Colored, -0.5f);
  EXPECT_EQ(colored.at(31, 27), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(colored.at(10, 27), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(colored.at(10, 31), none.at(10, 31));
  const Image touching = render(HaloMode::Invisible, 0.5f);
  EXPECT_GT(touching.at(31, 27).a, 0.f);
}

// Transparent lines through MBOIT, depth peeling and blending: one line covers alpha, two
// crossing ones 1 - (1 - alpha)^2 where they cross.
TEST(IlluminatedLines, TransparentLinesComposite) {
  FC_REQUIRE_GL();
  LineSurface a{{}, grey_lines(true, 0.5f), {}}, b = a;
  add_line(a.lines, {-0.9f, 0, 0.2f}, {0.9f, 0, 0.2f}, 6);
  add_line(b.lines, {0, -0.9f, -0.2f}, {0, 0.9f, -0.2f}, 6);
  a.style.width = b.style.width = 6.f;
  const auto r = renderer_for_lines({a, b});
  for (View::Transparency mode : {View::Transparency::Mboit, View::Transparency::Exact, View::Transparency::Blended}) {
    View v = black_orthographic(64);
    v.transparency = mode;
    const Image img = r->render(v);
    EXPECT_NEAR(img.at(10, 31).a, 0.5f, 2e-3f) << int(mode);
    EXPECT_NEAR(img.at(31, 10).a, 0.5f, 2e-3f) << int(mode);
    EXPECT_NEAR(img.at(31, 31).a, 0.75f, 2e-3f) << int(mode);
    EXPECT_EQ(img.at(10, 10), v.background);
  }
}

// Mitred joints: a transparent polyline bent by 90 and 45 degrees covers every pixel of its
// strip once (no pixel blends twice where segments meet) and leaves no gap at the bends.
TEST(IlluminatedLines, JointsNeitherOverlapNorGap) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(true, 0.5f), {}};
  const std::vector<glm::vec3> pts = {{-0.7f, -0.5f, 0}, {-0.2f, 0.f, 0}, {0.3f, -0.5f, 0}, {0.8f, -0.5f, 0}};
  for (glm::vec3 p : pts) {
    s.lines.positions.push_back(p);
    s.lines.color_value.push_back(1.f);
    s.lines.opacity_value.push_back(1.f);
    s.lines.arc_length.push_back(0.f);
  }
  s.lines.offsets = {0, 4};
  s.style.width = 8.f;
  View v = black_orthographic(64);
  v.transparency = View::Transparency::Blended;
  const Image img = renderer_for_lines({s})->render(v);
  int covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float a = img.at(x, y).a;
      covered += a > 0.f;
      if (a > 0.f) {
        ASSERT_NEAR(a, 0.5f, 1e-3f) << x << "," << y;
      }
    }
  // The apex (x = -0.2, y = 0: column 25.6, row 32) and the inside of both bends are covered.
  EXPECT_NEAR(img.at(25, 33).a, 0.5f, 1e-3f);
  EXPECT_NEAR(img.at(25, 29).a, 0.5f, 1e-3f);  // 3 pixels above the apex, inside the miter
  EXPECT_NEAR(img.at(41, 46).a, 0.5f, 1e-3f);  // the 45-degree bend at x = 0.3, y = -0.5
  // About the strip's area: mitred, it is the centreline's length in pixels (plus the two
  // caps of half the width) times the width.
  const float length = 32.f * (2.f * std::sqrt(0.5f) + 0.5f) + 8.f;
  EXPECT_NEAR(float(covered), length * 8.f, 0.08f * length * 8.f);
}

// Pulses per segment (illuminated-lines paper §7): each segment takes the value at its middle.
// A dash of length 0.5 and spacing 0.5 on segments of 0.3: the segment [0.3, 0.6] (middle
// 0.45, in the dash) is hidden as a whole, so arc 0.55 is hidden, while per fragment it shows.
TEST(IlluminatedLines, PulsesPerSegmentTakeTheSegmentsMiddle) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(), {}};
  add_line(s.lines, {-0.9f, 0, 0}, {0.9f, 0, 0}, 6);  // arc 0 at x = -0.9, segments of 0.3
  s.style.width = 4.f;
  const auto r = renderer_for_lines({s});
  View v = black_orthographic(64);
  v.pulse_enabled = true;
  v.pulse = {PulseMode::Dash, 0.5f, 0.5f};
  auto column = [](float arc) { return int((arc - 0.9f + 1.f) * 32.f); };
  const Image smooth = r->render(v);
  EXPECT_EQ(smooth.at(column(0.25f), 31).a, 0.f);
  EXPECT_GT(smooth.at(column(0.55f), 31).a, 0.f);
  v.pulse_per_segment = true;
  const Image segments = r->render(v);
  EXPECT_EQ(segments.at(column(0.52f), 31).a, 0.f);
  EXPECT_GT(smooth.at(column(0.52f), 31).a, 0.f);
  EXPECT_EQ(segments.at(column(0.35f), 31).a, 0.f);
  EXPECT_GT(segments.at(column(0.65f), 31).a, 0.f);  // [0.6, 0.9], middle 0.75: spacing
  v.phase = 0.5f;  // the pattern moves by half a period: [0.6, 0.9] now in the dash
  EXPECT_EQ(r->render(v).at(column(0.65f), 31).a, 0.f);
}

// Colour by depth: the grey transfer function over the eye distance, near dark, far bright.
TEST(IlluminatedLines, ColourByDepthRunsNearToFar) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(), {}};
  add_line(s.lines, {-0.9f, 0.5f, 0.8f}, {0.9f, 0.5f, 0.8f}, 4);
  add_line(s.lines, {-0.9f, -0.5f, -0.8f}, {0.9f, -0.5f, -0.8f}, 4);
  s.style.width = 4.f;
  const auto r = renderer_for_lines({s});
  View v = black_orthographic(64);
  const float plain = r->render(v).at(32, 15).r;
  v.color_by_depth = true;
  const Image img = r->render(v);
  // Eye distances 4.2 and 5.8 over the scene's 5 -+ 1.30 (its bounding radius).
  const float radius = std::sqrt(0.9f * 0.9f + 0.5f * 0.5f + 0.8f * 0.8f);
  const std::vector<glm::vec3> grey_map = colormap_table("grey");
  auto expected = [&](float distance) {  // the grey map at that share; the headlight at s = t = 0
    const float x = (distance - (5.f - radius)) / (2.f * radius) * float(grey_map.size() - 1);
    const std::size_t k = std::size_t(x);
    const float base = grey_map[k].r + (grey_map[k + 1].r - grey_map[k].r) * (x - float(k));
    const LineShading shading;
    return (shading.ambient + shading.diffuse) * base + shading.specular;
  };
  EXPECT_NEAR(img.at(32, 15).r, expected(4.2f), 0.01f);
  EXPECT_NEAR(img.at(32, 47).r, expected(5.8f), 0.01f);
  EXPECT_LT(img.at(32, 47).r, plain);
  // Tubes and surfaces too: a square at the middle of its own depth range reads the middle of
  // the transfer function, as a square of value 0.5 does without it.
  Mesh half = square();
  half.ring_value = {0.5f};
  View flat = black_orthographic(16);
  const glm::vec4 by_value = renderer_for(half, grey())->render(flat).at(8, 8);
  flat.color_by_depth = true;
  const glm::vec4 by_depth = renderer_for(square(), grey())->render(flat).at(8, 8);
  EXPECT_NEAR(by_depth.r, by_value.r, 2e-3f);
}

// A wall of 2 x 2 tiles with their guard band shows what the whole frustum shows, halos and
// transparent lines included.
TEST(IlluminatedLines, TilesWithHalosStitchIntoTheWholeFrustum) {
  FC_REQUIRE_GL();
  LineSurface opaque{{}, grey_lines(), {}}, clear{{}, grey_lines(true, 0.4f), {}};
  for (int k = 0; k < 8; ++k) {
    const float a = 0.4f * float(k), z = -0.5f + 0.12f * float(k);
    add_line(k % 2 ? clear.lines : opaque.lines, {-std::cos(a), -std::sin(a), z}, {std::cos(a), std::sin(a), -z}, 7, float(k) / 7.f);
  }
  opaque.style.halo = HaloMode::Invisible;
  clear.style.halo = HaloMode::Colored;
  clear.style.halo_color = {0.2f, 0.3f, 0.9f};
  opaque.style.width = clear.style.width = 5.f;
  const auto r = renderer_for_lines({opaque, clear});
  View whole = black_orthographic(96);
  whole.projection = glm::perspective(glm::radians(50.f), 1.f, 0.5f, 20.f);
  whole.eye = {0.4f, -0.3f, 3.f};
  whole.view = glm::lookAt(whole.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  const Image reference = r->render(whole);
  float worst = 0.f;
  for (int ty = 0; ty < 2; ++ty)
    for (int tx = 0; tx < 2; ++tx) {
      View tile = whole;
      tile.width = tile.height = 48;
      tile.guard_band = 8;
      tile.full_size = {96, 96};
      tile.image_offset = {tx * 48, 96 - (ty + 1) * 48};
      const Image img = r->render(tile);
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          const glm::vec4 d = glm::abs(img.at(x, y) - reference.at(tx * 48 + x, ty * 48 + y));
          worst = std::max({worst, d.r, d.g, d.b, d.a});
        }
    }
  EXPECT_LT(worst, 1e-4f);
  int drawn = 0;
  for (const glm::vec4& p : reference.pixels) drawn += p.a > 0.f;
  EXPECT_GT(drawn, 500);
}

// The wand's ray: an opaque line in its colour from the wand along where it points, over an
// empty scene too.
TEST(IlluminatedLines, WandRayIsDrawnWhereItPoints) {
  FC_REQUIRE_GL();
  const auto r = renderer_for_lines({});
  View v = black_orthographic(64);
  v.wand_ray = true;
  v.wand_origin = {-0.5f, 0.f, 0.f};
  v.wand_direction = {1.f, 0.f, 0.f};
  v.wand_length = 1.f;
  v.wand_color = {1.f, 1.f, 1.f};
  const Image img = r->render(v);
  EXPECT_GT(img.at(32, 31).r, 0.5f);  // on the ray
  EXPECT_GT(img.at(45, 32).r, 0.5f);
  EXPECT_EQ(img.at(55, 31), v.background);  // past its end (x = 0.5 is column 48)
  EXPECT_EQ(img.at(32, 20), v.background);  // beside it
}

TEST(IlluminatedLines, BadLinesAreRejectedWithTheReason) {
  FC_REQUIRE_GL();
  LineSurface s{{}, grey_lines(), {}};
  add_line(s.lines, {-1, 0, 0}, {1, 0, 0}, 2);
  s.lines.color_value.pop_back();
  Scene scene;
  scene.version = 1;
  scene.lines = {s};
  Renderer r;
  try {
    r.set_scene(std::make_shared<const Scene>(scene));
    FAIL() << "accepted a line set with a missing colour value";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scene lines 0: lines: color_value has 2 values for 3 vertices"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
