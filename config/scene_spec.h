#pragma once
// The whole description of a scene as plain data (DESIGN.md, "Sessions change while they
// run"): where the lines come from, how they are seeded, traced and filtered, how they are
// extruded, and how everything is drawn. A scene file is its JSON; the command line fills one;
// an edit of a running session is a JSON merge patch on its JSON. Keys left out keep their
// defaults, so {} is the built-in tornado demo's tracing with tubes. The file format:
//
// {"comment":  "what the scene shows",
//  "data":     {"field": "tornado", "dims": [64, 64, 64], "time": 0, "array": "", "nan_as_zero": false,
//               "lines": ""},          (a line file (.vtk, .obj) instead of tracing "field")
//  "seeding":  {"placement": "random" | "line" | "plane" | "file", "count": 1000, "random_seed": 1,
//               "box": [x0, y0, z0, x1, y1, z1], "rake": [x0, y0, z0, x1, y1, z1],
//               "plane": [origin, u, v (9 numbers)], "plane_resolution": [10, 10], "file": "seeds.txt"},
//  "tracing":  {"integrator": "rk4" | "rk45", "direction": "forward" | "backward" | "both", "step": 0.25,
//               "step_unit": "cell" | "world", "tolerance": 1e-4, "min_step": 1e-3, "max_step": 1,
//               "max_steps": 1000, "max_length": 1e30, "min_speed": 1e-7,
//               "frame": "none" | "linearized" | "companion", "frame_offset": 0.05},
//  "filters":  ["length>=0.2", ...],  (per-line thresholds; every one must pass)
//  "extrusion": {"glyphs": <glyph transfer function, config/glyph_json.h>, "glyph_attribute": "velocity_magnitude",
//                "color_attribute": "", "radius": 0.01, "radius_kernel": <kernel>, "kernel_attribute": "t",
//                "opacity_kernel": <kernel>, "radius_attribute": "", "radius_scale": [0.25, 1],
//                "frames": "rmf" | "traced", "ribbons": false}
//       with <kernel> = {"shape": "constant" | "ramp" | "ramps" | "triangle", "ramps": 4, "floor": 0}
//                    or {"table": [0, 1, 0.5, ...], "floor": 0},
//  "render":   {"transparency": "opaque" | "blended" | "mboit" | "exact", "moments": 4 | 6 | 8,
//               "trigonometric": false, "sigma": 0, "alpha": 1, "colormap": "viridis",
//               "colormap_points": [x, r, g, b, ...] (a map of its own, ParaView's RGBPoints over x in [0, 1];
//               "colormap" is then its label), "colormap_space": "rgb" | "lab" | "diverging",
//               "color": [r, g, b] (a constant instead of the colormap), "roughness": 0.45,
//               "background": [r, g, b, a], "outlines": false, "guard_band": 2 (pixels; default: the outline width),
//               "opacity": [0.1, 0.1, 1.0]  (transfer-function opacity over the value),
//               "focus": "length>=1.2"  (lines that pass are drawn opaque, with outlines; the rest are the context),
//               "headlight": true, "lights": [{"position": [x, y, z], "color": [r, g, b], "intensity": 1}],
//               "ao": {"voxels": 128, "distance": 20, "subdivisions": 2, "coarsen": 1, "strength": 1,
//                      "opacity": [1, 0.1]},  (line AO, dense-lines paper §6.3; opacity over occlusion)
//               "pulse": {"mode": "up" | "down" | "triangle" | "dash", "length": 0.1, "spacing": 0.1,
//                         "modulate": "opacity" | "width"},
//               "depth_cutoff": 0, "depth_opacity": [1, 0.2] (2 to 4 values, near to far), "color_by_depth": false,
//               "range": [lo, hi]  (what the colour map and the opacity over the value span, in the attribute's
//                         units; default: the 1st to 99th percentile of the scene's values, core/value_range.h),
//               "opacity_range": [lo, hi]  (the same for the illuminated lines' opacity attribute),
//               "legend": false  (a colour bar with the attribute's name and range; where: the display's "legend"),
//               "lines": {"width": 2, "world_width": false, "halo": "none" | "invisible" | "opaque" | "colored",
//                         "halo_ratio": 2.5, "halo_color": [r, g, b], "halo_depth": 0.02,
//                         "shading": {"ambient", "diffuse", "diffuse_exponent", "specular", "shininess", "texture_size"},
//                         "color_attribute": "", "opacity_attribute": "", "pulse_per_segment": false}}}
//       ("lines" draws the lines as illuminated lines with halos instead of tubes.)
//  "implicit": {...}  (an implicit flow volume: config/implicit_spec.h)
//
// Errors are ConfigErrors naming the JSON path.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/ext/vector_int3.hpp>
#include <nlohmann/json_fwd.hpp>

#include "config/enum_names.h"
#include "core/extrude_params.h"
#include "core/illuminated_lines.h"
#include "core/implicit_params.h"
#include "core/line_ao_params.h"
#include "core/pulse.h"
#include "core/render_style.h"
#include "core/scene.h"
#include "core/trace_params.h"

namespace fc {

struct DataSpec {
  std::string field = "tornado";  // a built-in field (tornado, abc, uniform, rotation, helix) or a field file
  glm::ivec3 dims{64};            // built-in fields only
  float time = 0.f;               // tornado only
  std::string array;              // the point array of a field file (empty: its vectors)
  bool nan_as_zero = false;       // NaN vectors of a field file read as zero (else masked)
  std::string lines;              // a line file to draw instead of tracing `field`
  bool operator==(const DataSpec&) const = default;
};

struct SeedingSpec {
  SeedPlacement placement = SeedPlacement::Random;
  std::uint64_t count = 1000;     // random, line
  std::uint64_t random_seed = 1;  // random
  std::optional<std::array<float, 6>> box;   // random: a sub-box, lower and upper corner (default: the domain)
  std::optional<std::array<float, 6>> rake;  // line: from, to
  std::optional<std::array<float, 9>> plane; // plane: origin, u, v
  glm::ivec2 plane_resolution{10, 10};
  std::string file;               // file: one "x y z" per line
  bool operator==(const SeedingSpec&) const = default;
};

struct ExtrusionSpec {
  ExtrudeParams params;
  bool ribbons = false;  // ribbons between adjacent vertices instead of glyph tubes
  bool operator==(const ExtrusionSpec&) const = default;
};

struct RenderSpec {
  RenderStyle::Transparency transparency = RenderStyle::Transparency::Opaque;
  int moments = 4;
  bool trigonometric = false;
  Material material;  // its `transparent` is unused: surface_material() derives it from `transparency`
  glm::vec4 background{0.05f, 0.05f, 0.07f, 1.f};
  bool outlines = false;
  int guard_band = -1;  // pixels; -1: the outline width, rounded up, with outlines, else 0
  std::string focus;    // a line filter; empty: no focus
  Lighting lighting;
  std::optional<LineAoParams> ao;  // line AO, computed on the lines; its strength and opacity are the material's
  std::optional<Pulse> pulse;
  bool pulse_width = false;  // the pulse modulates the tubes' width instead of the opacity
  float depth_cutoff = 0.f;
  std::vector<float> depth_opacity;  // 2 to 4 values, near to far; empty: off
  bool color_by_depth = false;
  std::optional<LineDrawing> lines;  // illuminated lines instead of tubes
  bool pulse_per_segment = false;    // illuminated lines: one pulse value per segment
  std::optional<glm::vec2> range, opacity_range;  // fixed transfer-function ranges; none: the data's
  bool legend = false;
  bool operator==(const RenderSpec&) const = default;
};

struct SceneSpec {
  std::string comment;  // what the scene shows, for people
  DataSpec data;
  SeedingSpec seeding;
  TraceParams tracing;
  std::vector<std::string> filters;
  ExtrusionSpec extrusion;
  RenderSpec render;
  std::optional<ImplicitParams> implicit;  // an implicit flow volume (config/implicit_spec.h)
  bool operator==(const SceneSpec&) const = default;
};

// The spec a scene file (or a patched spec's JSON) says, keys left out at their defaults.
// Throws ConfigError with the JSON path: unknown keys, wrong types, values out of range, and
// what validate() refuses.
SceneSpec scene_spec_from_json(const nlohmann::json& j);
// `spec` with `patch` applied: a JSON merge patch (RFC 7386) on its JSON, how a running
// session is edited. Throws ConfigError with the JSON path, as scene_spec_from_json does.
SceneSpec patched_spec(const SceneSpec& spec, const nlohmann::json& patch);
// The smallest merge patch that takes `from` to `to`: changed keys only, a list replaced
// whole, a key `to` lacks set to null. patched_spec(from, spec_patch(from, to)) == to.
nlohmann::json spec_patch(const SceneSpec& from, const SceneSpec& to);
// The same for two JSON documents (objects recurse; anything else is replaced whole).
nlohmann::json merge_diff(const nlohmann::json& from, const nlohmann::json& to);
// Every key, in the form scene_spec_from_json reads (numbers as the shortest text that reads
// back to the same float): to_json of from_json of a file reads back to an equal spec.
nlohmann::json to_json(const SceneSpec& spec);
// The checks across keys: a rake for line seeding, a plane for plane seeding, a file for file
// seeding, filters and focus that parse, a known colormap, valid glyphs and kernels.
void validate(const SceneSpec& spec);

// The renderers' style that the render settings give (the guard band resolved, the depth
// opacity resampled to its four values).
RenderStyle render_style(const RenderSpec& render);
// The material of the (context) surface: transparent unless the technique is "opaque".
Material surface_material(const RenderSpec& render);

// A JSON number that prints as the shortest decimal that reads back to exactly `x`.
nlohmann::json float_json(float x);

}  // namespace fc
