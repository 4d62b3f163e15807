#pragma once
// The "render" part of a scene file:
//   {"transparency": "opaque" | "blended" | "mboit" | "exact", "moments": 4 | 6 | 8,
//    "trigonometric": false, "sigma": 150, "alpha": 0.7, "colormap": "viridis",
//    "color": [r, g, b] (a constant instead of the colormap), "roughness": 0.45,
//    "background": [r, g, b, a], "outlines": true,
//    "opacity": [0.1, 0.1, 1.0],  (transfer-function opacity over the value, focus + context)
//    "focus": "length>=1.2"}      (lines that pass are drawn opaque, with outlines; the rest are
//                                  the context, drawn as the other keys say)
// "transparency" other than "opaque" makes the tubes transparent, composited that way; sigma > 0
// makes their opacity volumetric (§4.2), else alpha is the constant opacity.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/scene.h"
#include "renderer/view.h"

namespace fc {

// Applies the settings onto `view` (technique, background, outlines) and `material` (the
// tubes' look); keys left out keep their values. Throws ConfigError with the JSON path.
void apply_render_settings(const nlohmann::json& j, const std::string& path, View& view, Material& material);
// The "focus" line filter of the render settings ("" when there is none), checked.
std::string focus_filter(const nlohmann::json& j, const std::string& path);

}  // namespace fc
