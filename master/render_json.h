#pragma once
// The "render" part of a scene file:
//   {"transparency": "opaque" | "blended" | "mboit", "sigma": 150, "alpha": 0.7,
//    "colormap": "viridis", "roughness": 0.45, "background": [r, g, b, a], "outlines": true,
//    "opacity": [0.1, 0.1, 1.0]}  (transfer-function opacity over the value, focus + context)
// sigma > 0 makes the opacity volumetric (§4.2); else alpha is the constant opacity.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "renderer/mesh_renderer.h"

namespace fc {

// Applies the settings onto `view` (keys left out keep its values). Throws ConfigError with the
// JSON path.
void apply_render_settings(const nlohmann::json& j, const std::string& path, View& view);

}  // namespace fc
