#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/scene_spec.h"
#include "master/io/file_bytes.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/scenes";

SceneSpec spec_of(const std::string& text) { return scene_spec_from_json(nlohmann::json::parse(text)); }

TEST(SceneSpec, ShippedSceneParses) {
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(read_file(kScenes / "tornado_ribbons.json")));
  const ExtrudeParams& p = s.extrusion.params;
  EXPECT_EQ(p.glyphs.stops.size(), 2u);
  EXPECT_EQ(p.glyphs.stops[1].glyph, make_ribbon(16));
  EXPECT_EQ(p.radius_kernel.shape, KernelShape::Ramps);
  EXPECT_EQ(p.radius_kernel.ramps, 4);
  EXPECT_FLOAT_EQ(p.radius_kernel.floor, 0.2f);
  EXPECT_FLOAT_EQ(p.radius, 0.006f);
}

// Every shipped scene reads, writes and reads back to an equal spec, and its written form is
// a fixed point (writing the spec read back gives the same text).
TEST(SceneSpec, EveryShippedSceneRoundTrips) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(kScenes)) {
    SCOPED_TRACE(e.path().string());
    const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(read_file(e.path())));
    const nlohmann::json written = to_json(s);
    const SceneSpec back = scene_spec_from_json(nlohmann::json::parse(written.dump()));
    EXPECT_EQ(back, s);
    EXPECT_EQ(to_json(back).dump(), written.dump());
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
}

TEST(SceneSpec, EmptyObjectIsTheDefaults) {
  EXPECT_EQ(spec_of("{}"), SceneSpec{});
  EXPECT_EQ(scene_spec_from_json(to_json(SceneSpec{})), SceneSpec{});
}

TEST(SceneSpec, NumbersAreWrittenAsTheShortestTextThatReadsBack) {
  EXPECT_EQ(float_json(0.004f).dump(), "0.004");
  EXPECT_EQ(float_json(1e30f).dump(), "1e+30");
  SceneSpec s;
  s.extrusion.params.radius = 0.1f + 0.2f;
  s.render.material.alpha = 1.f / 3.f;
  EXPECT_EQ(scene_spec_from_json(to_json(s)), s);
}

TEST(SceneSpec, EveryPartReadsBack) {
  const SceneSpec s = spec_of(R"({
    "data": {"field": "abc", "dims": [16, 24, 32], "time": 0.5, "array": "v", "nan_as_zero": true},
    "seeding": {"placement": "line", "count": 20, "random_seed": 7, "rake": [0, 0, 0, 1, 1, 1], "box": [0, 0, 0, 1, 1, 0]},
    "tracing": {"integrator": "rk45", "direction": "both", "step": 0.5, "step_unit": "world", "max_steps": 50, "max_length": 3,
                "frame": "companion", "frame_offset": 0.1},
    "filters": ["length>=0.2", "curvature_mean<5"],
    "render": {"transparency": "exact", "sigma": 3, "background": [0, 0, 0, 0], "moments": 8, "trigonometric": true,
               "color": [1, 0.5, 0], "focus": "length>=1", "headlight": false, "lights": [{"position": [1, 2, 3], "intensity": 4}],
               "pulse": {"mode": "dash", "modulate": "width"}, "depth_opacity": [1, 0.5, 0.25], "guard_band": 3,
               "ao": {"voxels": 64, "strength": 0.5, "opacity": [1, 0.2]},
               "lines": {"width": 0.01, "world_width": true, "halo": "colored", "halo_ratio": 3, "halo_color": [0, 0, 1],
                         "shading": {"shininess": 12, "texture_size": 128}, "color_attribute": "curvature",
                         "opacity_attribute": "ao_pz", "pulse_per_segment": true}, "color_by_depth": true,
               "range": [0.5, 2], "opacity_range": [-1, 1], "legend": true}})");
  EXPECT_EQ(s.data.dims, glm::ivec3(16, 24, 32));
  EXPECT_TRUE(s.data.nan_as_zero);
  EXPECT_EQ(s.seeding.placement, SeedPlacement::LineRake);
  EXPECT_EQ(s.seeding.random_seed, 7u);
  EXPECT_EQ(s.tracing.integrator, Integrator::Rk45);
  EXPECT_EQ(s.tracing.direction, Direction::Both);
  EXPECT_EQ(s.tracing.frame, FrameMode::Companion);
  EXPECT_EQ(s.filters.size(), 2u);
  const RenderSpec& r = s.render;
  EXPECT_EQ(r.transparency, RenderStyle::Transparency::Exact);
  EXPECT_TRUE(surface_material(r).transparent);
  EXPECT_EQ(r.material.sigma, 3.f);
  EXPECT_EQ(r.material.color, glm::vec3(1.f, 0.5f, 0.f));
  EXPECT_EQ(r.material.ao_strength, 0.5f);
  EXPECT_EQ(r.focus, "length>=1");
  EXPECT_FALSE(r.lighting.headlight);
  ASSERT_EQ(r.lighting.lights.size(), 1u);
  EXPECT_EQ(r.lighting.lights[0].intensity, 4.f);
  ASSERT_TRUE(r.ao);
  EXPECT_EQ(r.ao->voxels, 64);
  ASSERT_TRUE(r.lines);
  EXPECT_EQ(r.lines->style.halo, HaloMode::Colored);
  EXPECT_EQ(r.lines->style.shading.texture_size, 128);
  EXPECT_EQ(r.lines->opacity_attribute, "ao_pz");
  const RenderStyle y = render_style(r);
  EXPECT_EQ(y.transparency, RenderStyle::Transparency::Exact);
  EXPECT_EQ(y.moments, 8);
  EXPECT_TRUE(y.trigonometric_moments);
  EXPECT_EQ(y.guard_band, 3);
  EXPECT_TRUE(y.pulse_enabled);
  EXPECT_TRUE(y.pulse_width);
  EXPECT_EQ(y.pulse.mode, PulseMode::Dash);
  EXPECT_TRUE(y.pulse_per_segment);
  EXPECT_TRUE(y.color_by_depth);
  EXPECT_EQ(r.range, glm::vec2(0.5f, 2.f));
  EXPECT_EQ(r.opacity_range, glm::vec2(-1.f, 1.f));
  EXPECT_TRUE(y.legend);
  EXPECT_FALSE(render_style(spec_of("{}").render).legend);
  EXPECT_FALSE(spec_of("{}").render.range);
  EXPECT_TRUE(y.depth_opacity_enabled);
  EXPECT_FLOAT_EQ(y.depth_opacity[0], 1.f);
  EXPECT_FLOAT_EQ(y.depth_opacity[3], 0.25f);
  EXPECT_EQ(scene_spec_from_json(to_json(s)), s);
  // An opaque scene: MBOIT is the technique a transparent edit would start from; the guard band
  // follows the outlines.
  const RenderStyle o = render_style(spec_of(R"({"render": {"outlines": true}})").render);
  EXPECT_EQ(o.transparency, RenderStyle::Transparency::Mboit);
  EXPECT_EQ(o.guard_band, 2);
  EXPECT_FALSE(surface_material(spec_of("{}").render).transparent);
}

void expect_error(const std::string& text, const std::string& path, const std::string& fragment = "") {
  try {
    spec_of(text);
    FAIL() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, path) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SceneSpec, ErrorsNameTheJsonPath) {
  for (const auto& [text, path] : std::vector<std::pair<std::string, std::string>>{
           {R"({"render": {"transparency": "sorted"}})", "/render/transparency"},
           {R"({"render": {"colormap": "jet"}})", "/render/colormap"},
           {R"({"render": {"moments": 5}})", "/render/moments"},
           {R"({"render": {"color": [1, 0]}})", "/render/color"},
           {R"({"render": {"color": [1, 0, 2]}})", "/render/color/2"},
           {R"({"render": {"focus": "length=2"}})", "/render/focus"},
           {R"({"render": {"lights": [{"color": [1, 1, 1]}]}})", "/render/lights/0/position"},
           {R"({"render": {"lights": [{"position": [0, "a", 0]}]}})", "/render/lights/0/position/1"},
           {R"({"render": {"headlight": 1}})", "/render/headlight"},
           {R"({"render": {"ao": {"voxels": 1}}})", "/render/ao/voxels"},
           {R"({"render": {"ao": {"strength": 2}}})", "/render/ao/strength"},
           {R"({"render": {"ao": {"radius": 2}}})", "/render/ao/radius"},
           {R"({"render": {"ao": {"opacity": [1, 2]}}})", "/render/ao/opacity/1"},
           {R"({"render": {"depth_opacity": [1]}})", "/render/depth_opacity"},
           {R"({"render": {"pulse": {"mode": "saw"}}})", "/render/pulse/mode"},
           {R"({"render": {"pulse": {"length": 0}}})", "/render/pulse/length"},
           {R"({"render": {"lines": {"width": 0}}})", "/render/lines/width"},
           {R"({"render": {"lines": {"halo": "glow"}}})", "/render/lines/halo"},
           {R"({"render": {"lines": {"halo_ratio": 0.5}}})", "/render/lines/halo_ratio"},
           {R"({"render": {"lines": {"halo_color": [1, 1]}}})", "/render/lines/halo_color"},
           {R"({"render": {"lines": {"shading": {"shininess": 0}}}})", "/render/lines/shading/shininess"},
           {R"({"render": {"lines": {"shading": {"gloss": 1}}}})", "/render/lines/shading/gloss"},
           {R"({"render": {"color_by_depth": "yes"}})", "/render/color_by_depth"},
           {R"({"render": {"range": [2, 1]}})", "/render/range"},
           {R"({"render": {"range": [0, 1, 2]}})", "/render/range"},
           {R"({"render": {"opacity_range": [0, "x"]}})", "/render/opacity_range/1"},
           {R"({"render": {"legend": "on"}})", "/render/legend"},
           {R"({"render": {"guard_band": 300}})", "/render/guard_band"},
           {R"({"render": {"lines": [2]}})", "/render/lines"},
           {R"({"data": {"dims": [1, 2, 3]}})", "/data/dims/0"},
           {R"({"data": {"field": ""}})", "/data/field"},
           {R"({"seeding": {"placement": "grid"}})", "/seeding/placement"},
           {R"({"seeding": {"count": -3}})", "/seeding/count"},
           {R"({"seeding": {"count": 2.5}})", "/seeding/count"},
           {R"({"seeding": {"box": [0, 0, 0, -1, 1, 1]}})", "/seeding/box"},
           {R"({"seeding": {"plane_resolution": [100000, 100000]}})", "/seeding/plane_resolution"},
           {R"({"seeding": {"placement": "line"}})", "/seeding/rake"},
           {R"({"seeding": {"placement": "plane"}})", "/seeding/plane"},
           {R"({"seeding": {"placement": "file"}})", "/seeding/file"},
           {R"({"seeding": {"rake": [0, 0, 0, 1, 1, "x"]}})", "/seeding/rake/5"},
           {R"({"tracing": {"step": 0}})", "/tracing/step"},
           {R"({"tracing": {"integrator": "euler"}})", "/tracing/integrator"},
           {R"({"tracing": {"max_steps": 0}})", "/tracing/max_steps"},
           {R"({"filters": ["length=3"]})", "/filters/0"},
           {R"({"filters": "length>=3"})", "/filters"},
           {R"({"extrusion": {"radius": -1}})", "/extrusion/radius"},
           {R"({"tornado": 1})", "/tornado"},
           {R"([1, 2])", "/"}}) {
    expect_error(text, path);
  }
  expect_error(R"({"tracing": {"integrator": "euler"}})", "/tracing/integrator", "'euler' is not \"rk4\" or \"rk45\"");
}

TEST(SceneSpec, ExtrusionErrorsNameTheJsonPath) {
  auto extrusion = [](const std::string& e) { return R"({"extrusion": )" + e + "}"; };
  expect_error(extrusion(R"({"radius": -1})"), "/extrusion/radius", "positive");
  expect_error(extrusion(R"({"radius_kernel": {"shape": "wave"}})"), "/extrusion/radius_kernel/shape", "'wave' is not");
  expect_error(extrusion(R"({"radius_kernel": {"table": [1]}})"), "/extrusion/radius_kernel", "at least 2 values");
  expect_error(extrusion(R"({"opacity_kernel": {"table": [0, "x"]}})"), "/extrusion/opacity_kernel/table/1", "number");
  expect_error(extrusion(R"({"frames": "frenet"})"), "/extrusion/frames", "rmf");
  expect_error(extrusion(R"({"glyphs": {"stops": []}})"), "/extrusion/glyphs/stops", "non-empty");
  expect_error(extrusion(R"({"thickness": 1})"), "/extrusion/thickness", "unknown key");
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(ImplicitSpec, EverySurfaceKindReadsBackAndTheBoxIsSixFaces) {
  const nlohmann::json j = nlohmann::json::parse(R"({"implicit": {
      "grid": {"dims": [32, 16, 8], "box": [0, 0, 0, 1, 0.5, 0.25]},
      "surfaces": [{"box": true},
                   {"id": 6, "rectangle": {"origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, 1]}},
                   {"id": 7, "disc": {"centre": [0.5, 0.5, 0.5], "normal": [0, 0, 2], "radius": 0.1}},
                   {"id": 8, "sphere": {"centre": [0.2, 0.3, 0.4], "radius": 0.05}},
                   {"id": 9, "cylinder": {"base": [0.5, 0.5, 0], "axis": [0, 0, 1], "radius": 0.2}}],
      "max_time": 12.5, "tolerance": 0.002, "max_speed": true, "mean": "normalized_helicity"}})");
  const SceneSpec s = scene_spec_from_json(j);
  ASSERT_TRUE(s.implicit);
  const ImplicitParams& p = *s.implicit;
  EXPECT_EQ(p.dims, glm::ivec3(32, 16, 8));
  ASSERT_EQ(p.surfaces.size(), 10u);
  for (std::uint8_t f = 0; f < 6; ++f) {
    EXPECT_EQ(p.surfaces[f].kind, SurfaceKind::Face);
    EXPECT_EQ(p.surfaces[f].id, f);
    EXPECT_EQ(p.surfaces[f].face, f);
  }
  EXPECT_EQ(p.surfaces[7].kind, SurfaceKind::Disc);
  EXPECT_EQ(p.surfaces[7].normal, glm::vec3(0, 0, 2));
  EXPECT_EQ(p.surfaces[9].axis, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(p.max_time, 12.5f);
  EXPECT_TRUE(p.max_speed);
  EXPECT_EQ(p.mean, "normalized_helicity");
  const nlohmann::json written = to_json(s);
  EXPECT_EQ(written["implicit"]["surfaces"][1]["face"], "x+");
  EXPECT_TRUE(scene_spec_from_json(written) == s);
  EXPECT_FALSE(scene_spec_from_json(nlohmann::json::object()).implicit);
  // An edit removes it as a merge patch does.
  EXPECT_FALSE(patched_spec(s, nlohmann::json::parse(R"({"implicit": null})")).implicit);
}

// Painting from a scene file or an edit: the strokes are data, read back exactly.
TEST(ImplicitSpec, InflowTexturesAndTheirStrokesReadBack) {
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"implicit": {"surfaces": [{"box": true}],
      "inflow": [{"surface": 0, "size": [128, 64], "pattern": "checker", "color": [1, 0.5, 0], "cells": 4,
                  "strokes": [{"points": [[0.1, 0.2], [0.3, 0.4]], "radius": 0.02, "color": [0, 0, 1, 0.5], "mode": "fade", "fade": 0.8},
                              {"points": [[0.5, 0.5]], "mode": "erase"}]}]}})"));
  ASSERT_TRUE(s.implicit);
  ASSERT_EQ(s.implicit->inflow.size(), 1u);
  const InflowSpec& t = s.implicit->inflow[0];
  EXPECT_EQ(t.width, 128);
  EXPECT_EQ(t.height, 64);
  EXPECT_EQ(t.colour, glm::vec4(1.f, 0.5f, 0.f, 1.f));
  ASSERT_EQ(t.strokes.size(), 2u);
  EXPECT_EQ(t.strokes[0].mode, PaintMode::Fade);
  EXPECT_FLOAT_EQ(t.strokes[0].fade, 0.8f);
  EXPECT_EQ(t.strokes[1].mode, PaintMode::Erase);
  EXPECT_EQ(t.strokes[1].points, std::vector<glm::vec2>{glm::vec2(0.5f, 0.5f)});
  EXPECT_TRUE(scene_spec_from_json(to_json(s)) == s);
  const SceneSpec with_interval = scene_spec_from_json(nlohmann::json::parse(R"({"implicit": {"surfaces": [{"box": true}],
      "interval": {"phi": {"kind": "stripes", "surface": 3, "stripes": 6, "along": "v"}, "range": [0.2, 0.8], "iso": [0.5], "times": [1, 2.5],
                   "stripes": {"streamlines": 64, "time": 3, "width": 0.2}}}})"));
  const IntervalSpec& iv = *with_interval.implicit->interval;
  EXPECT_EQ(iv.phi.kind, PhiKind::Stripes);
  EXPECT_TRUE(iv.phi.along_v);
  EXPECT_EQ(iv.phi.stripes, 6);
  EXPECT_EQ(iv.times, (std::vector<float>{1.f, 2.5f}));
  EXPECT_EQ(iv.stripes, 64);
  EXPECT_EQ(iv.time_stripes, 3);
  EXPECT_FLOAT_EQ(iv.stripe_width, 0.2f);
  EXPECT_TRUE(scene_spec_from_json(to_json(with_interval)) == with_interval);
  // An edit that paints one more stroke (a merge patch replaces the list).
  nlohmann::json patch = to_json(s);
  patch["implicit"]["inflow"][0]["strokes"].push_back({{"points", {{0.9, 0.9}}}, {"mode", "add"}});
  const SceneSpec painted = patched_spec(s, nlohmann::json{{"implicit", patch["implicit"]}});
  EXPECT_EQ(painted.implicit->inflow[0].strokes.size(), 3u);
}

// The volume's look (§5.2-5.3): the animation table, the release age and the dual texture, read
// back exactly.
TEST(ImplicitSpec, AnimationAgeAndDualTextureReadBack) {
  const SceneSpec s = scene_spec_from_json(nlohmann::json::parse(R"({"implicit": {"surfaces": [{"box": true}],
      "inflow": [{"surface": 2, "image": "logo.png", "strokes": [{"points": [[0.5, 0.5]]}]}],
      "animation": {"table": [0, 1, 0.5], "period": 0.25, "cycles": -2}, "age": [0.5, 3],
      "detail": {"pattern": "dots", "size": 64, "cells": 6, "color": [1, 0, 0], "tiles": [2, 3], "mode": "over",
                 "animation": {"table": "saw", "period": 2}}}})"));
  const ImplicitParams& p = *s.implicit;
  EXPECT_EQ(p.inflow[0].image, "logo.png");
  ASSERT_TRUE(p.animation);
  EXPECT_EQ(p.animation->values, (std::vector<float>{0.f, 1.f, 0.5f}));
  EXPECT_FLOAT_EQ(p.animation->period, 0.25f);
  EXPECT_FLOAT_EQ(p.animation->cycles, -2.f);
  EXPECT_EQ(p.age, glm::vec2(0.5f, 3.f));
  ASSERT_TRUE(p.detail);
  EXPECT_EQ(p.detail->pattern, "dots");
  EXPECT_EQ(p.detail->cells, 6);
  EXPECT_EQ(p.detail->tiles, glm::vec2(2.f, 3.f));
  EXPECT_EQ(p.detail->mode, DetailMode::Over);
  ASSERT_TRUE(p.detail->animation);
  EXPECT_EQ(p.detail->animation->name, "saw");
  EXPECT_TRUE(scene_spec_from_json(to_json(s)) == s);
  EXPECT_EQ(scene_spec_from_json(nlohmann::json::parse(R"({"implicit": {"age": 2}})")).implicit->age, glm::vec2(2.f));
}

TEST(ImplicitSpec, ErrorsNameTheJsonPath) {
  for (const auto& [text, path, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {R"({"implicit": 3})", "/implicit", "must be an object: grid, surfaces, max_time, ..."},
           {R"({"implicit": {"surfaces": [{"id": 0, "face": "w+"}]}})", "/implicit/surfaces/0/face", "'w+' is not a face: x-, x+, y-, y+, z- or z+"},
           {R"({"implicit": {"surfaces": [{"face": "x-"}]}})", "/implicit/surfaces/0/id", "missing"},
           {R"({"implicit": {"surfaces": [{"id": 300, "face": "x-"}]}})", "/implicit/surfaces/0/id", "must be in 0..254"},
           {R"({"implicit": {"surfaces": [{"id": 1, "face": "x-", "sphere": {"centre": [0, 0, 0], "radius": 1}}]}})", "/implicit/surfaces/0",
            "needs exactly one of face, rectangle, disc, sphere, cylinder"},
           {R"({"implicit": {"surfaces": [{"box": true}, {"id": 3, "face": "x-"}]}})", "/implicit/surfaces/1/id", "3 is already another surface's id (ids are unique)"},
           {R"({"implicit": {"surfaces": [{"id": 1, "sphere": {"centre": [0, 0, 0], "radius": -1}}]}})", "/implicit/surfaces/0/sphere/radius", "must be positive"},
           {R"({"implicit": {"surfaces": [{"id": 1, "rectangle": {"origin": [0, 0, 0], "u": [1, 0, 0], "v": [2, 0, 0]}}]}})", "/implicit/surfaces/0/rectangle/v",
            "is parallel to u: the rectangle has no area"},
           {R"({"implicit": {"surfaces": [{"id": 1, "disc": {"centre": [0, 0, 0], "normal": [0, 0, 0], "radius": 1}}]}})", "/implicit/surfaces/0/disc/normal",
            "must not be zero"},
           {R"({"implicit": {"surfaces": [{"id": 1, "cylinder": {"base": [0, 0, 0], "radius": 1}}]}})", "/implicit/surfaces/0/cylinder/axis", "missing"},
           {R"({"implicit": {"grid": {"dims": 1}}})", "/implicit/grid/dims", "must be in 2..1024"},
           {R"({"implicit": {"grid": {"box": [0, 0, 0, 1, 1, 1]}}})", "/implicit/grid/box", "a grid box needs its dims"},
           {R"({"implicit": {"grid": {"dims": 8, "box": [0, 0, 0, 1, 0, 1]}}})", "/implicit/grid/box", "the lower corner must be below the upper one on every axis"},
           {R"({"implicit": {"min_step": 2, "max_step": 1}})", "/implicit/min_step", "must not exceed max_step"},
           {R"({"implicit": {"max_time": -1}})", "/implicit/max_time", "must not be negative (0: the default)"},
           {R"({"implicit": {"sufaces": []}})", "/implicit/sufaces",
            "unknown key (known: grid, surfaces, max_time, max_steps, step, min_step, max_step, tolerance, min_speed, max_speed, mean, inflow, interval, density, animation, age, detail)"},
           {R"({"implicit": {"mean": ""}})", "/implicit/mean",
            "must be a scalar's name: velocity_magnitude, vorticity_magnitude, normalized_helicity or a point array of the field file"},
           {R"({"implicit": {"mean": true}})", "/implicit/mean",
            "must be a scalar's name: velocity_magnitude, vorticity_magnitude, normalized_helicity or a point array of the field file"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"phi": {"kind": "w"}}}})", "/implicit/interval/phi/kind", "'w' is not u, v, t, disc, stripes or texture"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"phi": {"surface": 8}}}})", "/implicit/interval/phi/surface", "8 is not the id of a termination surface"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"phi": {"kind": "texture", "surface": 2}}}})", "/implicit/interval/phi/surface",
            "surface 2 has no inflow texture to take the grey level of"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"range": [0.5, 0.2]}}})", "/implicit/interval/range", "must be [lo, hi] with lo < hi"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"times": [1, -2]}}})", "/implicit/interval/times/1", "must be positive (an advection time)"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"stripes": {"streamlines": 12}}}})", "/implicit/interval/stripes/streamlines",
            "must be a power of two (each coarser mip level has half as many)"},
           {R"({"implicit": {"surfaces": [{"box": true}], "interval": {"stripes": {"width": 0.95}}}})", "/implicit/interval/stripes/width", "must be in [0.01, 0.9]"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 9}]}})", "/implicit/inflow/0/surface", "9 is not the id of a termination surface"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1}, {"surface": 1}]}})", "/implicit/inflow/1/surface",
            "surface 1 already has an inflow texture"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "pattern": "plaid"}]}})", "/implicit/inflow/0/pattern",
            "'plaid' is not an inflow pattern (clear, solid, checker, stripes_u, stripes_v, grid)"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "size": 5000}]}})", "/implicit/inflow/0/size", "must be in 1..4096"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "strokes": [{"points": [[0.5]]}]}]}})",
            "/implicit/inflow/0/strokes/0/points/0", "must be [u, v]"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "strokes": [{"points": [[0.5, 0.5]], "mode": "smear"}]}]}})",
            "/implicit/inflow/0/strokes/0/mode", "'smear' is not a painting mode: clear, add, erase or fade"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "strokes": [{"points": [[0.5, 0.5]], "color": [1, 2, 0]}]}]}})",
            "/implicit/inflow/0/strokes/0/color/1", "must be in [0, 1]"},
           {R"({"implicit": {"surfaces": [{"box": true}], "inflow": [{"surface": 1, "pattern": "grid", "image": "a.png"}]}})", "/implicit/inflow/0/image",
            "an inflow texture has a pattern or an image, not both"},
           {R"({"implicit": {"animation": {"table": "smoke"}}})", "/implicit/animation/table", "'smoke' is not an opacity table (puffs, bands, saw)"},
           {R"({"implicit": {"animation": {"table": [0.5, 1.5]}}})", "/implicit/animation/table/1", "must be in [0, 1]"},
           {R"({"implicit": {"animation": {"period": 0}}})", "/implicit/animation/period", "must be positive"},
           {R"({"implicit": {"age": [1, -2]}})", "/implicit/age/1", "must be in [0, 1e+09]"},
           {R"({"implicit": {"detail": {"pattern": "waves"}}})", "/implicit/detail/pattern", "'waves' is not a detail pattern (grid, dots)"},
           {R"({"implicit": {"detail": {"mode": "under"}}})", "/implicit/detail/mode", "'under' is not a detail mode (replace, over)"},
           {R"({"implicit": {"detail": {"size": 16, "cells": 9}}})", "/implicit/detail/cells", "must be in 1..8"},
           {R"({"implicit": {"detail": {"animation": {"cycles": "fast"}}}})", "/implicit/detail/animation/cycles", "must be a finite number"},
       }) {
    try {
      scene_spec_from_json(nlohmann::json::parse(text));
      ADD_FAILURE() << text << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path, path) << text;
      EXPECT_EQ(e.message, message) << text;
    }
  }
}

}  // namespace
}  // namespace fc
