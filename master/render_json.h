#pragma once
// The "render" part of a scene file:
//   {"transparency": "opaque" | "blended" | "mboit" | "exact", "moments": 4 | 6 | 8,
//    "trigonometric": false, "sigma": 150, "alpha": 0.7, "colormap": "viridis",
//    "color": [r, g, b] (a constant instead of the colormap), "roughness": 0.45,
//    "background": [r, g, b, a], "outlines": true,
//    "opacity": [0.1, 0.1, 1.0],  (transfer-function opacity over the value, focus + context)
//    "focus": "length>=1.2",      (lines that pass are drawn opaque, with outlines; the rest are
//                                  the context, drawn as the other keys say)
//    "headlight": true, "lights": [{"position": [x, y, z], "color": [r, g, b], "intensity": 1}],
//    "ao": {"voxels": 128, "distance": 20, "subdivisions": 2, "strength": 1, "coarsen": 1,
//           "opacity": [1, 0.1]},  (line AO, §6.3; opacity over occlusion: density peeling)
//    "pulse": {"mode": "up" | "down" | "triangle" | "dash", "length": 0.1, "spacing": 0.1,
//              "modulate": "opacity" | "width"},  (animated pulses along the arc length)
//    "depth_cutoff": 1.5,  (remove what is nearer the camera plane, world units)
//    "depth_opacity": [1, 0.2],  (transparent opacity over the scene's depth, near to far)
//    "lines": {"width": 2, "world_width": false, "halo": "none" | "invisible" | "opaque" | "colored",
//              "halo_ratio": 2.5, "halo_color": [r, g, b], "halo_depth": 0.02,
//              "shading": {"ambient", "diffuse", "diffuse_exponent", "specular", "shininess",
//                          "texture_size"},
//              "color_attribute": "...", "opacity_attribute": "...", "pulse_per_segment": false},
//    "color_by_depth": false}  (colour by the distance from the eye, near to far, per frame)
//      (draw the lines as texture-shaded illuminated lines with halos instead of tubes; the
//       attributes default to the extrusion's colour and glyph attributes)
// "transparency" other than "opaque" makes the tubes transparent, composited that way; sigma > 0
// makes their opacity volumetric (§4.2), else alpha is the constant opacity.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include <optional>

#include "core/scene.h"
#include "gpu/ao/line_ao.h"
#include "master/scene_pipeline.h"
#include "renderer/view.h"

namespace fc {

struct RenderSettings {
  View view;          // technique, moments, background, outlines
  Material material;  // the tubes' look
  Lighting lighting;
  std::string focus;  // a line filter, checked; empty: no focus
  std::optional<LineAoParams> ao;  // line AO to compute; its strength goes to the material
  std::optional<LineDrawing> lines;  // illuminated lines instead of tubes
};

// Applies the settings (keys left out keep their values). Throws ConfigError with the JSON path.
void apply_render_settings(const nlohmann::json& j, const std::string& path, RenderSettings& settings);

}  // namespace fc
