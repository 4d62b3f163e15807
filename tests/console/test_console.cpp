// The operator console: every panel renders with the shipped scenes, synthetic input gives
// exactly the expected edit, the glyph canvas edits polygons (a self-intersecting one is
// refused, with its message shown), the room panel maps a wand ray to the pixel it hits, and
// ParaView presets give the colours at their points.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/paraview_preset.h"
#include "console/console.h"
#include "console/room_panel.h"
#include "core/colormap.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

const glm::ivec2 kSize{1280, 720};

ConsoleState state_of(const SceneSpec& spec) {
  ConsoleState s;
  s.spec = spec;
  s.built_spec = spec;
  auto attributes = std::make_shared<std::vector<Attribute>>();
  Attribute length{"length", {0.1f, 0.5f, 0.9f, 1.3f}, 0.1f, 1.3f};
  attributes->push_back(length);
  s.line_attributes = attributes;
  return s;
}

glm::vec2 centre(const glm::vec4& r) { return {0.5f * (r.x + r.z), 0.5f * (r.y + r.w)}; }

// Frames of synthetic input: hover at `at`, press, release; the edits they gave, merged.
struct Driver {
  Console console;
  ConsoleState state;
  std::vector<nlohmann::json> edits;
  int resets = 0, next_modes = 0, screenshots = 0;
  nlohmann::json view_settings;
  std::vector<std::string> saves, recordings;
  int stops = 0;
  ConsoleFrame step(const GuiInput& in) {
    ConsoleFrame f = console.frame(state, in, kSize, 1.f / 60.f);
    resets += f.actions.reset_view, next_modes += f.actions.next_navigation_mode, screenshots += f.actions.screenshot;
    if (f.actions.save_scene) saves.push_back(*f.actions.save_scene);
    if (f.actions.start_recording) recordings.push_back(*f.actions.start_recording);
    stops += f.actions.stop_recording;
    if (!f.actions.view_settings.is_null()) view_settings = f.actions.view_settings;
    if (!f.edit.is_null()) {
      edits.push_back(f.edit);
      state.spec = patched_spec(state.spec, f.edit);  // as the session applies it
    }
    return f;
  }
  void click(glm::vec2 at) {
    GuiInput in;
    in.mouse = at;
    step(in);
    in.buttons[0] = true;
    step(in);
    in.buttons[0] = false;
    step(in);
    step(in);  // a popup it opened lays itself out
  }
  glm::vec4 rect(const std::string& id) {
    const std::optional<glm::vec4> r = console.item_rect(id);
    EXPECT_TRUE(r.has_value()) << id;
    return r.value_or(glm::vec4(0.f));
  }
};

TEST(Console, EveryPanelRendersWithEveryShippedScene) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(FC_TEST_DATA_DIR) + "/../../config/scenes")) {
    std::ifstream in(e.path());
    const SceneSpec spec = scene_spec_from_json(nlohmann::json::parse(in));
    Console console;
    for (int p = 0; p < kConsolePanelCount; ++p) {
      console.select(ConsolePanel(p));
      const ConsoleFrame f = console.frame(state_of(spec), {}, kSize, 1.f / 60.f);
      EXPECT_TRUE(f.edit.is_null()) << e.path() << " " << kConsolePanelNames[p] << ": showing a panel edits nothing: " << f.edit.dump();
      EXPECT_GT(f.draw.vertices.size(), 200u) << e.path() << " " << kConsolePanelNames[p];
      EXPECT_FALSE(f.draw.commands.empty());
      ASSERT_TRUE(f.draw.font);
      for (std::uint32_t i : f.draw.indices) ASSERT_LT(i, f.draw.vertices.size());
      EXPECT_TRUE(console.item_rect(std::string("tab/") + kConsolePanelNames[p]).has_value());
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
}

TEST(Console, ChoosingMagmaFromTheColourMapsGivesExactlyThatEdit) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.console.select(ConsolePanel::Colour);
  d.step({});
  d.click(centre(d.rect("colormap")));  // opens the list
  d.click(centre(d.rect("colormap/magma")));
  ASSERT_EQ(d.edits.size(), 1u);
  EXPECT_EQ(d.edits[0], nlohmann::json::parse(R"({"render": {"colormap": "magma"}})"));
  EXPECT_EQ(d.state.spec.render.material.colormap, "magma");
}

// The colour range: fixed from the data's robust range as it stands, then back to the data's;
// the legend a checkbox. Each is a render-only edit of the spec.
TEST(Console, FixingTheColourRangeStartsFromTheDatasAndTheLegendIsACheckbox) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.state.color_range = {"velocity_magnitude", 0.f, 1.f, 0.125f, 0.75f};
  d.console.select(ConsolePanel::Colour);
  d.step({});
  d.click(centre(d.rect("fixed range")));
  d.click(centre(d.rect("legend")));
  d.click(centre(d.rect("fixed range")));
  ASSERT_EQ(d.edits.size(), 3u);
  EXPECT_EQ(d.edits[0], nlohmann::json::parse(R"({"render": {"range": [0.125, 0.75]}})"));
  EXPECT_EQ(d.edits[1], nlohmann::json::parse(R"({"render": {"legend": true}})"));
  EXPECT_EQ(d.edits[2], nlohmann::json::parse(R"({"render": {"range": null}})"));
  EXPECT_TRUE(d.state.spec.render.legend);
  EXPECT_FALSE(d.state.spec.render.range);
}

TEST(Console, TheTransparencyComboAndACheckboxGiveTheirEdits) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.console.select(ConsolePanel::Appearance);
  d.step({});
  d.click(centre(d.rect("transparency")));
  d.click(centre(d.rect("transparency/mboit")));
  d.click(centre(d.rect("outlines")));
  ASSERT_EQ(d.edits.size(), 2u);
  EXPECT_EQ(d.edits[0], nlohmann::json::parse(R"({"render": {"transparency": "mboit"}})"));
  EXPECT_EQ(d.edits[1], nlohmann::json::parse(R"({"render": {"outlines": true}})"));
}

TEST(Console, AFilterRangeIsAnEditOfTheFilters) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.console.select(ConsolePanel::Filters);
  d.step({});
  d.click(centre(d.rect("filter/length")));
  ASSERT_EQ(d.edits.size(), 1u);
  EXPECT_EQ(d.edits[0], nlohmann::json::parse(R"({"filters": ["length>=0.1", "length<=1.3"]})"));
}

// Drags vertex `v` of the selected stop by `by` pixels; the edits it gave.
std::vector<nlohmann::json> drag_vertex(Driver& d, int v, glm::vec2 by) {
  const glm::vec2 from = centre(d.rect("glyph vertex/" + std::to_string(v)));
  GuiInput in;
  in.mouse = from;
  d.step(in);
  in.buttons[0] = true;
  d.step(in);
  for (int k = 1; k <= 4; ++k) {
    in.mouse = from + by * (float(k) / 4.f);
    d.step(in);
  }
  in.buttons[0] = false;
  d.step(in);
  return d.edits;
}

TEST(Console, DraggingAGlyphVertexGivesAValidPolygonEdit) {
  Driver d;
  d.state = state_of(SceneSpec{});  // one stop, a 16-gon
  d.console.select(ConsolePanel::Glyphs);
  d.step({});
  const glm::vec4 canvas = d.rect("glyph canvas");
  const float scale = 2.8f / (canvas.z - canvas.x);  // glyph units per pixel
  const glm::vec2 before = d.state.spec.extrusion.params.glyphs.stops[0].glyph.points[0];
  drag_vertex(d, 0, {20.f, 0.f});
  ASSERT_FALSE(d.edits.empty());
  for (const nlohmann::json& e : d.edits) {
    EXPECT_EQ(e.size(), 1u);
    EXPECT_TRUE(e.contains("extrusion")) << e.dump();
    EXPECT_NO_THROW(validate(patched_spec(SceneSpec{}, e))) << e.dump();
  }
  const glm::vec2 after = d.state.spec.extrusion.params.glyphs.stops[0].glyph.points[0];
  EXPECT_NEAR(after.x - before.x, 20.f * scale, 2.f * scale);  // the vertex follows the mouse
  EXPECT_NEAR(after.y, before.y, 2.f * scale);
}

TEST(Console, ASelfIntersectingPolygonIsRefusedWithItsMessageShown) {
  Driver d;
  d.state = state_of(scene_spec_from_json(nlohmann::json::parse(
      R"({"extrusion": {"glyphs": {"stops": [{"value": 0, "glyph": [[1, 1, "flat"], [-1, 1, "flat"], [-1, -1, "flat"], [1, -1, "flat"]]}]}}})")));
  d.console.select(ConsolePanel::Glyphs);
  d.step({});
  const glm::vec4 canvas = d.rect("glyph canvas");
  const float px = (canvas.z - canvas.x) / 2.8f;  // pixels per glyph unit
  // Vertex 0 from (1, 1) to (-1.3, -0.5): the edges 3-0 and 1-2 cross.
  const glm::vec2 from = centre(d.rect("glyph vertex/0"));
  GuiInput in;
  in.mouse = from;
  d.console.frame(d.state, in, kSize, 1.f / 60.f);
  in.buttons[0] = true;
  d.console.frame(d.state, in, kSize, 1.f / 60.f);
  in.mouse = from + glm::vec2(-2.3f * px, 1.5f * px);
  const ConsoleFrame f = d.console.frame(d.state, in, kSize, 1.f / 60.f);
  ASSERT_FALSE(f.edit.is_null());
  // The session refuses it (patched_spec validates, as Session::edit does) and the console
  // shows why.
  try {
    patched_spec(d.state.spec, f.edit);
    FAIL() << "a self-intersecting polygon was accepted: " << f.edit.dump();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cross"), std::string::npos) << e.what();
    d.console.show_outcome({{"status", "refused"}, {"path", e.path}, {"error", e.message}});
  }
  ASSERT_FALSE(d.console.log().empty());
  EXPECT_NE(d.console.log().back().find("refused: /extrusion/glyphs"), std::string::npos) << d.console.log().back();
  // Refused, the spec did not change: the canvas shows the square again.
  in.buttons[0] = false;
  d.console.frame(d.state, in, kSize, 1.f / 60.f);
  EXPECT_EQ(d.state.spec.extrusion.params.glyphs.stops[0].glyph.points[0], glm::vec2(1.f, 1.f));
}

TEST(Console, CancelWhileRebuildingGoesBackToTheBuiltSpec) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.state.built_spec = d.state.spec;
  d.state.spec.seeding.count = 5000;
  d.state.rebuilding = true;
  d.state.progress_stage = "trace";
  d.state.progress_done = 10, d.state.progress_total = 100;
  d.step({});
  d.click(centre(d.rect("Cancel")));
  ASSERT_EQ(d.edits.size(), 1u);
  EXPECT_EQ(d.edits[0], nlohmann::json::parse(R"({"seeding": {"count": 1000}})"));
}

TEST(Console, OnlyOneEditPerFrameWhateverChanged) {
  // Dragging the opacity curve sends at most one edit per frame, each the whole curve.
  Driver d;
  SceneSpec spec;
  spec.render.material.opacity_map = {0.2f, 0.2f, 0.2f};
  d.state = state_of(spec);
  d.console.select(ConsolePanel::Colour);
  d.step({});
  const glm::vec4 curve = d.rect("opacity curve");
  GuiInput in;
  in.mouse = {curve.z - 1.f, 0.5f * (curve.y + curve.w)};
  d.step(in);
  in.buttons[0] = true;
  d.step(in);
  in.mouse.y = curve.y + 0.25f * (curve.w - curve.y);
  d.step(in);
  in.buttons[0] = false;
  d.step(in);
  ASSERT_FALSE(d.edits.empty());
  EXPECT_LE(d.edits.size(), 3u);
  EXPECT_NEAR(d.state.spec.render.material.opacity_map[2], 0.75f, 0.03f);
  EXPECT_FLOAT_EQ(d.state.spec.render.material.opacity_map[0], 0.2f);
}

TEST(Console, TheViewPanelsButtonsAreRequestsNotEdits) {
  Driver d;
  d.state = state_of(SceneSpec{});
  d.state.scene_file = "saved.json";
  d.console.select(ConsolePanel::View);
  d.step({});
  d.click(centre(d.rect("Reset view")));
  d.click(centre(d.rect("Next navigation mode")));
  d.click(centre(d.rect("Save")));
  EXPECT_TRUE(d.edits.empty());
  EXPECT_EQ(d.resets, 1);
  EXPECT_EQ(d.next_modes, 1);
  EXPECT_EQ(d.saves, std::vector<std::string>{"saved.json"});
  d.click(centre(d.rect("stereo preview")));
  d.click(centre(d.rect("stereo preview/anaglyph")));
  EXPECT_EQ(d.view_settings, nlohmann::json::parse(R"({"stereo": "anaglyph"})"));  // the display's, not an edit of the scene
  EXPECT_TRUE(d.edits.empty());
  // Recording: Record asks the session to start; once it records, the button stops it.
  EXPECT_FALSE(d.console.item_rect("Stop recording"));
  d.click(centre(d.rect("Record")));
  EXPECT_EQ(d.recordings, std::vector<std::string>{"recording.jsonl"});
  d.state.recording = "recording.jsonl";
  d.state.recording_from = 600;
  d.step({});
  EXPECT_FALSE(d.console.item_rect("Record"));
  d.click(centre(d.rect("Stop recording")));
  EXPECT_EQ(d.stops, 1);
  EXPECT_EQ(d.recordings.size(), 1u);
  EXPECT_TRUE(d.edits.empty());
}

TEST(Console, DraggingTheRakesHandleInTheViewMovesItsEndInTheScreensPlane) {
  Driver d;
  d.state = state_of(scene_spec_from_json(nlohmann::json::parse(R"({"seeding": {"placement": "line", "rake": [0.2, 0.5, 0.5, 0.8, 0.5, 0.5]}})")));
  // The view: looking down -z at the unit box, x across 800 pixels from x = 480 of the console's area.
  d.state.clip_from_world = glm::ortho(0.f, 1.f, 0.f, 1.f, -2.f, 2.f);
  d.state.viewport = {480.f, 0.f, 800.f, 720.f};
  d.console.select(ConsolePanel::Seeds);
  d.step({});
  const glm::vec2 from = centre(d.rect("seed handle/1"));
  EXPECT_NEAR(from.x, 480.f + 0.8f * 800.f, 0.5f);
  EXPECT_NEAR(from.y, 360.f, 0.5f);
  GuiInput in;
  in.mouse = from;
  d.step(in);
  in.buttons[0] = true;
  d.step(in);
  in.mouse = from + glm::vec2(-80.f, -72.f);  // 0.1 left, 0.1 up
  d.step(in);
  in.buttons[0] = false;
  d.step(in);
  ASSERT_FALSE(d.edits.empty());
  const std::array<float, 6> rake = d.state.spec.seeding.rake.value();
  EXPECT_NEAR(rake[3], 0.7f, 1e-4f);
  EXPECT_NEAR(rake[4], 0.6f, 1e-4f);
  EXPECT_NEAR(rake[5], 0.5f, 1e-4f);  // at its depth
  EXPECT_FLOAT_EQ(rake[0], 0.2f);     // the other end stays
  for (const nlohmann::json& e : d.edits) EXPECT_EQ(e.begin().key(), "seeding") << e.dump();
}

// Painting in the view (§5.1): the brush's stroke lands at the (u, v) the ray through the mouse
// meets on the chosen surface, grows while the mouse drags, and is an edit of the inflow list.
TEST(Console, DraggingThePaintBrushOverAFacePaintsAStrokeAtItsUv) {
  Driver d;
  d.state = state_of(scene_spec_from_json(nlohmann::json::parse(R"({"implicit": {"surfaces": [{"box": true}]}})")));
  d.state.clip_from_world = glm::ortho(0.f, 1.f, 0.f, 1.f, -2.f, 2.f);  // down -z at the unit box
  d.state.viewport = {480.f, 0.f, 800.f, 720.f};
  d.console.select(ConsolePanel::Volume);
  d.step({});
  d.click(centre(d.rect("surface")));
  d.click(centre(d.rect("surface/4 (z-)")));
  d.click(centre(d.rect("paint in the view")));
  const std::size_t before = d.edits.size();
  auto screen = [](glm::vec2 uv) { return glm::vec2(480.f + uv.x * 800.f, (1.f - uv.y) * 720.f); };
  GuiInput in;
  in.mouse = screen({0.25f, 0.25f});
  d.step(in);
  in.buttons[0] = true;
  EXPECT_TRUE(d.step(in).wants_mouse);  // the brush's, not the navigation's
  for (float u = 0.3f; u <= 0.5f + 1e-4f; u += 0.05f) {
    in.mouse = screen({u, 0.25f});
    d.step(in);
  }
  in.buttons[0] = false;
  d.step(in);
  d.step(in);
  ASSERT_GT(d.edits.size(), before);
  for (std::size_t i = before; i < d.edits.size(); ++i) EXPECT_TRUE(d.edits[i].contains("implicit")) << d.edits[i].dump();
  const ImplicitParams& p = *d.state.spec.implicit;
  ASSERT_EQ(p.inflow.size(), 1u);
  EXPECT_EQ(p.inflow[0].surface, 4);
  ASSERT_EQ(p.inflow[0].strokes.size(), 1u);
  const BrushStroke& s = p.inflow[0].strokes[0];
  EXPECT_EQ(s.surface, 4);
  ASSERT_GE(s.points.size(), 3u);
  EXPECT_NEAR(s.points.front().x, 0.25f, 2e-3f);
  EXPECT_NEAR(s.points.front().y, 0.25f, 2e-3f);
  EXPECT_NEAR(s.points.back().x, 0.5f, 2e-3f);
  EXPECT_NEAR(s.points.back().y, 0.25f, 2e-3f);
  // Over the console itself the brush paints nothing.
  in.mouse = {100.f, 300.f};
  in.buttons[0] = true;
  d.step(in);
  in.buttons[0] = false;
  d.step(in);
  EXPECT_EQ(d.state.spec.implicit->inflow[0].strokes.size(), 1u);
}

TEST(RoomPanel, AWandAimedAtAPanelPointHitsItsPixel) {
  const Display display = load_display(std::string(FC_TEST_DATA_DIR) + "/../../config/displays/cave4.json");
  const RoomPanel panel = default_room_panel(display);
  // The panel faces the room, in front of the front wall, at chest height.
  EXPECT_NEAR(panel.centre.y, 1.3f, 1e-5f);
  EXPECT_GT(glm::dot(glm::cross(panel.right, panel.up), display.head.position - panel.centre), 0.f);
  // Aim from a wand held at the head at the point a quarter across and a third down.
  const glm::vec3 target = panel.centre + (0.25f - 0.5f) * panel.width * panel.right + (0.5f - 1.f / 3.f) * panel.height * panel.up;
  const glm::vec3 wand(0.2f, 1.1f, 0.3f);
  const std::optional<glm::vec2> hit = panel_hit(panel, wand, glm::normalize(target - wand));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->x, 0.25f * float(panel.pixels.x), 0.5f);
  EXPECT_NEAR(hit->y, float(panel.pixels.y) / 3.f, 0.5f);
  // Missing it, from behind it, and pointing away give nothing.
  EXPECT_FALSE(panel_hit(panel, wand, glm::normalize(target + 2.f * panel.width * panel.right - wand)));
  EXPECT_FALSE(panel_hit(panel, wand, -glm::normalize(target - wand)));
  const glm::vec3 behind = panel.centre - glm::cross(panel.right, panel.up);
  EXPECT_FALSE(panel_hit(panel, behind, glm::normalize(panel.centre - behind)));
}

TEST(RoomPanel, TheWandClicksWhereItPointsAndGrabCarriesThePanel) {
  RoomPanelControl control(RoomPanel{});
  RoomWand w;
  w.position = {0.f, 1.3f, 0.f};  // 1 m in front of the default panel, pointing at its centre
  w.pick = true;
  GuiInput in = control.update(w);
  EXPECT_NEAR(in.mouse.x, 480.f, 0.5f);
  EXPECT_NEAR(in.mouse.y, 360.f, 0.5f);
  EXPECT_TRUE(in.buttons[0]);
  // Grabbed and carried 0.5 m to the right, the panel comes along; let go, it stays.
  w.pick = false, w.grab = true;
  control.update(w);
  EXPECT_TRUE(control.grabbing());
  w.position.x += 0.5f;
  control.update(w);
  w.grab = false;
  control.update(w);
  EXPECT_FALSE(control.grabbing());
  EXPECT_NEAR(control.panel().centre.x, 0.5f, 1e-5f);
  EXPECT_NEAR(control.panel().centre.z, -1.f, 1e-5f);
}

TEST(ParaViewPreset, ImportedColoursAreExactAtThePresetsPoints) {
  // As ParaView writes it: a list, data-range x, a diverging space, an opacity curve.
  const nlohmann::json file = nlohmann::json::parse(R"([{"ColorSpace": "Diverging", "Name": "Cool to Warm", "NanColor": [1, 1, 0],
      "RGBPoints": [-2, 0.23, 0.299, 0.754, 0.5, 0.865, 0.865, 0.865, 3, 0.706, 0.016, 0.15],
      "Points": [-2, 0, 0.5, 0, 3, 1, 0.5, 0]}])");
  const std::vector<ColormapPreset> presets = paraview_presets_from_json(file);
  ASSERT_EQ(presets.size(), 1u);
  const ColormapPreset& p = presets[0];
  EXPECT_EQ(p.name, "Cool to Warm");
  EXPECT_EQ(p.space, ColormapSpace::Diverging);
  EXPECT_FLOAT_EQ(p.x_min, -2.f);
  EXPECT_FLOAT_EQ(p.x_max, 3.f);
  const SceneSpec spec = patched_spec(SceneSpec{}, preset_patch(p));
  const std::vector<float>& points = spec.render.material.colormap_points;
  ASSERT_EQ(points.size(), 12u);
  EXPECT_FLOAT_EQ(points[4], 0.5f);  // x normalised: (0.5 - -2) / 5
  // A table whose entries fall on the points: 0, 0.5, 1 of an 11-entry table.
  const std::vector<glm::vec3> table = colormap_table(points, spec.render.material.colormap_space, 11);
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 expected(srgb_to_linear(points[std::size_t(4 * k + 1)]), srgb_to_linear(points[std::size_t(4 * k + 2)]), srgb_to_linear(points[std::size_t(4 * k + 3)]));
    const glm::vec3 got = table[std::size_t(5 * k)];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f) << "point " << k;
  }
  // Between its points the map follows its own space: Msh differs from RGB there, in range.
  const glm::vec3 diverging = colormap_table(points, ColormapSpace::Diverging, 5)[1], rgb = colormap_table(points, ColormapSpace::Rgb, 5)[1];
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(diverging[c] >= 0.f && diverging[c] <= 1.f) << diverging[c];
  EXPECT_GT(glm::length(diverging - rgb), 1e-3f);
  // The opacity curve rises from 0 to 1 over the range.
  ASSERT_EQ(spec.render.material.opacity_map.size(), 64u);
  EXPECT_FLOAT_EQ(spec.render.material.opacity_map.front(), 0.f);
  EXPECT_FLOAT_EQ(spec.render.material.opacity_map.back(), 1.f);
  // Exported and read back, the map is the same.
  const ColormapPreset again = paraview_presets_from_json(paraview_preset_json(preset_of(spec.render)))[0];
  EXPECT_EQ(again.rgb_points, points);
  EXPECT_EQ(again.space, ColormapSpace::Diverging);
}

TEST(ParaViewPreset, BadPresetsAreRefusedWithTheirPath) {
  auto error_of = [](const char* text) {
    try {
      paraview_presets_from_json(nlohmann::json::parse(text), "p.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of(R"([{"Name": "x", "IndexedColors": [1, 0, 0]}])").rfind("p.json: /0: an indexed", 0), 0u);
  EXPECT_EQ(error_of(R"({"ColorSpace": "HSV", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]})").rfind("p.json: /ColorSpace:", 0), 0u);
  EXPECT_EQ(error_of(R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1]})").rfind("p.json: /RGBPoints:", 0), 0u);
  EXPECT_EQ(error_of(R"({"RGBPoints": [1, 0, 0, 0, 0, 1, 1, 1]})").rfind("p.json: /RGBPoints/4: the points' x must not fall", 0), 0u);
  EXPECT_EQ(error_of(R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 2, 1]})").rfind("p.json: /RGBPoints/6: must be in [0, 1]", 0), 0u);
  EXPECT_EQ(error_of("[]").rfind("p.json: /: an empty list", 0), 0u);
}

TEST(SceneSpec, ColourMapPointsAreCheckedAndSpecPatchRoundTrips) {
  try {
    scene_spec_from_json(nlohmann::json::parse(R"({"render": {"colormap_points": [0, 0, 0, 0, 0.5, 1, 1, 1]}})"));
    FAIL() << "points that end before x = 1 were accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, "/render/colormap_points");
  }
  SceneSpec a, b;
  b.render.material.colormap = "mine";
  b.render.material.colormap_points = {0, 0, 0, 0, 1, 1, 0.5f, 0};
  b.seeding.box = std::array<float, 6>{0, 0, 0, 1, 1, 1};
  b.filters = {"length>=0.5"};
  const nlohmann::json patch = spec_patch(a, b);
  EXPECT_EQ(patched_spec(a, patch), b);
  EXPECT_EQ(patched_spec(b, spec_patch(b, a)), a);  // removed keys are nulls
  EXPECT_TRUE(spec_patch(a, a).empty());
}

}  // namespace
}  // namespace fc
