#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/frames.h"
#include "gpu/implicit/implicit_flow.h"
#include "master/fields/analytic_fields.h"
#include "master/io/image_file.h"
#include "renderer/gl/program.h"
#include "renderer/renderer.h"
#include "tests/renderer/gl_test_context.h"
#include "tests/renderer/render_fixtures.h"
#include "tests/test_paths.h"

namespace fc {
namespace {
using namespace fc::test;

TEST(HeadlessGl, ContextIsOpenGl45Core) {
  FC_REQUIRE_GL();
  const GlInfo& info = test::headless_gl()->info();
  EXPECT_NE(info.version.find("4.5"), std::string::npos) << info.version;
  EXPECT_FALSE(info.renderer.empty());
}

TEST(Renderer, EmptySceneIsExactlyTheBackground) {
  FC_REQUIRE_GL();
  const auto r = renderer_for(Mesh{});
  View v = orthographic(37, 23);
  v.background = {0.25f, 0.5f, 0.125f, 1.f};
  const Image img = r->render(v);
  ASSERT_EQ(img.pixels.size(), 37u * 23u);
  for (const glm::vec4& p : img.pixels) ASSERT_EQ(p, v.background);
}

TEST(Renderer, SquareCoversExactlyItsPixels) {
  FC_REQUIRE_GL();
  const auto r = renderer_for(square(), grey());
  View v = orthographic(64, 64);
  const Image img = r->render(v);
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

TEST(Renderer, ColourFollowsTheTransferFunction) {
  FC_REQUIRE_GL();
  Mesh m = square();
  m.ring_value = {0};
  View v = orthographic(16, 16);
  const float low = renderer_for(m, grey())->render(v).at(8, 8).r;
  const float high = renderer_for(square(), grey())->render(v).at(8, 8).r;
  EXPECT_LT(low, 0.1f);  // grey(0) is black: only specular is left
  EXPECT_GT(high, 0.5f);
  // A colour attribute of its own (ring_color) decides the colour, not the glyph value.
  Mesh own = square();
  own.ring_color = {0.f};
  EXPECT_NEAR(renderer_for(own, grey())->render(v).at(8, 8).r, low, 1e-6f);
  // A constant colour replaces the transfer function.
  Material orange;
  orange.color = glm::vec3(1.f, 0.5f, 0.f);
  const glm::vec4 c = renderer_for(m, orange)->render(v).at(8, 8);
  EXPECT_GT(c.r, 0.5f);
  EXPECT_NEAR(c.b, low, 1e-3f);  // blue 0: only the (white) specular that black has too
  EXPECT_NEAR((c.g - low) / (c.r - low), 0.5f, 0.01f);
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


// A straight circular tube of radius 0.2 along x, seen side-on (orthographic, looking down -z)
// over a transparent black background: each pixel's alpha is Beer's law over the chord.
TEST(VolumetricOpacity, SideOnTubeFollowsBeersLaw) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  const float sigma = 2.f;
  const auto r = renderer_for(straight_tube(2.f, make_circle(128), 0.2f), transparent(1.f, sigma),
                              build_distance_table(make_circle(128), 256, backend));
  const int size = 129;  // odd: the middle row's centre is on the axis
  View v = orthographic(size, size);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  const Image img = r->render(v);
  const float R = 0.2f;
  float previous = 2.f;
  for (int row = size / 2; row >= 0; --row) {
    const float y = 1.f - 2.f * (float(row) + 0.5f) / float(size);
    const float a = img.at(size / 2, row).a;
    if (y >= R) {
      EXPECT_EQ(a, 0.f) << "outside the tube at y = " << y;
      continue;
    }
    const float expect = 1.f - std::exp(-sigma * 2.f * std::sqrt(R * R - y * y));
    if (y < 0.9f * R) {
      EXPECT_NEAR(a, expect, 0.01f) << "y = " << y;
    }
    EXPECT_LE(a, previous + 1e-4f) << "alpha must fall towards the silhouette, y = " << y;
    previous = a;
  }
  EXPECT_NEAR(img.at(size / 2, size / 2).a, 1.f - std::exp(-2.f * 2.f * R), 2e-3f);  // the centre: chord 2R
  // The transfer function's opacity multiplies it (focus + context).
  Material half = transparent(1.f, sigma);
  half.opacity_map = {0.5f, 0.5f};
  const auto focus = renderer_for(straight_tube(2.f, make_circle(128), 0.2f), half, build_distance_table(make_circle(128), 256, backend));
  EXPECT_NEAR(focus->render(v).at(size / 2, size / 2).a, 0.5f * (1.f - std::exp(-2.f * 2.f * R)), 2e-3f);
}

TEST(VolumetricOpacity, ObliqueViewDividesBySine) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  const auto r = renderer_for(straight_tube(3.f, make_circle(64), 0.2f), transparent(1.f, 1.f),
                              build_distance_table(make_circle(64), 256, backend));
  // Looking at 30 degrees to the tube: the chord through the axis is 2R / sin 30 = 4R.
  View v = orthographic(65, 65);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  const glm::vec3 dir = glm::normalize(glm::vec3(std::cos(glm::radians(30.f)), 0.f, -std::sin(glm::radians(30.f))));
  v.eye = -5.f * dir;
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  const Image img = r->render(v);
  EXPECT_NEAR(img.at(32, 32).a, 1.f - std::exp(-1.f * 4.f * 0.2f), 5e-3f);
}

// Close up in perspective, each pixel's ray meets the tube at its own angle, and a segment
// (a unit long) spans very different distances from the eye: every pixel's alpha is still Beer's
// law over that ray's own chord through the cylinder (mesh.vert projects position - eye into
// the frame per vertex, which interpolates to each fragment's ray; a normalized ray would not).
TEST(VolumetricOpacity, PerspectiveRaysTakeTheirOwnChords) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  const float sigma = 2.f, R = 0.2f;
  const auto r = renderer_for(straight_tube(2.f, make_circle(128), R), transparent(1.f, sigma),
                              build_distance_table(make_circle(128), 256, backend));
  const int size = 129;
  View v = orthographic(size, size);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  v.eye = {0.f, 0.f, 1.2f};
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = glm::perspective(glm::radians(90.f), 1.f, 0.1f, 10.f);
  const Image img = r->render(v);
  int checked = 0;
  for (int row = 0; row < size; row += 4)
    for (int col = 0; col < size; col += 4) {
      const glm::vec3 ray = glm::normalize(glm::vec3(2.f * (float(col) + 0.5f) / float(size) - 1.f, 1.f - 2.f * (float(row) + 0.5f) / float(size), -1.f));
      // (e + t ray) meets y^2 + z^2 = R^2: A t^2 + B t + C = 0, the chord is sqrt(B^2 - 4 A C) / A.
      const float A = ray.y * ray.y + ray.z * ray.z, B = 2.f * v.eye.z * ray.z, C = v.eye.z * v.eye.z - R * R;
      const float disc = B * B - 4.f * A * C;
      // The ray's closest approach to the axis within 0.9 R (the 128-gon is not quite the
      // circle at the silhouette), well inside the tube's ends.
      const float t_mid = -B / (2.f * A), closest_squared = C + R * R - B * B / (4.f * A);
      if (!(disc > 0.f) || std::abs(v.eye.x + t_mid * ray.x) > 1.6f || closest_squared > 0.81f * R * R) continue;
      const float expect = 1.f - std::exp(-sigma * std::sqrt(disc) / A);
      EXPECT_NEAR(img.at(col, row).a, expect, 0.01f) << "pixel " << col << ", " << row;
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

// Surfaces of constant and of volumetric opacity in one frame are drawn by two program variants
// (FC_VOLUMETRIC): whichever comes first, each keeps its own opacity in every transparency mode.
TEST(VolumetricOpacity, ConstantAndVolumetricSurfacesShareAFrame) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  const float sigma = 2.f, R = 0.2f, alpha = 0.5f;
  Mesh behind = square();  // y in [-0.5, 0.5], under the tube's middle
  for (glm::vec3& p : behind.positions) p.z = -0.5f;
  const Surface tube{straight_tube(2.f, make_circle(128), R), build_distance_table(make_circle(128), 256, backend), transparent(1.f, sigma)};
  const Surface plane{behind, {}, transparent(alpha)};
  const float tube_alpha = 1.f - std::exp(-sigma * 2.f * R);  // through the axis: the chord is 2R
  View v = orthographic(129, 129);  // pixel 64 is the middle
  v.background = {0, 0, 0, 0};
  for (bool tube_first : {true, false}) {
    Scene scene;
    scene.version = 1;
    scene.surfaces = tube_first ? std::vector<Surface>{tube, plane} : std::vector<Surface>{plane, tube};
    Renderer r;
    r.set_scene(std::make_shared<const Scene>(std::move(scene)));
    for (View::Transparency t : {View::Transparency::Blended, View::Transparency::Mboit, View::Transparency::Exact}) {
      v.transparency = t;
      const Image img = r.render(v);
      const std::string what = std::string(tube_first ? "tube first" : "plane first") + ", technique " + std::to_string(int(t));
      EXPECT_NEAR(img.at(64, 64).a, 1.f - (1.f - tube_alpha) * (1.f - alpha), 2e-3f) << what;  // both
      EXPECT_NEAR(img.at(64, 42).a, alpha, 1e-4f) << what;                                        // y = 0.34: the plane alone
      EXPECT_NEAR(img.at(100, 64).a, tube_alpha, 2e-3f) << what;                                 // x = 0.56: the tube alone
      EXPECT_EQ(img.at(64, 10).a, 0.f) << what;                                                  // y = 0.84: neither
    }
  }
}

TEST(Mboit, LayerStackMatchesTheSortedCompositeAndIgnoresOrder) {
  FC_REQUIRE_GL();
  View v = orthographic(32, 32);
  v.background = {0, 0, 0, 0};
  // Each layer's shaded colour, alone and opaque.
  glm::vec3 c[3];
  for (int k = 0; k < 3; ++k) c[k] = glm::vec3(renderer_for(single_square(k), grey())->render(v).at(16, 16));
  const float alpha = 0.5f;
  const glm::vec3 exact = alpha * c[0] + alpha * (1 - alpha) * c[1] + alpha * (1 - alpha) * (1 - alpha) * c[2];
  v.transparency = View::Transparency::Mboit;
  const auto forward = renderer_for(stacked_squares(false), transparent(alpha, 0.f, "grey"));
  const auto backward = renderer_for(stacked_squares(true), transparent(alpha, 0.f, "grey"));
  const glm::vec4 a = forward->render(v).at(16, 16), b = backward->render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], exact[i], 0.06f) << "channel " << i;
  EXPECT_NEAR(a.a, 1.f - std::pow(1.f - alpha, 3.f), 1e-4f);  // total coverage is exact
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-4f) << "draw order changed channel " << i;
  // Outside the squares: the background, exactly.
  EXPECT_EQ(forward->render(v).at(2, 2), v.background);
  // Depth peeling is exact whatever the order.
  v.transparency = View::Transparency::Exact;
  const glm::vec4 pa = forward->render(v).at(16, 16), pb = backward->render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pa[i], exact[i], 1e-4f) << "channel " << i;
    EXPECT_NEAR(pb[i], exact[i], 1e-4f) << "channel " << i;
  }
  EXPECT_NEAR(pa.a, 1.f - std::pow(1.f - alpha, 3.f), 1e-5f);
  // Blended "over" in draw order is exact only when drawn back to front.
  v.transparency = View::Transparency::Blended;
  const glm::vec4 over = backward->render(v).at(16, 16);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(over[i], exact[i], 1e-4f) << "channel " << i;
}


TEST(Outlines, SilhouetteRingsTheSquareAndLeavesItsInterior) {
  FC_REQUIRE_GL();
  const auto r = renderer_for(square());
  View v = orthographic(64, 64);
  const Image plain = r->render(v);
  v.outlines = true;
  v.outline_color = {1.f, 0.f, 0.f, 1.f};
  const Image lined = r->render(v);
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
  View v = orthographic(65, 65);
  v.outlines = true;
  v.outline_color = {1.f, 0.f, 0.f, 1.f};
  const Image img = renderer_for(straight_tube(2.f, make_circle(64), 0.3f))->render(v);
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
  const auto box = renderer_for(straight_tube(2.f, make_quad(4), 0.3f));
  LineSet axis;
  const glm::vec3 ends[] = {{-2, 0, 0}, {2, 0, 0}};
  append_line(axis, ends, 2);
  const LineFrames f = compute_frames(axis, FrameSource::RotationMinimizing, backend);
  const glm::vec3 diagonal = glm::normalize(f.normals[1] + f.binormals[1]);  // towards an edge
  v.eye = 5.f * diagonal;
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::cross(diagonal, glm::vec3(1, 0, 0)));  // the tube runs across the image
  const Image c = box->render(v);
  int crease = 0;
  for (int row = 28; row <= 36; ++row) crease += c.at(32, row) == v.outline_color;
  EXPECT_GT(crease, 0) << "no crease along the box's front edge";
}

// On many overlapping volumetric tubes (a bundle of crossing lines) MBOIT stays close to the
// exact depth-peeled result (measured here: mean 0.0008, worst 0.039 per channel).
TEST(Mboit, CrossingTubesStayCloseToDepthPeeling) {
  FC_REQUIRE_GL();
  const Backend backend = Backend::cpu(1);
  LineSet lines;
  for (int k = 0; k < 12; ++k) {
    const float a = 0.26f * float(k), z = -0.6f + 0.1f * float(k);
    const glm::vec3 pts[] = {{-std::cos(a), -std::sin(a), z}, {0, 0, z}, {std::cos(a), std::sin(a), z}};
    append_line(lines, pts, 3);
  }
  const auto r = renderer_for(tubes(std::move(lines), make_circle(24), 0.12f), transparent(1.f, 6.f),
                              build_distance_table(make_circle(24), 128, backend));
  View v = orthographic(48, 48);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Exact;
  const Image exact = r->render(v);
  v.transparency = View::Transparency::Mboit;
  const Image moments = r->render(v);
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

// A scene is uploaded once per version: the same version again is not re-uploaded, a new one
// is, and a scene that cannot be uploaded leaves the previous one drawn.
TEST(Renderer, UploadsOncePerSceneVersion) {
  FC_REQUIRE_GL();
  Renderer r;
  auto one = std::make_shared<const Scene>(single_surface_scene(square(), grey(), {}, 7));
  r.set_scene(one);
  r.set_scene(one);
  r.set_scene(std::make_shared<const Scene>(single_surface_scene(square(), grey(), {}, 7)));
  View v = orthographic(16, 16);
  for (int i = 0; i < 3; ++i) r.draw(v);
  EXPECT_EQ(r.uploads(), 1);
  EXPECT_EQ(r.scene_version(), 7u);
  Mesh dark = square();
  dark.ring_value = {0};
  r.set_scene(std::make_shared<const Scene>(single_surface_scene(dark, grey(), {}, 8)));
  EXPECT_EQ(r.uploads(), 2);
  const float low = r.render(v).at(8, 8).r;
  EXPECT_LT(low, 0.1f);
  // Volumetric opacity without a distance table: refused, naming the surface.
  try {
    r.set_scene(std::make_shared<const Scene>(single_surface_scene(square(), transparent(1.f, 5.f), {}, 9)));
    FAIL() << "accepted a volumetric surface without a table";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("surface 0"), std::string::npos) << e.what();
  }
  EXPECT_EQ(r.scene_version(), 8u);
  EXPECT_EQ(r.render(v).at(8, 8).r, low);
}

// A style edit gives the same geometry another look without uploading it again: the colour
// map, the opacity (opaque to transparent), the lights; a style that does not fit the scene
// (another number of surfaces, a volumetric material without a table) is refused and changes
// nothing.
TEST(Renderer, AStyleChangesTheLookWithoutUploadingGeometry) {
  FC_REQUIRE_GL();
  Renderer r;
  Material m = grey();
  auto scene = std::make_shared<const Scene>(single_surface_scene(square(), m, {}, 3));
  r.set_scene(scene);
  View v = orthographic(16, 16);
  v.background = {0.f, 0.f, 0.f, 1.f};
  const glm::vec4 grey_pixel = r.render(v).at(8, 8);
  SceneStyle y = style_of(*scene, v, 1);
  y.surfaces[0].color = glm::vec3(1.f, 0.f, 0.f);
  r.set_style(y);
  const glm::vec4 red = r.render(v).at(8, 8);
  EXPECT_GT(red.r, 0.2f);
  EXPECT_GT(red.r, 3.f * red.g);  // red, with a white specular highlight
  EXPECT_NE(red, grey_pixel);
  // Transparent at alpha 0.5 over black: half the opaque colour (MBOIT of one layer, within its error).
  y.version = 2;
  y.surfaces[0].transparent = true;
  y.surfaces[0].alpha = 0.5f;
  r.set_style(y);
  const glm::vec4 half = r.render(v).at(8, 8);
  EXPECT_NEAR(half.r, 0.5f * red.r, 0.02f);
  y.version = 3;
  y.surfaces.push_back(y.surfaces[0]);
  EXPECT_THROW(r.set_style(y), std::invalid_argument);
  y.surfaces.pop_back();
  y.surfaces[0].sigma = 5.f;  // volumetric, and the scene has no table for it
  EXPECT_THROW(r.set_style(y), std::invalid_argument);
  EXPECT_EQ(r.style_version(), 2u);
  EXPECT_EQ(r.render(v).at(8, 8), half);
  EXPECT_EQ(r.uploads(), 1);
  EXPECT_EQ(r.restyles(), 2);
  // A new scene version starts with its own materials until the next style.
  r.set_scene(std::make_shared<const Scene>(single_surface_scene(square(), m, {}, 4)));
  EXPECT_EQ(r.render(v).at(8, 8), grey_pixel);
  // Layers made transparent by a style composite exactly as a scene transparent from the start:
  // the moments' depth range follows the style's materials.
  auto stack = std::make_shared<const Scene>(single_surface_scene(stacked_squares(false), m, {}, 1));
  Renderer restyled, fresh;
  restyled.set_scene(stack);
  SceneStyle t = style_of(*stack, v, 1);
  t.surfaces[0] = transparent(0.5f);
  restyled.set_style(t);
  fresh.set_scene(std::make_shared<const Scene>(single_surface_scene(stacked_squares(false), transparent(0.5f), {}, 1)));
  EXPECT_EQ(restyled.render(v).pixels, fresh.render(v).pixels);
}

// An opaque square at z = 0 between two transparent ones (z = 0.5 in front, z = -0.5 behind):
// every technique shows the front layer over the opaque square and nothing of the one behind.
TEST(Renderer, OpaqueDepthOccludesTransparentFragments) {
  FC_REQUIRE_GL();
  View v = orthographic(32, 32);
  v.background = {0, 0, 0, 1};
  const Mesh front = single_square(0), behind = single_square(2), middle = single_square(1);
  const glm::vec3 c_front = glm::vec3(renderer_for(front, grey())->render(v).at(16, 16));
  const glm::vec3 c_middle = glm::vec3(renderer_for(middle, grey())->render(v).at(16, 16));
  const float alpha = 0.4f;
  const glm::vec3 expect = alpha * c_front + (1.f - alpha) * c_middle;
  Scene scene;
  scene.version = 1;
  scene.surfaces.push_back(Surface{behind, {}, transparent(alpha, 0.f, "grey")});
  scene.surfaces.push_back(Surface{middle, {}, grey()});
  scene.surfaces.push_back(Surface{front, {}, transparent(alpha, 0.f, "grey")});
  Renderer r;
  r.set_scene(std::make_shared<const Scene>(std::move(scene)));
  for (View::Transparency t : {View::Transparency::Blended, View::Transparency::Mboit, View::Transparency::Exact}) {
    v.transparency = t;
    const Image img = r.render(v);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(img.at(16, 16)[i], expect[i], 2e-3f) << "technique " << int(t) << " channel " << i;
    EXPECT_NEAR(img.at(16, 16).a, 1.f, 1e-5f);
    EXPECT_EQ(img.at(2, 2), v.background);
  }
}

// A point light above the square (headlight off): ambient alone without it; with it, the
// diffuse part falls off as cos(theta) / d^2 from the point under the light.
TEST(Renderer, PointLightsFollowTheInverseSquareLaw) {
  FC_REQUIRE_GL();
  View v = orthographic(64, 64);
  Material rough = grey();
  rough.roughness = 1.f;
  Scene scene = single_surface_scene(square(), rough);
  scene.lighting.headlight = false;
  const auto dark = std::make_unique<Renderer>();
  dark->set_scene(std::make_shared<const Scene>(scene));
  const float ambient = dark->render(v).at(32, 32).r;
  EXPECT_NEAR(ambient, 0.08f, 1e-4f);  // grey(1) = white times the ambient share
  scene.lighting.lights.push_back(PointLight{{0.f, 0.f, 1.f}, glm::vec3(1.f), 1.f});
  scene.version = 2;
  const auto lit = std::make_unique<Renderer>();
  lit->set_scene(std::make_shared<const Scene>(scene));
  const Image img = lit->render(v);
  // Pixel (32, 32) is centred at x = y = 1/64; pixel (44, 32) at x = 25/64.
  auto expected = [](float x, float y) {
    const float d2 = x * x + y * y + 1.f;
    return 1.f / std::sqrt(d2) / d2;  // cos(theta) / d^2
  };
  const float centre = img.at(32, 31).r - ambient, side = img.at(44, 31).r - ambient;
  EXPECT_GT(centre, 0.5f);
  EXPECT_NEAR(side / centre, expected(25.f / 64.f, 1.f / 64.f) / expected(1.f / 64.f, 1.f / 64.f), 0.03f);
}

// The lights are compiled into the programs (FC_HEADLIGHT, FC_POINT_LIGHTS), so a style that
// adds, moves or removes lights must give the next frame programs for the new lighting: one
// renderer, restyled, draws what a renderer made with each lighting draws, opaque and
// transparent (MBOIT and depth peeling).
TEST(Renderer, LightingEditedLiveDrawsAsIfMadeSo) {
  FC_REQUIRE_GL();
  Lighting dark;
  dark.headlight = false;
  std::vector<Lighting> lightings(4, dark);
  lightings[1].lights.push_back(PointLight{{0.f, 0.f, 1.f}, glm::vec3(1.f), 1.f});
  lightings[2] = lightings[1];
  lightings[2].lights.push_back(PointLight{{0.5f, 0.f, 0.5f}, glm::vec3(0.f, 0.f, 1.f), 0.5f});
  lightings[3].headlight = true;
  Material opaque = grey(), see_through = transparent(0.6f, 0.f, "grey");
  opaque.roughness = see_through.roughness = 1.f;
  const std::pair<Material, View::Transparency> cases[] = {
      {opaque, View::Transparency::Mboit}, {see_through, View::Transparency::Mboit}, {see_through, View::Transparency::Exact}};
  for (const auto& [material, mode] : cases) {
    View v = orthographic(64, 64);
    v.transparency = mode;
    Scene scene = single_surface_scene(square(), material);
    Renderer restyled;
    restyled.set_scene(std::make_shared<const Scene>(scene));
    for (std::size_t k = 0; k < 2 * lightings.size(); ++k) {  // each twice: on, and on again after the others
      const std::size_t which = k % lightings.size();
      SceneStyle style = style_of(scene, v, k + 1);
      style.lighting = lightings[which];
      restyled.set_style(style);
      Scene lit = scene;
      lit.lighting = lightings[which];
      Renderer fresh;
      fresh.set_scene(std::make_shared<const Scene>(lit));
      const Image want = fresh.render(v), got = restyled.render(v);
      const std::string where = "material " + std::string(material.transparent ? "transparent" : "opaque") + ", lighting " + std::to_string(which);
      for (int y : {20, 31, 44})
        for (int x : {20, 31, 44}) EXPECT_EQ(got.at(x, y), want.at(x, y)) << where << " at " << x << ", " << y;
      if (which == 0 && !material.transparent) {
        EXPECT_NEAR(got.at(31, 31).r, 0.08f, 1e-4f) << where;  // ambient alone
      }
      if (which == 2) {
        EXPECT_GT(got.at(44, 31).b, got.at(44, 31).r + 0.01f) << where;  // the blue light's side
      }
    }
  }
}

// Line AO darkens by view direction: the square seen from +z takes the +z hemisphere's value.
TEST(Renderer, LineAoDarkensTheHemispheresFacingTheViewer) {
  FC_REQUIRE_GL();
  View v = orthographic(16, 16);  // looking down -z from +z
  Mesh open = square();
  const float lit = renderer_for(open, grey())->render(v).at(8, 8).r;
  Mesh above = square(), below = square();
  above.ring_occlusion = {{0.f, 0.f, 0.f, 0.f, 0.5f, 0.f}};  // occluded from +z
  below.ring_occlusion = {{0.f, 0.f, 0.f, 0.f, 0.f, 0.5f}};  // from -z: behind the square
  EXPECT_NEAR(renderer_for(above, grey())->render(v).at(8, 8).r, 0.5f * lit, 1e-3f);
  EXPECT_NEAR(renderer_for(below, grey())->render(v).at(8, 8).r, lit, 1e-6f);
  Material half = grey();
  half.ao_strength = 0.5f;
  EXPECT_NEAR(renderer_for(above, half)->render(v).at(8, 8).r, 0.75f * lit, 1e-3f);
  // Density peeling: opacity over the occlusion, here 1 at 0 falling to 0 at 1.
  Material peel = transparent(0.6f, 0.f, "grey");
  peel.ao_strength = 0.f;
  peel.ao_opacity_map = {1.f, 0.f};
  v.transparency = View::Transparency::Blended;
  v.background = {0, 0, 0, 0};
  EXPECT_NEAR(renderer_for(above, peel)->render(v).at(8, 8).a, 0.6f * 0.5f, 1e-3f);  // occlusion 0.5 seen from +z
  EXPECT_NEAR(renderer_for(below, peel)->render(v).at(8, 8).a, 0.6f, 1e-3f);         // open from +z
}

// Pulses along the arc length of a tube along x from -2 to 2 (arc length 0 at x = -2), seen from
// +z over 4 world units in 64 columns: a dash pulse of length 0.5 and spacing 0.5 hides the
// tube in the dash zones; half a phase moves them by half a period; a width pulse thins it.
TEST(Renderer, PulsesFollowTheArcLengthAndThePhase) {
  FC_REQUIRE_GL();
  LineSet line;  // 81 vertices: a ring every 0.05, fine enough for a per-ring width pulse
  std::vector<glm::vec3> pts;
  for (int i = 0; i <= 80; ++i) pts.push_back({-2.f + 0.05f * float(i), 0.f, 0.f});
  append_line(line, pts.data(), pts.size());
  const Mesh tube = tubes(std::move(line), make_circle(32), 0.2f);
  ASSERT_EQ(tube.ring_arc_length.size(), tube.ring_count());
  View v = orthographic(64, 64);
  v.projection = glm::ortho(-2.f, 2.f, -2.f, 2.f, 0.1f, 10.f);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  v.pulse_enabled = true;
  v.pulse = {PulseMode::Dash, 0.5f, 0.5f};
  const auto r = renderer_for(tube, transparent(0.8f));
  auto alpha_at = [&](float x) {  // the tube's middle row, at world x
    const Image img = r->render(v);
    return img.at(int((x + 2.f) / 4.f * 64.f), 32).a;
  };
  EXPECT_EQ(alpha_at(-1.75f), 0.f);          // arc 0.25: in the dash
  EXPECT_NEAR(alpha_at(-1.25f), 0.8f, 1e-3f);  // arc 0.75: spacing, as it was
  v.phase = 0.5f;                            // the pattern moves by 0.5 along the line
  EXPECT_NEAR(alpha_at(-1.75f), 0.8f, 1e-3f);
  EXPECT_EQ(alpha_at(-1.25f), 0.f);
  // Width: a stair-down pulse thins the tube towards each zone's end.
  v.phase = 0.f;
  v.pulse = {PulseMode::StairDown, 1.f, 1.f};
  v.pulse_width = true;
  const Image img = renderer_for(tube, grey())->render(v);
  auto height_at = [&](float x) {
    int rows = 0;
    for (int y = 0; y < 64; ++y) rows += img.at(int((x + 2.f) / 4.f * 64.f), y).a > 0.f;
    return rows;
  };
  EXPECT_GT(height_at(-1.9f), height_at(-1.2f));  // arc 0.1 (factor 0.9) against arc 0.8 (0.2)
  EXPECT_NEAR(float(height_at(-0.5f)), 0.4f / 4.f * 64.f, 1.5f);  // arc 1.5: spacing, the full 0.4 diameter
}

// The depth cut-off removes what is nearer the camera plane than it: the front square goes, the
// one behind shows; opaque and transparent alike.
TEST(Renderer, DepthCutOffOpensAViewBehind) {
  FC_REQUIRE_GL();
  View v = orthographic(32, 32);  // eye at z = 5: the squares at z = 0.5 and 0 are 4.5 and 5 away
  const Mesh front = single_square(0), middle = single_square(1);
  Scene scene;
  scene.version = 1;
  scene.surfaces.push_back(Surface{front, {}, grey()});
  scene.surfaces.push_back(Surface{middle, {}, grey()});
  Renderer r;
  r.set_scene(std::make_shared<const Scene>(std::move(scene)));
  const glm::vec4 both = r.render(v).at(16, 16);
  const glm::vec4 back_only = renderer_for(middle, grey())->render(v).at(16, 16);
  EXPECT_NE(both, back_only);
  v.depth_cutoff = 4.75f;
  EXPECT_EQ(r.render(v).at(16, 16), back_only);
  v.depth_cutoff = 6.f;  // everything removed
  EXPECT_EQ(r.render(v).at(16, 16), v.background);
  // Transparent: the cut layer contributes nothing.
  const auto t = renderer_for(stacked_squares(false), transparent(0.5f, 0.f, "grey"));
  v.transparency = View::Transparency::Mboit;
  v.background = {0, 0, 0, 0};
  v.depth_cutoff = 0.f;
  const float all = t->render(v).at(16, 16).a;
  v.depth_cutoff = 4.75f;
  EXPECT_NEAR(all, 1.f - 0.125f, 1e-4f);
  EXPECT_NEAR(t->render(v).at(16, 16).a, 1.f - 0.25f, 1e-4f);  // two of the three layers left
}

// A transfer function on depth: the three layers at eye distances 4.5, 5 and 5.5 span the range
// [5 - r, 5 + r] of their bounds (r = 0.866); with opacities (0, 0, 1, 1) over it the front layer
// vanishes, the middle one keeps half and the back one all.
TEST(Renderer, DepthTransferFunctionScalesOpacityNearToFar) {
  FC_REQUIRE_GL();
  View v = orthographic(32, 32);
  v.background = {0, 0, 0, 0};
  v.transparency = View::Transparency::Blended;
  const auto r = renderer_for(stacked_squares(false), transparent(0.5f, 0.f, "grey"));
  EXPECT_NEAR(r->render(v).at(16, 16).a, 0.875f, 1e-4f);
  v.depth_opacity_enabled = true;
  v.depth_opacity = {0.f, 0.f, 1.f, 1.f};
  const float radius = 0.5f * std::sqrt(3.f), near = 5.f - radius, span = 2.f * radius;
  auto factor = [&](float d) {
    const float t = 3.f * (d - near) / span;
    const int k = std::min(int(t), 2);
    const float o[4] = {0.f, 0.f, 1.f, 1.f};
    return o[k] + (o[k + 1] - o[k]) * (t - float(k));
  };
  const float expect = 1.f - (1.f - 0.5f * factor(4.5f)) * (1.f - 0.5f * factor(5.f)) * (1.f - 0.5f * factor(5.5f));
  EXPECT_NEAR(r->render(v).at(16, 16).a, expect, 2e-3f);
}

// Depth capture: the distance from the eye, into the EXR's float Z channel and back.
TEST(Renderer, CapturesDistanceFromTheEyeIntoExr) {
  FC_REQUIRE_GL();
  View v;
  v.width = v.height = 33;
  v.eye = {0, 0, 4};
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = glm::perspective(glm::radians(30.f), 1.f, 0.5f, 20.f);
  const Image img = renderer_for(square())->render(v, true);
  ASSERT_EQ(img.depth.size(), img.pixels.size());
  EXPECT_NEAR(img.depth[16 * 33 + 16], 4.f, 1e-3f);
  EXPECT_TRUE(std::isinf(img.depth[0]));
  const auto path = test::scratch_dir() / "depth.exr";
  write_exr(path, img);
  const Image back = read_exr(path);
  EXPECT_EQ(back.depth, img.depth);
}

// A flow surface's square, each corner its own ring: the contour coordinate rises with y over
// [0, 1] across it, the advection time (the colour value) with x.
Mesh striped_square() {
  Mesh m = square();
  m.ring_of_vertex = {0, 1, 2, 3};
  m.ring_line.assign(4, 0);
  m.ring_center = m.positions;
  m.ring_normal.assign(4, {0, 1, 0});
  m.ring_binormal.assign(4, {1, 0, 0});
  m.ring_t = {0, 1, 1, 0};
  m.ring_value.assign(4, 1.f);
  m.ring_color = {0, 1, 1, 0};
  m.ring_radius.assign(4, 0.f);
  m.ring_opacity.assign(4, 1.f);
  m.ring_ao.assign(4, 1.f);
  m.ring_arc_length = {0, 0, 1, 1};
  return m;
}

// Dark runs along the image's middle column (or row), inside the square.
int dark_runs(const Image& img, bool column) {
  const int n = column ? img.height : img.width;
  float bright = 0.f;
  for (int i = 0; i < n; ++i) bright = std::max(bright, column ? img.at(img.width / 2, i).r : img.at(i, img.height / 2).r);
  int runs = 0;
  bool dark = false;
  for (int i = n / 4 + 1; i < 3 * n / 4 - 1; ++i) {  // the square's pixels, less its edges
    const float v = column ? img.at(img.width / 2, i).r : img.at(i, img.height / 2).r;
    const bool now = v < 0.6f * bright;
    runs += now && !dark;
    dark = now;
  }
  return runs;
}

// §6.2.1, Fig. 9: the streamline texture's coarser mip levels have half as many lines, so a
// surface seen smaller shows fewer, and all of them up close.
TEST(Renderer, StreamlineStripesHalveAsTheSurfaceShrinks) {
  FC_REQUIRE_GL();
  Material m = grey();
  m.stripes = 16;
  m.stripe_width = 0.3f;
  const auto r = renderer_for(striped_square(), m);
  const int near = dark_runs(r->render(orthographic(256, 256)), true);  // 8 pixels a stripe: the finest level
  EXPECT_EQ(near, 16);
  const int far = dark_runs(r->render(orthographic(32, 32)), true);  // 1 pixel a stripe: a level of 2 or 4
  EXPECT_GE(far, 1);
  EXPECT_LE(far, 4);
  Material plain = grey();
  EXPECT_EQ(dark_runs(renderer_for(striped_square(), plain)->render(orthographic(256, 256)), true), 0);
}

// §6.2.2: time lines across the advection time move downstream with the phase.
TEST(Renderer, TimeStripesMoveWithThePhase) {
  FC_REQUIRE_GL();
  Material m;
  m.color = glm::vec3(1.f);  // one colour: the time value only places the lines
  m.time_stripes = 4;
  m.stripe_width = 0.2f;
  const auto r = renderer_for(striped_square(), m);
  auto first_line = [&](float phase) {  // the middle row's first dark pixel inside the square
    View v = orthographic(256, 256);
    v.phase = phase;
    const Image img = r->render(v);
    EXPECT_EQ(dark_runs(img, false), 4);
    float bright = 0.f;
    for (int x = 64; x < 192; ++x) bright = std::max(bright, img.at(x, 128).r);
    for (int x = 66; x < 190; ++x)
      if (img.at(x, 128).r < 0.6f * bright) return x;
    return -1;
  };
  const int at0 = first_line(0.1f), later = first_line(0.35f);
  // A quarter of the phase moves the lines a quarter of their period: 128 / 4 / 4 = 8 pixels
  // along x, the way the time grows.
  EXPECT_NEAR(later - at0, 8, 1.5);
}

// The implicit flow volume of a uniform flow along +z with a checker on its inflow face z-,
// seen along the flow: every ray meets one (u, v), so the image is the texture, each cell as
// opaque as the paint's density over the box's depth makes it (§5).
TEST(Renderer, AVolumeSeenAlongAUniformFlowIsItsInflowTexture) {
  FC_REQUIRE_GL();
  const VectorField field = uniform_field({17, 17, 17}, {0.f, 0.f, 1.f});
  ImplicitParams p;
  p.surfaces = {TerminationSurface{SurfaceKind::Face, 4, 4}};
  Scene scene = single_surface_scene(Mesh{});
  scene.implicit = compute_implicit_flow(field, p, Backend::cpu(2));
  Renderer r;
  r.set_scene(std::make_shared<const Scene>(scene));
  SceneStyle style = style_of(scene, RenderStyle{}, 2);
  const glm::vec4 paint{1.f, 0.5f, 0.25f, 1.f};
  style.inflow.push_back({4, inflow_pattern("checker", 64, 64, paint, 2)});
  style.volume_look.density = 1.f;
  r.set_style(style);
  View v = orthographic(64, 64);
  v.background = {0.f, 0.f, 0.f, 1.f};
  const Image img = r.render(v);
  // Through 2 units of paint at density 1: 1 - exp(-2) of the colour, over black.
  const float coverage = 1.f - std::exp(-2.f);
  auto expect_pixel = [&](int x, int y, bool painted) {
    const glm::vec4 c = img.at(x, y);
    SCOPED_TRACE(std::to_string(x) + ", " + std::to_string(y));
    EXPECT_NEAR(c.r, painted ? paint.r * coverage : 0.f, 0.03f);
    EXPECT_NEAR(c.g, painted ? paint.g * coverage : 0.f, 0.03f);
  };
  // The checker's cell (0, 0) is u, v < 0.5: x, y < 0, the image's lower left (rows top first).
  expect_pixel(16, 48, true);
  expect_pixel(48, 16, true);
  expect_pixel(48, 48, false);
  expect_pixel(16, 16, false);
  // Half the density is less opaque, exactly as the exponential says.
  style.version = 3;
  style.volume_look.density = 0.5f;
  r.set_style(style);
  EXPECT_NEAR(r.render(v).at(16, 48).r, paint.r * (1.f - std::exp(-1.f)), 0.03f);
}

// The renderer keeps each sample's inflow layer in its volume texture: when a style gives another
// surface a texture, the layers change (here z-'s goes from 1 to 2) and every sample shows its
// own surface's paint. The flow (1, 0, 1) seen along -z: at x = 0.5 the samples above z = x
// came from the face x- (half a unit of them, in front), those below from z- (1.5 units).
TEST(Renderer, AVolumesSurfacesKeepTheirPaintWhenTheLayersChange) {
  FC_REQUIRE_GL();
  const VectorField field = uniform_field({17, 17, 17}, {1.f, 0.f, 1.f});
  ImplicitParams p;
  p.surfaces = {TerminationSurface{SurfaceKind::Face, 0, 0}, TerminationSurface{SurfaceKind::Face, 4, 4}};
  Scene scene = single_surface_scene(Mesh{});
  scene.implicit = compute_implicit_flow(field, p, Backend::cpu(2));
  Renderer r;
  r.set_scene(std::make_shared<const Scene>(scene));
  SceneStyle style = style_of(scene, RenderStyle{}, 2);
  style.volume_look.density = 1.f;
  const SceneStyle::Inflow red{4, inflow_pattern("solid", 8, 8, {1.f, 0.f, 0.f, 1.f})}, green{0, inflow_pattern("solid", 8, 8, {0.f, 1.f, 0.f, 1.f})};
  View v = orthographic(64, 64);
  v.background = {0.f, 0.f, 0.f, 1.f};
  auto pixel = [&](std::vector<SceneStyle::Inflow> inflow) {
    style.inflow = std::move(inflow);
    ++style.version;
    r.set_style(style);
    return r.render(v).at(48, 32);  // x = 0.52, y = 0
  };
  const float below = 1.f - std::exp(-1.5f), above = 1.f - std::exp(-0.5f);
  for (int round = 0; round < 2; ++round) {
    SCOPED_TRACE(round);
    const glm::vec4 red_only = pixel({red});
    EXPECT_NEAR(red_only.r, below, 0.05f);
    EXPECT_NEAR(red_only.g, 0.f, 1e-6f);
    const glm::vec4 both = pixel({green, red});
    EXPECT_NEAR(both.g, above, 0.05f);
    EXPECT_NEAR(both.r, (1.f - above) * below, 0.05f);
  }
}

// A uniform flow along +z through [-1, 1]^3 with one inflow face, z-, painted by `texture`, and
// a renderer holding it with `mesh` as the one surface.
struct UniformVolume {
  Scene scene;
  SceneStyle style;
  std::unique_ptr<Renderer> renderer = std::make_unique<Renderer>();
  UniformVolume(Mesh mesh, Material material, InflowTexture texture, float density) {
    const VectorField field = uniform_field({17, 17, 17}, {0.f, 0.f, 1.f});
    ImplicitParams p;
    p.surfaces = {TerminationSurface{SurfaceKind::Face, 4, 4}};
    scene = single_surface_scene(std::move(mesh), material);
    scene.implicit = compute_implicit_flow(field, p, Backend::cpu(2));
    renderer->set_scene(std::make_shared<const Scene>(scene));
    style = style_of(scene, RenderStyle{}, 2);
    style.inflow.push_back({4, std::move(texture)});
    style.volume_look.density = density;
    renderer->set_style(style);
  }
  void restyle() {
    ++style.version;
    renderer->set_style(style);
  }
};

View black_view(int size, View::Transparency transparency = View::Transparency::Mboit) {
  View v = orthographic(size, size);
  v.background = {0.f, 0.f, 0.f, 1.f};
  v.transparency = transparency;
  return v;
}

// An opaque square at z = 0 inside the volume: where it covers a pixel, only the paint in front
// of it (one unit of the two) covers the square, by the exponential's opacity (§5 composited).
TEST(Renderer, AnOpaqueSurfaceEndsTheVolumeAtItsDepth) {
  FC_REQUIRE_GL();
  const glm::vec4 paint{1.f, 0.5f, 0.25f, 1.f};
  UniformVolume u(square(), grey(), inflow_pattern("solid", 8, 8, paint), 0.f);
  const View v = black_view(64);
  const glm::vec3 bare = glm::vec3(u.renderer->render(v).at(32, 32));  // the square, no volume drawn
  ASSERT_GT(bare.r, 0.1f);
  u.style.volume_look.density = 1.f;
  u.restyle();
  const Image img = u.renderer->render(v);
  const float front = 1.f - std::exp(-1.f), whole = 1.f - std::exp(-2.f);
  const glm::vec3 expected = glm::vec3(paint) * front + (1.f - front) * bare;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(32, 32)[c], expected[c], 0.02f) << c;
  EXPECT_NEAR(img.at(4, 4).r, paint.r * whole, 0.02f);  // beside the square: the whole depth
  EXPECT_NEAR(img.at(4, 4).b, paint.b * whole, 0.02f);
}

// A transparent square at z = 0 inside the volume. Exact transparency marches the volume
// between the peeled layers: front paint, the square, back paint, as the compositing equation
// says; MBOIT's order-independent sum (the volume's samples among the moments) stays close.
TEST(Renderer, AVolumeAroundATransparentSurfaceCompositesInDepthOrder) {
  FC_REQUIRE_GL();
  const glm::vec4 paint{0.2f, 0.4f, 1.f, 1.f};
  UniformVolume u(square(), transparent(0.5f, 0.f, "grey"), inflow_pattern("solid", 8, 8, paint), 0.f);
  // The square alone over black and over white: its premultiplied colour and its opacity.
  View v = black_view(64, View::Transparency::Exact);
  const glm::vec3 on_black = glm::vec3(u.renderer->render(v).at(32, 32));
  v.background = glm::vec4(1.f);
  const glm::vec3 on_white = glm::vec3(u.renderer->render(v).at(32, 32));
  const float alpha = 1.f - (on_white.g - on_black.g);
  ASSERT_GT(alpha, 0.2f);
  ASSERT_LT(alpha, 0.8f);
  u.style.volume_look.density = 1.f;
  u.restyle();
  const float c = 1.f - std::exp(-1.f);  // a unit of paint: in front, and behind, of the square
  const glm::vec3 behind = glm::vec3(paint) * c;
  const glm::vec3 expected = glm::vec3(paint) * c + (1.f - c) * (on_black + (1.f - alpha) * behind);
  const Image exact = u.renderer->render(black_view(64, View::Transparency::Exact));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(exact.at(32, 32)[k], expected[k], 0.02f) << k;
  EXPECT_NEAR(exact.at(4, 4).b, paint.b * (1.f - std::exp(-2.f)), 0.02f);  // beside it, the volume alone
  // Blended puts the square over the whole volume: visibly another colour.
  const Image blended = u.renderer->render(black_view(64, View::Transparency::Blended));
  EXPECT_GT(std::abs(blended.at(32, 32).r - exact.at(32, 32).r), 0.1f);
  for (int moments : {4, 8}) {
    View m = black_view(64, View::Transparency::Mboit);
    m.moments = moments;
    const Image mboit = u.renderer->render(m);
    double sum = 0.0;
    for (std::size_t i = 0; i < mboit.pixels.size(); ++i) {
      const glm::vec3 d = glm::vec3(mboit.pixels[i]) - glm::vec3(exact.pixels[i]);
      sum += double(glm::dot(d, d)) / 3.0;
    }
    const double rmse = std::sqrt(sum / double(mboit.pixels.size()));
    std::printf("MBOIT-%d against exact with a volume: RMSE %.4f\n", moments, rmse);
    EXPECT_LT(rmse, 0.03) << moments << " moments";
    EXPECT_GT(rmse, 0.0) << "MBOIT is an estimate: an exact match would mean the volume bypassed it";
  }
}

// The middle row's first x where the paint's red passes half its brightest.
int first_bright(const Image& img) {
  float bright = 0.f;
  for (int x = 0; x < img.width; ++x) bright = std::max(bright, img.at(x, img.height / 2).r);
  for (int x = 1; x < img.width; ++x)
    if ((img.at(x, img.height / 2).r > 0.5f * bright) != (img.at(x - 1, img.height / 2).r > 0.5f * bright)) return x;
  return -1;
}

View side_view(int size) {
  View v = black_view(size);
  v.eye = {5.f, 0.f, 0.f};  // looking down -x: the image's x runs along -z, against the flow
  v.view = glm::lookAt(v.eye, glm::vec3(0.f), glm::vec3(0.f, 1.f, 0.f));
  return v;
}

// §5.2: the opacity table over the advection time makes bands across the flow, and the phase
// moves them downstream by cycles x phase x period; the release age cuts the paint off where
// the flow took longer than it from the inflow face.
TEST(Renderer, TheOpacityTableMovesDownstreamWithThePhase) {
  FC_REQUIRE_GL();
  UniformVolume u(Mesh{}, Material{}, inflow_pattern("solid", 8, 8, glm::vec4(1.f)), 4.f);
  u.style.volume_look.table = {opacity_table("bands", 256), 0.5f, 1.f};
  u.restyle();
  View v = side_view(128);
  v.phase = 0.1f;
  const int at = first_bright(u.renderer->render(v));
  v.phase = 0.35f;
  const int later = first_bright(u.renderer->render(v));
  ASSERT_GT(at, 0);
  // A quarter phase moves the bands a quarter of 0.5 units downstream (+z): 0.125 of the image's
  // 2 units, 8 pixels toward the image's left.
  EXPECT_NEAR(later - at, -8, 1.5);
  u.style.volume_look.table = {};
  u.style.volume_look.age_from = u.style.volume_look.age_to = 1.f;  // paint one unit in, from z = -1
  u.restyle();
  const Image released = u.renderer->render(v);
  EXPECT_GT(released.at(96, 64).r, 0.5f);   // z = -0.5
  EXPECT_LT(released.at(32, 64).r, 0.01f);  // z = 0.5: not reached yet
  u.style.volume_look.age_from = 0.f, u.style.volume_look.age_to = 2.f;  // the front sweeps over the phase
  u.restyle();
  v.phase = 0.5f;  // age 1: the same front
  EXPECT_NEAR(first_bright(u.renderer->render(v)), first_bright(released), 1);
}

// §5.3: a tileable grid as the dual texture replaces the paint's colour along its lines.
TEST(Renderer, TheDualTextureReplacesThePaintAlongItsLines) {
  FC_REQUIRE_GL();
  UniformVolume u(Mesh{}, Material{}, inflow_pattern("solid", 8, 8, glm::vec4(1.f)), 4.f);
  u.style.volume_look.detail = detail_pattern("grid", 128, glm::vec4(1.f, 0.f, 0.f, 1.f), 4);
  u.style.volume_look.detail_tiles = {1.f, 1.f};
  u.restyle();
  const Image img = u.renderer->render(black_view(128));
  // Grid lines at u = 0.25 .. 0.275: pixels 32 to 35; a cell's middle at u = 0.125: pixel 16.
  const glm::vec4 line = img.at(33, 16), cell = img.at(16, 16);
  EXPECT_GT(line.r, 0.8f);
  EXPECT_LT(line.g, 0.1f);
  EXPECT_GT(cell.g, 0.8f);  // white paint
  u.style.volume_look.detail_mode = DetailMode::Over;
  u.style.inflow[0].texture = inflow_pattern("clear", 8, 8, glm::vec4(0.f));
  u.restyle();
  const Image over = u.renderer->render(black_view(128));  // no paint: the grid alone
  EXPECT_GT(over.at(33, 16).r, 0.8f);
  EXPECT_LT(over.at(16, 16).r, 0.01f);
}

}  // namespace
}  // namespace fc
