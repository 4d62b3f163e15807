#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "master/extrusion_json.h"
#include "master/io/file_bytes.h"
#include "master/render_json.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

TEST(ExtrusionJson, ShippedSceneParses) {
  const auto j = nlohmann::json::parse(read_file(std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/scenes/tornado_ribbons.json"));
  const ExtrusionConfig c = parse_extrusion(j["extrusion"], "/extrusion");
  EXPECT_EQ(c.params.glyphs.stops.size(), 2u);
  EXPECT_EQ(c.params.glyphs.stops[1].glyph, make_ribbon(16));
  EXPECT_EQ(c.params.radius_kernel.shape, KernelShape::Ramps);
  EXPECT_EQ(c.params.radius_kernel.ramps, 4);
  EXPECT_FLOAT_EQ(c.params.radius_kernel.floor, 0.2f);
  EXPECT_FLOAT_EQ(c.params.radius, 0.006f);
}

TEST(SceneFiles, EveryShippedSceneParses) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/scenes")) {
    SCOPED_TRACE(e.path().string());
    const auto j = nlohmann::json::parse(read_file(e.path()));
    // A scene of illuminated lines needs no extrusion; every other one does.
    const bool drawn = j.contains("render") && j["render"].contains("lines");
    ASSERT_TRUE(j.contains("extrusion") || drawn);
    if (j.contains("extrusion")) {
      EXPECT_NO_THROW(parse_extrusion(j["extrusion"], "/extrusion"));
    }
    RenderSettings settings;
    if (j.contains("render")) {
      EXPECT_NO_THROW(apply_render_settings(j["render"], "/render", settings));
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 4);
}

TEST(SceneFiles, RenderSettingsErrorsNameTheJsonPath) {
  RenderSettings settings;
  const View& v = settings.view;
  const Material& m = settings.material;
  EXPECT_THROW(apply_render_settings(nlohmann::json::parse(R"({"transparency": "sorted"})"), "/render", settings), ConfigError);
  for (const auto& [text, path] : std::vector<std::pair<std::string, std::string>>{{R"({"colormap": "jet"})", "/render/colormap"},
                                                                                   {R"({"moments": 5})", "/render/moments"},
                                                                                   {R"({"color": [1, 0]})", "/render/color"},
                                                                                   {R"({"color": [1, 0, 2]})", "/render/color/2"},
                                                                                   {R"({"focus": "length=2"})", "/render/focus"},
                                                                                   {R"({"lights": [{"color": [1, 1, 1]}]})", "/render/lights/0/position"},
                                                                                   {R"({"lights": [{"position": [0, "a", 0]}]})", "/render/lights/0/position/1"},
                                                                                   {R"({"headlight": 1})", "/render/headlight"},
                                                                                   {R"({"ao": {"voxels": 1}})", "/render/ao/voxels"},
                                                                                   {R"({"ao": {"strength": 2}})", "/render/ao/strength"},
                                                                                   {R"({"ao": {"radius": 2}})", "/render/ao/radius"},
                                                                                   {R"({"ao": {"opacity": [1, 2]}})", "/render/ao/opacity/1"},
                                                                                   {R"({"depth_opacity": [1]})", "/render/depth_opacity"},
                                                                                   {R"({"pulse": {"mode": "saw"}})", "/render/pulse/mode"},
                                                                                   {R"({"pulse": {"length": 0}})", "/render/pulse/length"},
                                                                                   {R"({"lines": {"width": 0}})", "/render/lines/width"},
                                                                                   {R"({"lines": {"halo": "glow"}})", "/render/lines/halo"},
                                                                                   {R"({"lines": {"halo_ratio": 0.5}})", "/render/lines/halo_ratio"},
                                                                                   {R"({"lines": {"halo_color": [1, 1]}})", "/render/lines/halo_color"},
                                                                                   {R"({"lines": {"shading": {"shininess": 0}}})", "/render/lines/shading/shininess"},
                                                                                   {R"({"lines": {"shading": {"gloss": 1}}})", "/render/lines/shading/gloss"},
                                                                                   {R"({"color_by_depth": "yes"})", "/render/color_by_depth"},
                                                                                   {R"({"lines": [2]})", "/render/lines"}}) {
    try {
      apply_render_settings(nlohmann::json::parse(text), "/render", settings);
      FAIL() << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path, path);
    }
  }
  apply_render_settings(nlohmann::json::parse(R"({"transparency": "exact", "sigma": 3, "background": [0, 0, 0, 0], "moments": 8,
                                                  "trigonometric": true, "color": [1, 0.5, 0], "focus": "length>=1",
                                                  "headlight": false, "lights": [{"position": [1, 2, 3], "intensity": 4}]})"),
                        "/render", settings);
  EXPECT_EQ(v.transparency, View::Transparency::Exact);
  EXPECT_TRUE(m.transparent);
  EXPECT_EQ(m.sigma, 3.f);
  EXPECT_EQ(v.moments, 8);
  EXPECT_TRUE(v.trigonometric_moments);
  EXPECT_EQ(m.color, glm::vec3(1.f, 0.5f, 0.f));
  EXPECT_EQ(v.background, glm::vec4(0.f));
  EXPECT_EQ(settings.focus, "length>=1");
  EXPECT_FALSE(settings.lighting.headlight);
  ASSERT_EQ(settings.lighting.lights.size(), 1u);
  EXPECT_EQ(settings.lighting.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(settings.lighting.lights[0].intensity, 4.f);
  apply_render_settings(nlohmann::json::parse(R"({"transparency": "opaque"})"), "/render", settings);
  EXPECT_FALSE(m.transparent);
  EXPECT_FALSE(settings.lines);
  apply_render_settings(nlohmann::json::parse(R"({"lines": {"width": 0.01, "world_width": true, "halo": "colored", "halo_ratio": 3,
                                                  "halo_color": [0, 0, 1], "shading": {"shininess": 12, "texture_size": 128},
                                                  "color_attribute": "curvature", "opacity_attribute": "ao_pz",
                                                  "pulse_per_segment": true}, "color_by_depth": true})"),
                        "/render", settings);
  ASSERT_TRUE(settings.lines);
  const LineStyle& y = settings.lines->style;
  EXPECT_TRUE(y.world_width);
  EXPECT_EQ(y.width, 0.01f);
  EXPECT_EQ(y.halo, HaloMode::Colored);
  EXPECT_EQ(y.halo_ratio, 3.f);
  EXPECT_EQ(y.halo_color, glm::vec3(0, 0, 1));
  EXPECT_EQ(y.shading.shininess, 12.f);
  EXPECT_EQ(y.shading.texture_size, 128);
  EXPECT_EQ(settings.lines->color_attribute, "curvature");
  EXPECT_EQ(settings.lines->opacity_attribute, "ao_pz");
  EXPECT_TRUE(v.color_by_depth);
  EXPECT_TRUE(v.pulse_per_segment);
}

void expect_error(const std::string& text, const std::string& path, const std::string& fragment) {
  try {
    parse_extrusion(nlohmann::json::parse(text), "/extrusion");
    FAIL() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, path) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ExtrusionJson, ErrorsNameTheJsonPath) {
  expect_error(R"({"radius": -1})", "/extrusion/radius", "positive");
  expect_error(R"({"radius_kernel": {"shape": "wave"}})", "/extrusion/radius_kernel/shape", "'wave' is not");
  expect_error(R"({"radius_kernel": {"table": [1]}})", "/extrusion/radius_kernel", "at least 2 values");
  expect_error(R"({"opacity_kernel": {"table": [0, "x"]}})", "/extrusion/opacity_kernel/table/1", "number");
  expect_error(R"({"frames": "frenet"})", "/extrusion/frames", "rmf");
  expect_error(R"({"glyphs": {"stops": []}})", "/extrusion/glyphs/stops", "non-empty");
  expect_error(R"({"thickness": 1})", "/extrusion/thickness", "unknown key");
}

}  // namespace
}  // namespace fc
