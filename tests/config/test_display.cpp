#include <filesystem>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/display.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

const std::filesystem::path kDisplays = std::filesystem::path(FC_TEST_DATA_DIR) / "../../config/displays";

TEST(DisplayFiles, EveryShippedDisplayParses) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDisplays)) {
    SCOPED_TRACE(e.path().string());
    const Display d = load_display(e.path().string());
    EXPECT_FALSE(d.screens.empty());
    EXPECT_FALSE(d.windows.empty());
    ++n;
  }
  EXPECT_GE(n, 5);
  const Display cave = load_display((kDisplays / "cave4.json").string());
  ASSERT_EQ(cave.screens.size(), 4u);
  EXPECT_EQ(cave.stereo.mode, StereoMode::QuadBuffer);
  for (const Screen& s : cave.screens) {  // every wall faces the cube's centre
    const glm::vec3 centre(0.f, 1.5f, 0.f);
    EXPECT_GT(glm::dot(centre - s.bottom_left, s.normal()), 1.4f) << s.name;
    EXPECT_FLOAT_EQ(s.width(), 3.f);
    EXPECT_FLOAT_EQ(s.height(), 3.f);
  }
}

TEST(DisplayFiles, WallGeneratorLaysOutTilesWithBezels) {
  const Display d = load_display((kDisplays / "wall3x2.json").string());
  ASSERT_TRUE(d.wall);
  ASSERT_EQ(d.screens.size(), 6u);
  ASSERT_EQ(d.windows.size(), 6u);
  // Tile (0, 1): one tile and two bezels (its left neighbour's right and its own left) in.
  const Screen& s = d.screens[1];
  EXPECT_EQ(s.name, "tile_0_1");
  EXPECT_NEAR(s.bottom_left.x, -1.83f + 1.2f + 0.01f + 0.01f + 0.01f, 1e-5f);
  EXPECT_NEAR(s.bottom_left.y, 1.0f + 0.01f, 1e-5f);
  EXPECT_NEAR(s.width(), 1.2f, 1e-5f);
  EXPECT_EQ(d.windows[1].size, glm::ivec2(1920, 1080));
  EXPECT_EQ(d.windows[5].node, 2);
  EXPECT_EQ(d.windows[0].node, 0);
  // Bezel compensation off: the tiles abut, as if the bezels were not there.
  WallLayout w = *d.wall;
  w.bezel_compensation = false;
  const std::vector<Screen> flat = wall_screens(w);
  EXPECT_NEAR(flat[1].bottom_left.x, -1.83f + 1.2f, 1e-5f);
  EXPECT_NEAR(flat[1].bottom_left.y, 1.0f, 1e-5f);
  // The shift between the two is exactly the bezels: two for column 1, one for row 1.
  EXPECT_NEAR(s.bottom_left.x - flat[1].bottom_left.x, 3 * 0.01f, 1e-5f);
  EXPECT_NEAR(d.screens[4].bottom_left.y - wall_screens(w)[4].bottom_left.y, 3 * 0.01f, 1e-5f);
}

void expect_error(const std::string& text, const std::string& path, const std::string& fragment = {}) {
  try {
    parse_display(nlohmann::json::parse(text));
    FAIL() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, path) << e.what();
    if (!fragment.empty()) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

// The legend goes to the corner of the screen the display names; a wall's by default.
TEST(DisplayFiles, TheLegendIsOnTheScreenTheDisplayNames) {
  const Display cave = load_display((kDisplays / "cave4.json").string());
  EXPECT_EQ(cave.screens[std::size_t(cave.legend.screen)].name, "front");
  EXPECT_EQ(cave.legend.corner, RenderStyle::Corner::BottomRight);
  const Display wall = load_display((kDisplays / "wall3x2.json").string());
  EXPECT_EQ(wall.legend.screen, kLegendOnWall);
  nlohmann::json j = nlohmann::json::parse(R"({"screens": {"front": {"bottom_left": [0, 0, 0], "bottom_right": [1, 0, 0], "top_left": [0, 1, 0]},
      "floor": {"bottom_left": [0, 0, 1], "bottom_right": [1, 0, 1], "top_left": [0, 0, 0]}},
      "windows": [{"channels": [{"screen": "front"}, {"screen": "floor"}]}], "legend": {"screen": "floor", "corner": "top_left"}})");
  const Display d = parse_display(j);
  EXPECT_EQ(d.screens[std::size_t(d.legend.screen)].name, "floor");
  EXPECT_EQ(d.legend.corner, RenderStyle::Corner::TopLeft);
}

TEST(DisplayFiles, EveryInvalidConfigNamesItsJsonPath) {
  const std::string screen = R"("s": {"bottom_left": [0, 0, 0], "bottom_right": [1, 0, 0], "top_left": [0, 1, 0]})";
  const std::string window = R"("windows": [{"channels": [{"screen": "s"}]}])";
  expect_error(R"({"screens": {"front": {"bottom_left": [0, 0, 0], "bottom_right": [1, 0, 0], "top_left": [0, 1]}}, )" + window + "}",
               "/screens/front/top_left", "expected 3 numbers");
  expect_error(R"({"screens": {"s": {"bottom_left": [0, 0, 0], "bottom_right": [0, 0, 0], "top_left": [0, 1, 0]}}, )" + window + "}",
               "/screens/s/bottom_right", "no width");
  expect_error(R"({"screens": {"s": {"bottom_left": [0, 0, 0], "bottom_right": [1, 0, 0], "top_left": [0.2, 1, 0]}}, )" + window + "}",
               "/screens/s", "not orthogonal");
  expect_error(R"({"screens": {"s": {"bottom_left": [0, 0, 0], "bottom_right": [1, 0, 0]}}, )" + window + "}", "/screens/s/top_left", "missing");
  expect_error("{\"screens\": {" + screen + "}}", "/windows", "missing");
  expect_error("{\"screens\": {" + screen + R"(}, "windows": [{"channels": [{"screen": "t"}]}]})", "/windows/0/channels/0/screen", "have: s");
  expect_error("{\"screens\": {" + screen + R"(}, "windows": [{"channels": []}]})", "/windows/0/channels");
  expect_error("{\"screens\": {" + screen + R"(}, "windows": [{"size": [100, 100], "channels": [{"screen": "s", "viewport": [50, 0, 60, 10]}]}]})",
               "/windows/0/channels/0/viewport", "inside");
  expect_error("{\"screens\": {" + screen + R"(}, "windows": [{"channels": [{"screen": "s", "eye": "both"}]}]})", "/windows/0/channels/0/eye");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "stereo": {"mode": "interlaced"}})", "/stereo/mode");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "stereo": {"eye_separation": -1}})", "/stereo/eye_separation");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "head": {"orientation": [0, 0, 0, 0]}})", "/head/orientation");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "heads": {}})", "/heads", "unknown key");
  expect_error(R"({"wall": {"rows": 0}})", "/wall/rows");
  expect_error(R"({"wall": {"tile_size": [1, -1]}})", "/wall/tile_size");
  expect_error(R"({"wall": {"right": [1, 0, 0], "up": [1, 1, 0]}})", "/wall/up", "orthogonal");
  expect_error(R"({"wall": {"bezel": [0.01, 0.01]}})", "/wall/bezel");
  expect_error(R"({})", "/screens", "no screens");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "legend": {"screen": "front"}})", "/legend/screen", "have: s");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "legend": {"screen": "wall"}})", "/legend/screen", "needs a \"wall\"");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "legend": {"corner": "middle"}})", "/legend/corner", "\"bottom_right\"");
  expect_error("{\"screens\": {" + screen + "}, " + window + R"(, "legend": {"where": 1}})", "/legend/where", "unknown key");
  // The file name comes first when loading from a file.
  const auto path = test::scratch_dir() / "bad_display.json";
  std::filesystem::remove(path);
  try {
    load_display(path.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_display.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
