#pragma once
// Glyphs and glyph transfer functions in scene files.
//
// A glyph is either a user polygon, a list of [y, z, flag] with flag "flat" or "smooth":
//     [[1, 0, "smooth"], [0, 1, "smooth"], [-1, 0, "flat"], [0, -1, "smooth"]]
// or a built-in shape: {"shape": "circle" | "ellipse" | "triangle" | "quad" | "star" | "ribbon",
//     "vertices": 32, "a": 1, "b": 0.5 (ellipse), "inner": 0.5 (star), "thickness": 0.001 (ribbon)}
// A glyph transfer function:
//     {"mode": "continuous" | "instant" | "threshold", "instant": 0.5,
//      "stops": [{"value": 0, "glyph": ...}, {"value": 1, "glyph": ...}]}
// The glyphs are validated (core/glyph.h) and errors carry the JSON path.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "config/config_error.h"
#include "core/glyph.h"

namespace fc {

Glyph parse_glyph(const nlohmann::json& j, const std::string& path = "");
GlyphTransferFunction parse_glyph_transfer_function(const nlohmann::json& j, const std::string& path = "");
nlohmann::json to_json(const Glyph& g);
nlohmann::json to_json(const GlyphTransferFunction& tf);

}  // namespace fc
