#include <cmath>

#include <gtest/gtest.h>

#include "master/scene_pipeline.h"

namespace fc {
namespace {

struct Counted {
  int traced = 0;
  SceneRecipe recipe() {
    SceneRecipe r;
    r.lines_key = "two lines";
    r.make_lines = [this](const Backend&) {
      ++traced;
      LineSet s;
      const glm::vec3 a[] = {{0, 0, 0}, {0.5f, 0.1f, 0}, {1, 0, 0}}, b[] = {{0, 1, 0}, {1, 1, 0.2f}};
      append_line(s, a, 3);
      append_line(s, b, 2);
      s.set_vertex_attribute("velocity_magnitude", {0.f, 0.5f, 1.f, 0.2f, 0.4f});
      s.set_vertex_attribute("t", {0.f, 0.5f, 1.f, 0.f, 1.f});
      s.set_line_attribute("length", {1.5f, 0.5f});
      return s;
    };
    r.extrusion.params.radius = 0.05f;
    r.extrusion_key = "circle 16 radius 0.05";
    return r;
  }
};

TEST(ScenePipeline, RerunsOnlyTheStagesWhoseInputsChanged) {
  const Backend backend = Backend::cpu(1);
  Counted c;
  SceneRecipe r = c.recipe();
  ScenePipeline p;
  const auto first = p.build(r, backend);
  EXPECT_EQ(first->version, 1u);
  EXPECT_EQ(c.traced, 1);
  EXPECT_EQ(p.runs().meshes, 1);
  EXPECT_EQ(p.runs().tables, 0);
  // Nothing changed: the same scene, nothing rerun.
  EXPECT_EQ(p.build(r, backend), first);
  EXPECT_EQ(p.runs().scenes, 1);
  // A new colour: only the scene is assembled again, from the same meshes.
  r.material.colormap = "magma";
  const auto recolored = p.build(r, backend);
  EXPECT_EQ(recolored->version, 2u);
  EXPECT_EQ(recolored->surfaces[0].material.colormap, "magma");
  EXPECT_EQ(recolored->surfaces[0].mesh, first->surfaces[0].mesh);
  EXPECT_EQ(c.traced, 1);
  EXPECT_EQ(p.runs().meshes, 1);
  // Volumetric opacity: the distance table is built, the lines and meshes stay.
  r.material.transparent = true;
  r.material.sigma = 20.f;
  const auto volumetric = p.build(r, backend);
  EXPECT_EQ(p.runs().tables, 1);
  EXPECT_GT(volumetric->surfaces[0].distance_table.size, 0);
  EXPECT_EQ(p.runs().meshes, 1);
  // A wider glyph: extrusion (and its table) again, no tracing.
  r.extrusion.params.radius = 0.1f;
  r.extrusion_key = "circle 16 radius 0.1";
  p.build(r, backend);
  EXPECT_EQ(p.runs().meshes, 2);
  EXPECT_EQ(p.runs().tables, 2);
  EXPECT_EQ(c.traced, 1);
  // Other lines: everything after them too.
  r.lines_key = "two lines, traced again";
  const auto last = p.build(r, backend);
  EXPECT_EQ(c.traced, 2);
  EXPECT_EQ(p.runs().meshes, 3);
  EXPECT_EQ(last->version, 5u);
  // Focus + context splits the lines into an opaque surface of their own.
  r.focus = "length>=1.0";
  const auto split = p.build(r, backend);
  ASSERT_EQ(split->surfaces.size(), 2u);
  EXPECT_FALSE(split->surfaces[1].material.transparent);
  EXPECT_TRUE(split->surfaces[0].material.transparent);
}

// Illuminated lines instead of tubes: the lines' own vertices with their attributes normalized,
// no extrusion and no distance table; a new halo is a new scene from the same geometry.
TEST(ScenePipeline, DrawsLinesInsteadOfExtrudingThem) {
  const Backend backend = Backend::cpu(1);
  Counted c;
  SceneRecipe r = c.recipe();
  r.lines = LineDrawing{{}, "velocity_magnitude", "t"};
  r.material.transparent = true;
  r.material.sigma = 20.f;  // volumetric opacity needs a tube: ignored for lines
  ScenePipeline p;
  const auto first = p.build(r, backend);
  EXPECT_TRUE(first->surfaces.empty());
  ASSERT_EQ(first->lines.size(), 1u);
  const LineGeometry& g = first->lines[0].lines;
  EXPECT_EQ(g.positions.size(), 5u);
  EXPECT_EQ(g.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_EQ(g.color_value, (std::vector<float>{0.f, 0.5f, 1.f, 0.2f, 0.4f}));
  EXPECT_EQ(g.opacity_value, (std::vector<float>{0.f, 0.5f, 1.f, 0.f, 1.f}));
  EXPECT_NEAR(g.arc_length[2], std::hypot(0.5f, 0.1f) * 2.f, 1e-6f);  // measured: the lines have none
  EXPECT_TRUE(g.occlusion.empty());
  EXPECT_EQ(p.runs().meshes, 1);
  EXPECT_EQ(p.runs().tables, 0);
  EXPECT_EQ(triangle_count(*first), 2u * 3u);
  r.lines->style.halo = HaloMode::Invisible;
  const auto halo = p.build(r, backend);
  EXPECT_EQ(halo->version, first->version + 1);
  EXPECT_EQ(halo->lines[0].style.halo, HaloMode::Invisible);
  EXPECT_EQ(p.runs().meshes, 1);
  r.focus = "length>=1.0";
  const auto split = p.build(r, backend);
  ASSERT_EQ(split->lines.size(), 2u);
  EXPECT_EQ(split->lines[1].lines.positions.size(), 3u);  // the 1.5 long line, opaque
  EXPECT_FALSE(split->lines[1].material.transparent);
  r.lines->color_attribute = "length";  // a line attribute: every vertex of the line takes it
  r.focus.clear();
  const auto by_length = p.build(r, backend);
  EXPECT_EQ(by_length->lines[0].lines.color_value, (std::vector<float>{1.f, 1.f, 1.f, 0.f, 0.f}));
  r.lines->color_attribute = "vorticity";
  try {
    p.build(r, backend);
    FAIL() << "accepted a missing attribute";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no vertex attribute 'vorticity' for the colour"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
