#pragma once
// The "extrusion" part of a scene file, parsed into ExtrudeParams:
//   {"glyphs": <glyph transfer function, config/glyph_json.h>, "glyph_attribute": "velocity_magnitude",
//    "radius": 0.004, "radius_kernel": <kernel>, "kernel_attribute": "t", "opacity_kernel": <kernel>,
//    "radius_attribute": "vorticity_magnitude", "radius_scale": [0.25, 1], "frames": "rmf" | "traced",
//    "ribbons": false}
// with <kernel> = {"shape": "constant" | "ramp" | "ramps" | "triangle", "ramps": 4, "floor": 0}
//              or {"table": [0, 1, 0.5, ...], "floor": 0}.
// Errors are ConfigErrors with the JSON path.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "gpu/extrude/extrude.h"

namespace fc {

struct ExtrusionConfig {
  ExtrudeParams params;
  bool ribbons = false;  // extrude_ribbons instead of extrude_lines
};

LongitudinalKernel parse_longitudinal_kernel(const nlohmann::json& j, const std::string& path);
ExtrusionConfig parse_extrusion(const nlohmann::json& j, const std::string& path = "");

}  // namespace fc
