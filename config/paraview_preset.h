#pragma once
// ParaView's colour-map presets (the JSON its "Save as preset"/"Export" writes: a list of
// {"Name", "ColorSpace", "RGBPoints": [x, r, g, b, ...], "Points": [x, opacity, midpoint,
// sharpness, ...]}), read into a scene's colour map and opacity, and written back, so users
// bring their presets along. The points' x (any data range) is normalised to [0, 1].
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "config/scene_spec.h"
#include "core/colormap.h"

namespace fc {

struct ColormapPreset {
  std::string name;
  ColormapSpace space = ColormapSpace::Rgb;
  std::vector<float> rgb_points;  // x, r, g, b over x in [0, 1] (sRGB)
  std::vector<float> opacity_points;  // x, opacity over x in [0, 1]; empty: none in the preset
  float x_min = 0.f, x_max = 1.f;     // the data range the preset was saved with
};

// One preset object, or every preset of a list. Throws ConfigError with the JSON path (and
// `file` in the message): no RGBPoints, colour spaces other than RGB, Lab and Diverging,
// non-finite or falling x, colours outside [0, 1].
std::vector<ColormapPreset> paraview_presets_from_json(const nlohmann::json& j, const std::string& file = {});
// The presets of a file (at most 16 MiB); throws ConfigError naming the file.
std::vector<ColormapPreset> read_paraview_presets(const std::string& path);
// A list of one preset, as ParaView reads it.
nlohmann::json paraview_preset_json(const ColormapPreset& preset);

// The preset that the spec's colour map and opacity are (a named map sampled at 17 points).
ColormapPreset preset_of(const RenderSpec& render);
// The edit that gives a scene `preset`'s colours (and its opacity, when it has one, sampled at
// 64 even steps): {"render": {"colormap": name, "colormap_points", "colormap_space"[, "opacity"]}}.
nlohmann::json preset_patch(const ColormapPreset& preset);

}  // namespace fc
