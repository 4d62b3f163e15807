#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "master/scene_pipeline.h"
#include "renderer/image.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

// Two lines in a file: 1.02 and 0.51 long, with a vertex attribute the glyphs and colours read.
SceneSpec two_lines() {
  const std::filesystem::path file = test::scratch_file("two_lines.vtk", R"(# vtk DataFile Version 3.0
two lines
ASCII
DATASET POLYDATA
POINTS 5 float
0 0 0  0.5 0.1 0  1 0 0  0 1 0  0.5 1 0.1
LINES 2 7
3 0 1 2
2 3 4
POINT_DATA 5
SCALARS velocity_magnitude float 1
LOOKUP_TABLE default
0 0.5 1 0.2 0.4
)");
  SceneSpec s;
  s.data.lines = file.string();
  s.extrusion.params.radius = 0.05f;
  return s;
}

SceneSpec patched(const SceneSpec& s, const char* patch) { return patched_spec(s, nlohmann::json::parse(patch)); }

TEST(ScenePipeline, RerunsOnlyTheStagesWhoseInputsChanged) {
  const Backend backend = Backend::cpu(1);
  SceneSpec s = two_lines();
  ScenePipeline p;
  const auto first = p.build(s, backend);
  EXPECT_EQ(first->version, 1u);
  EXPECT_EQ(p.runs().lines, 1);
  EXPECT_EQ(p.runs().meshes, 1);
  EXPECT_EQ(p.runs().tables, 0);
  // Nothing changed: the same scene, nothing rerun.
  EXPECT_EQ(p.build(s, backend), first);
  EXPECT_EQ(p.runs().scenes, 1);
  // A new colour is the style's (scene_style), not the pipeline's: the same scene.
  s = patched(s, R"({"render": {"colormap": "magma", "alpha": 0.5, "background": [1, 1, 1, 1]}})");
  EXPECT_EQ(p.build(s, backend), first);
  EXPECT_EQ(scene_style(s, *first, 2).surfaces[0].colormap, "magma");
  // Volumetric opacity: the distance table is built, the lines and meshes stay.
  s = patched(s, R"({"render": {"transparency": "mboit", "sigma": 20}})");
  const auto volumetric = p.build(s, backend);
  EXPECT_EQ(volumetric->version, 2u);
  EXPECT_EQ(p.runs().tables, 1);
  EXPECT_GT(volumetric->surfaces[0].distance_table.size, 0);
  EXPECT_EQ(volumetric->surfaces[0].mesh, first->surfaces[0].mesh);
  EXPECT_EQ(p.runs().meshes, 1);
  EXPECT_TRUE(scene_style(s, *volumetric, 3).surfaces[0].transparent);
  // A filter: no reading (or tracing) again; the meshes after it.
  s = patched(s, R"({"filters": ["length>=0.6"]})");
  const auto filtered = p.build(s, backend);
  EXPECT_EQ(p.runs().lines, 1);
  EXPECT_EQ(p.runs().filters, 2);
  EXPECT_EQ(p.runs().meshes, 2);
  EXPECT_EQ(p.runs().tables, 1);  // the table depends on the glyphs alone
  EXPECT_LT(filtered->surfaces[0].mesh.ring_count(), first->surfaces[0].mesh.ring_count());
  // A wider glyph: extrusion (and its table) again, no filtering.
  s = patched(s, R"({"extrusion": {"radius": 0.1}})");
  p.build(s, backend);
  EXPECT_EQ(p.runs().meshes, 3);
  EXPECT_EQ(p.runs().tables, 1);  // the table is of the glyph's shape, whatever its radius
  EXPECT_EQ(p.runs().filters, 2);
  // Focus + context splits the lines into an opaque surface of their own.
  s = patched(s, R"({"filters": [], "render": {"focus": "length>=1.0"}})");
  const auto split = p.build(s, backend);
  ASSERT_EQ(split->surfaces.size(), 2u);
  const SceneStyle look = scene_style(s, *split, 4);
  EXPECT_TRUE(look.surfaces[0].transparent);
  EXPECT_FALSE(look.surfaces[1].transparent);
  EXPECT_EQ(p.runs().lines, 1);
}

// A cancelled build stops at a stage boundary and keeps the stages it finished.
TEST(ScenePipeline, ACancelledBuildKeepsItsFinishedStages) {
  const Backend backend = Backend::cpu(1);
  SceneSpec s = two_lines();
  ScenePipeline p;
  std::atomic<bool> cancel{true};
  BuildHooks hooks;
  hooks.cancel = &cancel;
  EXPECT_EQ(p.build(s, backend, hooks), nullptr);
  EXPECT_EQ(p.runs().lines, 1);
  EXPECT_EQ(p.runs().meshes, 0);
  const auto scene = p.build(s, backend);
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(p.runs().lines, 1);
  EXPECT_EQ(p.runs().meshes, 1);
  // Superseded before its first stage: it runs nothing, and the newer build does its work once.
  s = patched(s, R"({"filters": ["length>=0.6"]})");
  EXPECT_EQ(p.build(s, backend, hooks), nullptr);
  EXPECT_EQ(p.runs().filters, 1);
  s = patched(s, R"({"filters": ["length>=0.6"], "extrusion": {"radius": 0.2}})");
  const auto next = p.build(s, backend);
  EXPECT_EQ(p.runs().lines, 1);
  EXPECT_EQ(p.runs().filters, 2);
  EXPECT_EQ(p.runs().meshes, 2);
  EXPECT_LT(next->surfaces[0].mesh.ring_count(), scene->surfaces[0].mesh.ring_count());
}

// Illuminated lines instead of tubes: the lines' own vertices with their attributes normalized,
// no extrusion and no distance table; a new halo is the style's, from the same scene.
TEST(ScenePipeline, DrawsLinesInsteadOfExtrudingThem) {
  const Backend backend = Backend::cpu(1);
  SceneSpec s = patched(two_lines(), R"({"render": {"transparency": "mboit", "sigma": 20,
                                          "lines": {"color_attribute": "velocity_magnitude", "opacity_attribute": "t"}}})");
  ScenePipeline p;
  const auto first = p.build(s, backend);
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
  EXPECT_EQ(p.runs().tables, 0);  // volumetric opacity needs a tube: ignored for lines
  EXPECT_EQ(triangle_count(*first), 2u * 3u);
  s = patched(s, R"({"render": {"lines": {"halo": "invisible"}}})");
  EXPECT_EQ(p.build(s, backend), first);
  EXPECT_EQ(scene_style(s, *first, 2).line_styles[0].halo, HaloMode::Invisible);
  s = patched(s, R"({"render": {"focus": "length>=1.0"}})");
  const auto split = p.build(s, backend);
  ASSERT_EQ(split->lines.size(), 2u);
  EXPECT_EQ(split->lines[1].lines.positions.size(), 3u);  // the 1.02 long line, opaque
  EXPECT_FALSE(scene_style(s, *split, 3).lines[1].transparent);
  s = patched(s, R"({"render": {"focus": "", "lines": {"color_attribute": "length"}}})");  // a line attribute: every vertex takes its line's
  const auto by_length = p.build(s, backend);
  EXPECT_EQ(by_length->lines[0].lines.color_value, (std::vector<float>{1.f, 1.f, 1.f, 0.f, 0.f}));
  s = patched(s, R"({"render": {"lines": {"color_attribute": "vorticity"}}})");
  try {
    p.build(s, backend);
    FAIL() << "accepted a missing attribute";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no vertex attribute 'vorticity' for the colour"), std::string::npos) << e.what();
  }
}

// One line of 101 vertices with speeds 0, 1, ..., 99 and one outlier of 1000.
SceneSpec line_with_an_outlier() {
  std::string points, speeds;
  for (int i = 0; i <= 100; ++i) {
    points += std::to_string(0.01 * i) + " 0 0\n";
    speeds += (i == 100 ? std::string("1000") : std::to_string(i)) + "\n";
  }
  std::string line = "101";
  for (int i = 0; i <= 100; ++i) line += " " + std::to_string(i);
  const std::filesystem::path file = test::scratch_file("outlier_line.vtk", "# vtk DataFile Version 3.0\noutlier\nASCII\nDATASET POLYDATA\nPOINTS 101 float\n" + points +
                                                                                "LINES 1 102\n" + line + "\nPOINT_DATA 101\nSCALARS speed float 1\nLOOKUP_TABLE default\n" + speeds);
  SceneSpec s;
  s.data.lines = file.string();
  s.extrusion.params.glyph_attribute = "speed";
  s.extrusion.params.radius = 0.01f;
  return s;
}

// The colour map spans the 1st to 99th percentile of the lines' values by default, so one
// outlier does not squeeze every other value into one colour; a range the scene fixes is a
// style edit: the same scene, another window.
TEST(ScenePipeline, ColourRangesFollowTheDataUnlessTheSceneFixesThem) {
  const Backend backend = Backend::cpu(1);
  SceneSpec s = line_with_an_outlier();
  ScenePipeline p;
  const auto scene = p.build(s, backend);
  const ValueRange& r = scene->color_range;
  EXPECT_EQ(r.attribute, "speed");
  EXPECT_EQ(r.min, 0.f);
  EXPECT_EQ(r.max, 1000.f);
  EXPECT_EQ(r.robust_lo, 1.f);  // of 101 values, the 2nd and the 100th
  EXPECT_EQ(r.robust_hi, 99.f);
  const glm::vec2 robust = scene->surfaces[0].material.value_window;
  EXPECT_FLOAT_EQ(robust.x, 0.001f);
  EXPECT_FLOAT_EQ(robust.y, 0.099f);
  s = patched(s, R"({"render": {"range": [10, 60]}})");
  EXPECT_EQ(p.build(s, backend), scene);
  const glm::vec2 fixed = scene_style(s, *scene, 2).surfaces[0].value_window;
  EXPECT_FLOAT_EQ(fixed.x, 0.01f);
  EXPECT_FLOAT_EQ(fixed.y, 0.06f);
  // Drawn lines: the opacity attribute gets a range and a window of its own.
  s = patched(s, R"({"render": {"range": null, "opacity_range": [0, 500], "lines": {"color_attribute": "speed", "opacity_attribute": "t"}}})");
  const auto drawn = p.build(s, backend);
  EXPECT_EQ(drawn->opacity_range.attribute, "t");
  EXPECT_FLOAT_EQ(drawn->lines[0].material.value_window.y, 0.099f);
  // t spans 0 .. 1: [0, 500] of it is the window [0, 500].
  EXPECT_FLOAT_EQ(drawn->lines[0].material.opacity_window.y, 500.f);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// An implicit flow's stream and time surfaces join the scene after the lines' surfaces, with
// the render settings' material; editing the interval reruns only the surfaces, painting
// reruns nothing of the flow, and the advection reruns for a new grid.
TEST(ScenePipeline, AnImplicitFlowsSurfacesJoinTheSceneAndRerunOnTheirOwn) {
  const Backend backend = Backend::cpu(1);
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"field": "uniform", "dims": 9}, "seeding": {"count": 0},
      "implicit": {"surfaces": [{"id": 0, "face": "x-"}],
                   "interval": {"phi": {"kind": "u", "surface": 0}, "range": [0.25, 0.75], "times": [1]}},
      "render": {"transparency": "mboit", "alpha": 0.5}})"));
  ScenePipeline p;
  const auto first = p.build(s, backend);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->flow_surfaces, 3u);  // u = 0.25, u = 0.75, t = 1
  ASSERT_EQ(first->surfaces.size(), 4u);  // after the (empty) lines' surface
  EXPECT_EQ(first->surfaces[0].mesh.triangle_count(), 0u);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_GT(first->surfaces[i].mesh.triangle_count(), 0u);
    EXPECT_TRUE(first->surfaces[i].material.transparent);
    EXPECT_FLOAT_EQ(first->surfaces[i].material.alpha, 0.5f);
  }
  // The plane u = 0.25 is y = -0.5.
  for (const glm::vec3& q : first->surfaces[1].mesh.positions) EXPECT_NEAR(q.y, -0.5f, 3.1e-5f);
  EXPECT_EQ(p.runs().implicit, 1);
  EXPECT_EQ(p.runs().flow_surfaces, 1);
  ASSERT_TRUE(p.implicit_volume());

  const auto wider = p.build(patched(s, R"({"implicit": {"interval": {"range": [0.1, 0.9], "times": []}}})"), backend);
  EXPECT_EQ(wider->flow_surfaces, 2u);
  EXPECT_NE(wider->version, first->version);
  EXPECT_EQ(p.runs().implicit, 1);  // the same advection
  EXPECT_EQ(p.runs().flow_surfaces, 2);
  EXPECT_EQ(p.runs().lines, 1);

  const SceneSpec painted = patched(s, R"({"implicit": {"inflow": [{"surface": 0, "pattern": "checker"}]}})");
  p.build(s, backend);
  const int flow_runs = p.runs().flow_surfaces;
  p.build(painted, backend);
  EXPECT_EQ(p.runs().implicit, 1);
  EXPECT_EQ(p.runs().flow_surfaces, flow_runs);  // Phi = u does not read the paint
  const SceneSpec striped = patched(s, R"({"implicit": {"interval": {"stripes": {"streamlines": 8, "time": 2}}}})");
  const auto with_stripes = p.build(striped, backend);
  EXPECT_EQ(p.runs().flow_surfaces, flow_runs);  // stripes are the material
  const SceneStyle look = scene_style(striped, *with_stripes, 1);
  EXPECT_EQ(look.surfaces[1].stripes, 8);  // stream surfaces: streamlines and time lines
  EXPECT_EQ(look.surfaces[3].stripes, 0);  // the time surface: time lines only
  EXPECT_EQ(look.surfaces[3].time_stripes, 2);
  EXPECT_EQ(look.surfaces[0].stripes, 0);  // the lines' surface

  p.build(patched(s, R"({"implicit": {"grid": {"dims": 5}}})"), backend);
  EXPECT_EQ(p.runs().implicit, 2);

  const auto none = p.build(patched(s, R"({"implicit": null, "seeding": {"count": 5}})"), backend);
  EXPECT_EQ(none->flow_surfaces, 0u);
  EXPECT_FALSE(p.implicit_volume());
}


// The volume's look is render-only: an image file as an inflow texture (read by the master, its
// rows turned so v runs up), the animation table, the release age and the dual texture reach
// the style, and editing them reruns no stage. An image that cannot be read names its JSON path.
TEST(ScenePipeline, TheVolumesLookIsRenderOnlyAndReadsImageFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flowcave_inflow_image";
  std::filesystem::create_directories(dir);
  const std::filesystem::path png = dir / "inflow.png";
  Image image{2, 2, {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 0}}, {}};  // rows top first
  write_png(png, image);
  const Backend backend = Backend::cpu(1);
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"field": "uniform", "dims": 5}, "seeding": {"count": 0},
      "implicit": {"surfaces": [{"id": 0, "face": "x-"}], "inflow": [{"surface": 0, "image": ")" + png.string() + R"("}],
                   "animation": {"table": "bands", "period": 0.5}, "age": [0, 2], "detail": {"pattern": "grid", "size": 32}}})"));
  ScenePipeline p;
  const auto scene = p.build(s, backend);
  ASSERT_TRUE(scene);
  const SceneStyle look = scene_style(s, *scene, 1);
  ASSERT_EQ(look.inflow.size(), 1u);
  const InflowTexture& t = look.inflow[0].texture;
  ASSERT_EQ(t.width, 2);
  EXPECT_NEAR(t.at(0, 0).b, 1.f, 1e-3f);  // the image's bottom left
  EXPECT_NEAR(t.at(0, 1).r, 1.f, 1e-3f);  // its top left
  EXPECT_NEAR(t.at(1, 0).a, 0.f, 1e-3f);
  EXPECT_EQ(look.volume_look.table.values, opacity_table("bands"));
  EXPECT_FLOAT_EQ(look.volume_look.table.period, 0.5f);
  EXPECT_FLOAT_EQ(release_age(look.volume_look, 0.5f), 1.f);
  EXPECT_EQ(look.volume_look.detail.width, 32);
  EXPECT_EQ(scene->volume_look, look.volume_look);  // the scene carries the look it was built with
  for (const char* edit : {R"({"implicit": {"animation": {"cycles": 3}}})", R"({"implicit": {"age": null}})",
                           R"({"implicit": {"detail": {"tiles": 8, "mode": "over"}}})", R"({"implicit": {"density": 2}})",
                           R"({"implicit": {"inflow": [{"surface": 0, "pattern": "checker"}]}})"})
    p.build(patched(s, edit), backend);
  EXPECT_EQ(p.runs().implicit, 1);
  const SceneSpec missing = patched(s, R"({"implicit": {"inflow": [{"surface": 0, "image": "/no/such/inflow.png"}]}})");
  try {
    scene_style(missing, *scene, 2);
    FAIL() << "a missing image was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/implicit/inflow/0/image");
    EXPECT_NE(e.message.find("/no/such/inflow.png"), std::string::npos) << e.message;
  }
  std::filesystem::remove_all(dir);
}

// The mean along paths of a field file's array is read with the field; a name the field has no
// array of is refused at /implicit/mean, the file and the arrays it has named.
TEST(ScenePipeline, TheMeanOfAFieldFilesArrayIsReadWithTheField) {
  const Backend backend = Backend::cpu(1);
  const std::string field = test::data_file("field_ascii.vti").string();
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"field": ")" + field + R"("}, "seeding": {"count": 0},
      "implicit": {"surfaces": [{"box": true}], "mean": "pressure"}})"));
  ScenePipeline p;
  ASSERT_TRUE(p.build(s, backend));
  ASSERT_TRUE(p.implicit_volume());
  EXPECT_EQ(p.implicit_volume()->mean_of, "pressure");
  ASSERT_EQ(p.implicit_volume()->mean.size(), 24u);
  for (float m : p.implicit_volume()->mean) EXPECT_NEAR(m, 7.f, 1e-5f);  // pressure is 7 everywhere
  for (const auto& [data, error] : {std::pair{R"({"field": ")" + field + R"("})", std::string("field_ascii.vti:5: no point array named 'density' (found: pressure(1), velocity(3))")},
                                    std::pair{std::string(R"({"field": "uniform", "dims": 5})"), std::string("the built-in uniform field has no point arrays")}}) {
    try {
      p.build(patched(s, (R"({"implicit": {"mean": "density"}, "data": )" + data + "}").c_str()), backend);
      FAIL() << "no error for " << data;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path, "/implicit/mean");
      EXPECT_NE(e.message.find(error), std::string::npos) << e.message;
    }
  }
}

// The field is read once and kept: new seeds, another tracing step, another implicit grid and
// the implicit flow's mean of the file's array read nothing again; a field file changed on disk
// (another size or time stamp) and another field are read anew, the array with it.
TEST(ScenePipeline, KeepsTheFieldItReadBetweenBuilds) {
  const Backend backend = Backend::cpu(1);
  const std::filesystem::path copy = test::scratch_dir() / "kept_field.vti";
  std::filesystem::copy_file(test::data_file("field_ascii.vti"), copy, std::filesystem::copy_options::overwrite_existing);
  SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"data": {"field": ")" + copy.string() + R"("}, "seeding": {"count": 5},
      "implicit": {"surfaces": [{"box": true}], "mean": "pressure"}})"));
  ScenePipeline p;
  ASSERT_TRUE(p.build(s, backend));
  EXPECT_EQ(p.runs().fields, 1);
  EXPECT_EQ(p.runs().mean_scalars, 1);
  for (const char* edit : {R"({"seeding": {"count": 7}})", R"({"tracing": {"step": 0.1}})", R"({"implicit": {"grid": {"dims": 3}}})"}) {
    s = patched(s, edit);
    ASSERT_TRUE(p.build(s, backend)) << edit;
    EXPECT_EQ(p.runs().fields, 1) << edit;
    EXPECT_EQ(p.runs().mean_scalars, 1) << edit;
  }
  EXPECT_EQ(p.runs().lines, 3);
  EXPECT_EQ(p.runs().implicit, 2);
  // The same file rewritten with one more line (another size): read again.
  std::ofstream(copy, std::ios::app) << "\n";
  s = patched(s, R"({"seeding": {"count": 6}})");
  ASSERT_TRUE(p.build(s, backend));
  EXPECT_EQ(p.runs().fields, 2);
  EXPECT_EQ(p.runs().mean_scalars, 2);
  EXPECT_EQ(p.runs().implicit, 3);  // its key has the file's stamp too
  // A built-in field, then back to the file: each read (made) once more.
  s = patched(s, R"({"data": {"field": "uniform", "dims": 5}, "implicit": {"mean": "velocity_magnitude"}})");
  ASSERT_TRUE(p.build(s, backend));
  EXPECT_EQ(p.runs().fields, 3);
  EXPECT_EQ(p.runs().mean_scalars, 2);  // a field quantity is the stage's own
  s = patched(s, (R"({"data": {"field": ")" + copy.string() + R"("}, "implicit": {"mean": "pressure"}})").c_str());
  ASSERT_TRUE(p.build(s, backend));
  EXPECT_EQ(p.runs().fields, 4);
  EXPECT_EQ(p.runs().mean_scalars, 3);
  for (float m : p.implicit_volume()->mean) EXPECT_NEAR(m, 7.f, 1e-5f);
  std::filesystem::remove(copy);
}

}  // namespace
}  // namespace fc
