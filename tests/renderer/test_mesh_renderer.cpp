#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/gl/program.h"
#include "renderer/mesh_renderer.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

// Two triangles covering [-0.5, 0.5]^2 at z = 0, facing +z, one ring with value 1.
Mesh square() {
  Mesh m;
  m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.ring_of_vertex.assign(4, 0);
  m.indices = {0, 1, 2, 0, 2, 3};
  m.ring_line = {0};
  m.ring_center = {{0, 0, 0}};
  m.ring_normal = {{0, 1, 0}};
  m.ring_binormal = {{1, 0, 0}};
  m.ring_t = {0};
  m.ring_value = {1};
  m.ring_radius = {1};
  m.ring_opacity = {1};
  m.ring_ao = {1};
  return m;
}

View orthographic(int w, int h) {
  View v;
  v.width = w;
  v.height = h;
  v.eye = {0, 0, 5};
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = glm::ortho(-1.f, 1.f, -1.f, 1.f, 0.1f, 10.f);
  return v;
}

TEST(HeadlessGl, ContextIsOpenGl45Core) {
  FC_REQUIRE_GL();
  const GlInfo& info = test::headless_gl()->info();
  EXPECT_NE(info.version.find("4.5"), std::string::npos) << info.version;
  EXPECT_FALSE(info.renderer.empty());
}

TEST(MeshRenderer, EmptySceneIsExactlyTheBackground) {
  FC_REQUIRE_GL();
  MeshRenderer r{Mesh{}};
  View v = orthographic(37, 23);
  v.background = {0.25f, 0.5f, 0.125f, 1.f};
  const Image img = r.render(v);
  ASSERT_EQ(img.pixels.size(), 37u * 23u);
  for (const glm::vec4& p : img.pixels) ASSERT_EQ(p, v.background);
}

TEST(MeshRenderer, SquareCoversExactlyItsPixels) {
  FC_REQUIRE_GL();
  MeshRenderer r(square());
  View v = orthographic(64, 64);
  v.colormap = "grey";
  const Image img = r.render(v);
  // [-0.5, 0.5] of [-1, 1] is pixels 16..47 on both axes; pixel centres decide coverage.
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool inside = x >= 16 && x < 48 && y >= 16 && y < 48;
      const glm::vec4 p = img.at(x, y);
      if (inside) {
        ASSERT_NE(p, v.background) << x << "," << y;
        // Facing the headlight, lit by it: brighter than the ambient term alone.
        ASSERT_GT(p.r, 0.3f) << x << "," << y;
        ASSERT_NEAR(p.r, img.at(32, 32).r, 0.05f) << "shading is not smooth at " << x << "," << y;
      } else {
        ASSERT_EQ(p, v.background) << x << "," << y;
      }
    }
}

TEST(MeshRenderer, ColourFollowsTheTransferFunction) {
  FC_REQUIRE_GL();
  Mesh m = square();
  m.ring_value = {0};
  MeshRenderer dark(m);
  View v = orthographic(16, 16);
  v.colormap = "grey";
  const float low = dark.render(v).at(8, 8).r;
  MeshRenderer bright(square());
  const float high = bright.render(v).at(8, 8).r;
  EXPECT_LT(low, 0.1f);  // grey(0) is black: only specular is left
  EXPECT_GT(high, 0.5f);
}

TEST(Shaders, CompileErrorsNameTheFileAndLine) {
  FC_REQUIRE_GL();
  try {
    link_program(std::vector<ShaderSource>{{"bad.frag", "#version 450 core\nout vec4 c;\nvoid main() { c = undefined_thing; }\n"}});
    FAIL() << "a broken shader compiled";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.frag:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(embedded_shader("nope.frag"), std::invalid_argument);
}

TEST(ShaderLog, DriverFormatsMapToFileAndLine) {
  EXPECT_EQ(locate_shader_errors("a.frag", "0:12(3): error: `x' undeclared\n"), "a.frag:12: error: `x' undeclared\n");
  EXPECT_EQ(locate_shader_errors("a.frag", "0(7) : error C1008: undefined variable \"x\"\n"), "a.frag:7: error C1008: undefined variable \"x\"\n");
}

TEST(Images, ExrRoundTripIsExactForHalfValues) {
  Image img;
  img.width = 5;
  img.height = 3;
  for (int i = 0; i < 15; ++i) img.pixels.push_back({0.5f * float(i), 0.125f, -2.f, 1.f / 1024.f});  // all exact in half
  const auto path = test::scratch_dir() / "round.exr";
  write_exr(path, img);
  const Image back = read_exr(path);
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(Images, PngRoundTripWithinOneStep) {
  Image img;
  img.width = 4;
  img.height = 2;
  for (int i = 0; i < 8; ++i) img.pixels.push_back({float(i) / 7.f, 0.5f, 0.01f, 1.f});
  const auto path = test::scratch_dir() / "round.png";
  write_png(path, img);
  const Image back = read_png(path);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(back.pixels[i].r, img.pixels[i].r, 0.01f) << i;
    EXPECT_NEAR(back.pixels[i].a, 1.f, 1e-6f);
  }
}

}  // namespace
}  // namespace fc

#include "gpu/attributes/curve_attributes.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"

namespace fc {
namespace {

// A straight tube along x from -half to +half with glyph g, extruded for real.
Mesh straight_tube(float half, const Glyph& g, float radius) {
  const Backend backend = Backend::cpu(1);
  LineSet line;
  const glm::vec3 pts[] = {{-half, 0, 0}, {-0.5f * half, 0, 0}, {0, 0, 0}, {0.5f * half, 0, 0}, {half, 0, 0}};
  append_line(line, pts, 5);
  compute_curve_attributes(line, backend);
  ExtrudeParams p;
  p.glyphs = {{{0.f, g}}, MorphMode::Continuous, 0.f};
  p.glyph_attribute = "t";
  p.radius = radius;
  return extrude_lines(line, p, backend);
}

// A straight circular tube of radius 0.2 along x, seen side-on (orthographic, looking down -z)
// over a transparent black background: each pixel's alpha is Beer's law over the chord.
TEST(VolumetricOpacity, SideOnTubeFollowsBeersLaw) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  MeshRenderer r(straight_tube(2.f, make_circle(128), 0.2f));
  r.set_distance_table(build_distance_table(make_circle(128), 256, backend));
  const int size = 129;  // odd: the middle row's centre is on the axis
  View v = orthographic(size, size);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  v.sigma = 2.f;
  const Image img = r.render(v);
  const float R = 0.2f;
  float previous = 2.f;
  for (int row = size / 2; row >= 0; --row) {
    const float y = 1.f - 2.f * (float(row) + 0.5f) / float(size);
    const float a = img.at(size / 2, row).a;
    if (y >= R) {
      EXPECT_EQ(a, 0.f) << "outside the tube at y = " << y;
      continue;
    }
    const float expect = 1.f - std::exp(-v.sigma * 2.f * std::sqrt(R * R - y * y));
    if (y < 0.9f * R) {
      EXPECT_NEAR(a, expect, 0.01f) << "y = " << y;
    }
    EXPECT_LE(a, previous + 1e-4f) << "alpha must fall towards the silhouette, y = " << y;
    previous = a;
  }
  EXPECT_NEAR(img.at(size / 2, size / 2).a, 1.f - std::exp(-2.f * 2.f * R), 2e-3f);  // the centre: chord 2R
  // The transfer function's opacity multiplies it (focus + context).
  v.opacity_map = {0.5f, 0.5f};
  EXPECT_NEAR(r.render(v).at(size / 2, size / 2).a, 0.5f * (1.f - std::exp(-2.f * 2.f * R)), 2e-3f);
}

TEST(VolumetricOpacity, ObliqueViewDividesBySine) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  MeshRenderer r(straight_tube(3.f, make_circle(64), 0.2f));
  r.set_distance_table(build_distance_table(make_circle(64), 256, backend));
  // Looking at 30 degrees to the tube: the chord through the axis is 2R / sin 30 = 4R.
  View v = orthographic(65, 65);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  v.sigma = 1.f;
  const glm::vec3 dir = glm::normalize(glm::vec3(std::cos(glm::radians(30.f)), 0.f, -std::sin(glm::radians(30.f))));
  v.eye = -5.f * dir;
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  const Image img = r.render(v);
  EXPECT_NEAR(img.at(32, 32).a, 1.f - std::exp(-1.f * 4.f * 0.2f), 5e-3f);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// Three parallel squares at z = 0.5 (front), 0 and -0.5, grey values 1, 0.2 and 0.6.
Mesh stacked_squares(bool reversed) {
  const float zs[3] = {0.5f, 0.f, -0.5f}, greys[3] = {1.f, 0.2f, 0.6f};
  Mesh m;
  for (int k = 0; k < 3; ++k) {
    const int layer = reversed ? 2 - k : k;
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (glm::vec2 c : {glm::vec2(-0.5f, -0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(0.5f, 0.5f), glm::vec2(-0.5f, 0.5f)}) {
      m.positions.push_back({c.x, c.y, zs[layer]});
      m.normals.push_back({0, 0, 1});
      m.ring_of_vertex.push_back(std::uint32_t(k));
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    m.ring_line.push_back(0);
    m.ring_center.push_back({0, 0, zs[layer]});
    m.ring_normal.push_back({0, 1, 0});
    m.ring_binormal.push_back({1, 0, 0});
    m.ring_t.push_back(0);
    m.ring_value.push_back(greys[layer]);
    m.ring_radius.push_back(1);
    m.ring_opacity.push_back(1);
    m.ring_ao.push_back(1);
  }
  return m;
}

Mesh single_square(int layer) {
  Mesh all = stacked_squares(false), m;
  m = all;
  m.indices.assign(all.indices.begin() + 6 * layer, all.indices.begin() + 6 * layer + 6);
  return m;
}

TEST(Mboit, LayerStackMatchesTheSortedCompositeAndIgnoresOrder) {
  FC_REQUIRE_GL();
  View v = orthographic(32, 32);
  v.colormap = "grey";
  v.background = {0, 0, 0, 0};
  // Each layer's shaded colour, alone and opaque.
  glm::vec3 c[3];
  for (int k = 0; k < 3; ++k) {
    MeshRenderer one(single_square(k));
    c[k] = glm::vec3(one.render(v).at(16, 16));
  }
  const float alpha = 0.5f;
  const glm::vec3 exact = alpha * c[0] + alpha * (1 - alpha) * c[1] + alpha * (1 - alpha) * (1 - alpha) * c[2];
  v.transparency = View::Transparency::Mboit;
  v.alpha = alpha;
  MeshRenderer forward(stacked_squares(false)), backward(stacked_squares(true));
  const glm::vec4 a = forward.render(v).at(16, 16), b = backward.render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], exact[i], 0.06f) << "channel " << i;
  EXPECT_NEAR(a.a, 1.f - std::pow(1.f - alpha, 3.f), 1e-4f);  // total coverage is exact
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-4f) << "draw order changed channel " << i;
  // Outside the squares: the background, exactly.
  EXPECT_EQ(forward.render(v).at(2, 2), v.background);
  // Depth peeling is exact whatever the order.
  v.transparency = View::Transparency::Exact;
  MeshRenderer peel_a(stacked_squares(false)), peel_b(stacked_squares(true));
  const glm::vec4 pa = peel_a.render(v).at(16, 16), pb = peel_b.render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pa[i], exact[i], 1e-4f) << "channel " << i;
    EXPECT_NEAR(pb[i], exact[i], 1e-4f) << "channel " << i;
  }
  EXPECT_NEAR(pa.a, 1.f - std::pow(1.f - alpha, 3.f), 1e-5f);
  // Blended "over" in draw order is exact only when drawn back to front.
  v.transparency = View::Transparency::Blended;
  MeshRenderer back_to_front(stacked_squares(true));
  const glm::vec4 over = back_to_front.render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(over[i], exact[i], 1e-4f) << "channel " << i;
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(Outlines, SilhouetteRingsTheSquareAndLeavesItsInterior) {
  FC_REQUIRE_GL();
  MeshRenderer r(square());
  View v = orthographic(64, 64);
  const Image plain = r.render(v);
  v.outlines = true;
  v.outline_color = {1.f, 0.f, 0.f, 1.f};
  const Image lined = r.render(v);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool inside = x >= 16 && x < 48 && y >= 16 && y < 48;
      const bool border = inside && (x == 16 || x == 47 || y == 16 || y == 47);
      if (border) {
        ASSERT_EQ(lined.at(x, y), v.outline_color) << "no silhouette at " << x << "," << y;
      } else {
        ASSERT_EQ(lined.at(x, y), plain.at(x, y)) << "outline where geometry has none, at " << x << "," << y;
      }
    }
}

TEST(Outlines, CylinderEdgesAndQuadCreases) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  MeshRenderer tube(straight_tube(2.f, make_circle(64), 0.3f));
  View v = orthographic(65, 65);
  v.outlines = true;
  v.outline_color = {1.f, 0.f, 0.f, 1.f};
  const Image img = tube.render(v);
  // Along the tube's middle column: outline at its top and bottom edges, none on the axis.
  int first = -1, last = -1;
  for (int row = 0; row < 65; ++row) {
    if (img.at(32, row) == v.outline_color) {
      if (first < 0) first = row;
      last = row;
    }
  }
  ASSERT_GE(first, 0) << "no silhouette on the cylinder";
  const float top = 1.f - 2.f * (float(first) + 0.5f) / 65.f, bottom = 1.f - 2.f * (float(last) + 0.5f) / 65.f;
  EXPECT_NEAR(top, 0.3f, 2.f / 65.f);
  EXPECT_NEAR(bottom, -0.3f, 2.f / 65.f);
  EXPECT_NE(img.at(32, 32), v.outline_color);
  // A square cross-section seen corner-on shows a crease along its front edge, where the two
  // visible faces' normals differ by 90 degrees: the quad glyph's corner (1, 1) lies along the
  // frame's normal + binormal, so that is where the camera looks from.
  MeshRenderer box(straight_tube(2.f, make_quad(4), 0.3f));
  LineSet axis;
  const glm::vec3 ends[] = {{-2, 0, 0}, {2, 0, 0}};
  append_line(axis, ends, 2);
  const LineFrames f = compute_frames(axis, FrameSource::RotationMinimizing, backend);
  const glm::vec3 diagonal = glm::normalize(f.normals[1] + f.binormals[1]);  // towards an edge
  v.eye = 5.f * diagonal;
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::cross(diagonal, glm::vec3(1, 0, 0)));  // the tube runs across the image
  const Image c = box.render(v);
  int crease = 0;
  for (int row = 28; row <= 36; ++row) crease += c.at(32, row) == v.outline_color;
  EXPECT_GT(crease, 0) << "no crease along the box's front edge";
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// On many overlapping volumetric tubes (a bundle of crossing lines) MBOIT stays close to the
// exact depth-peeled result (measured here: mean 0.0013, worst 0.051 per channel).
TEST(Mboit, CrossingTubesStayCloseToDepthPeeling) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  LineSet lines;
  for (int k = 0; k < 12; ++k) {
    const float a = 0.26f * float(k), z = -0.6f + 0.1f * float(k);
    const glm::vec3 pts[] = {{-std::cos(a), -std::sin(a), z}, {0, 0, z}, {std::cos(a), std::sin(a), z}};
    append_line(lines, pts, 3);
  }
  compute_curve_attributes(lines, backend);
  ExtrudeParams p;
  p.glyphs = {{{0.f, make_circle(24)}}, MorphMode::Continuous, 0.f};
  p.glyph_attribute = "t";
  p.radius = 0.12f;
  MeshRenderer r(extrude_lines(lines, p, backend));
  r.set_distance_table(build_distance_table(make_circle(24), 128, backend));
  View v = orthographic(48, 48);
  v.background = {0, 0, 0, 0};
  v.sigma = 6.f;
  v.transparency = View::Transparency::Exact;
  const Image exact = r.render(v);
  v.transparency = View::Transparency::Mboit;
  const Image moments = r.render(v);
  double sum = 0, worst = 0;
  int covered = 0;
  for (std::size_t i = 0; i < exact.pixels.size(); ++i) {
    if (exact.pixels[i].a <= 0.f) continue;
    ++covered;
    for (int c = 0; c < 4; ++c) {
      const double e = std::fabs(double(exact.pixels[i][c]) - double(moments.pixels[i][c]));
      sum += e / 4.0;
      worst = std::max(worst, e);
    }
  }
  ASSERT_GT(covered, 200);
  RecordProperty("mean_error", std::to_string(sum / covered));
  RecordProperty("worst_error", std::to_string(worst));
  EXPECT_LT(sum / covered, 0.005);
  EXPECT_LT(worst, 0.1);
}

}  // namespace
}  // namespace fc
