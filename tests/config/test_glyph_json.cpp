#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/glyph_json.h"

namespace fc {
namespace {

void expect_config_error(const std::string& text, const std::string& path, const std::string& fragment) {
  try {
    parse_glyph_transfer_function(nlohmann::json::parse(text));
    FAIL() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path, path) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(GlyphJson, UserPolygonAndBuiltInsRoundTrip) {
  const auto tf = parse_glyph_transfer_function(nlohmann::json::parse(R"({
    "mode": "threshold",
    "stops": [
      {"value": 0, "glyph": [[1, 0, "smooth"], [0, 1, "smooth"], [-1, 0, "flat"], [0, -1, "smooth"]]},
      {"value": 1, "glyph": {"shape": "quad", "vertices": 4}}]})"));
  EXPECT_EQ(tf.mode, MorphMode::Threshold);
  EXPECT_EQ(tf.stops[0].glyph.kinds[2], VertexKind::Flat);
  EXPECT_EQ(tf.stops[1].glyph, make_quad(4));
  EXPECT_EQ(parse_glyph_transfer_function(to_json(tf)), tf);
}

TEST(GlyphJson, ErrorsNameTheJsonPath) {
  expect_config_error(R"({"stops": [{"value": 0, "glyph": [[0, 0, "flat"], [1, 0, "flat"]]}]})", "/stops/0/glyph", "at least 3");
  expect_config_error(R"({"stops": [{"value": 0, "glyph": [[0, 0, "flat"], [1, 0, "round"], [0, 1, "flat"]]}]})",
                      "/stops/0/glyph/1/2", "\"flat\" or \"smooth\"");
  expect_config_error(R"({"stops": [{"value": 0, "glyph": [[0, 0, "flat"], [2, 2, "flat"], [2, 0, "flat"], [0, 1, "flat"]]}]})",
                      "/stops/0/glyph", "self-intersecting");
  expect_config_error(R"({"stops": [{"value": 0, "glyph": {"shape": "circle", "vertices": 8}},
                                    {"value": 1, "glyph": {"shape": "quad", "vertices": 6}}]})",
                      "", "stop 1 has 6 vertices, stop 0 has 8");
  expect_config_error(R"({"stops": [{"value": 0, "glyph": {"shape": "blob", "vertices": 8}}]})", "/stops/0/glyph", "unknown shape 'blob'");
  expect_config_error(R"({"mode": "smooth", "stops": []})", "/mode", "continuous");
  expect_config_error(R"({"stops": [{"value": "x", "glyph": {"shape": "quad", "vertices": 4}}]})", "/stops/0/value", "number");
  expect_config_error(R"({"stops": [{"glyph": {"shape": "quad", "vertices": 4}, "colour": 1}]})", "/stops/0/colour", "unknown key");
}

}  // namespace
}  // namespace fc
