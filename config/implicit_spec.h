#pragma once
// The scene file's "implicit" object (implicit-flow-volumes paper §3, §5.1): the sample grid,
// the termination surfaces and the advection bounds, as ImplicitParams (core/implicit_params.h).
//
// "implicit": {"grid": {"dims": 64 | [nx, ny, nz], "box": [x0, y0, z0, x1, y1, z1]},  (default: the field's grid)
//              "surfaces": [{"box": true},                                (the six faces, ids 0-5: x-, x+, y-, y+, z-, z+)
//                           {"id": 0, "face": "x-" | "x+" | "y-" | "y+" | "z-" | "z+"},
//                           {"id": 1, "rectangle": {"origin": [x, y, z], "u": [x, y, z], "v": [x, y, z]}},
//                           {"id": 2, "disc": {"centre": [...], "normal": [...], "radius": r}},
//                           {"id": 3, "sphere": {"centre": [...], "radius": r}},
//                           {"id": 4, "cylinder": {"base": [...], "axis": [...], "radius": r}}],
//              "max_time": 0 (flow time; 0: 4 box diagonals at the field's mean speed), "max_steps": 4000,
//              "step": 0.5, "min_step": 0.01, "max_step": 8, "tolerance": 0.001  (cells, RK45),
//              "min_speed": 1e-6, "max_speed": false  (also store the maximum speed along each path),
//              "mean": "velocity_magnitude" | "vorticity_magnitude" | "normalized_helicity" | ARRAY | null
//                (also store the time-weighted mean of that scalar along each path: one of the
//                field's own, or a one-component point array ARRAY of the field file),
//              "density": 8  (drawing the volume: opacity per unit length of opaque paint; 0: not drawn),
//              "animation": {"table": "puffs" | "bands" | "saw" | [opacities], "period": 1, "cycles": 1},
//                (§5.2: opacity over the advection time, moving `cycles` periods downstream per phase cycle)
//              "age": a | [from, to]  (release: paint only where the advection time is below the age)
//              "detail": {"pattern": "grid" | "dots", "size": 128, "cells": 4, "color": [r, g, b, a], "tiles": 4 | [u, v],
//                         "mode": "replace" | "over", "animation": {...}}  (§5.3: the dual inflow texture)
//                (core/volume_look.h; all of these, density and inflow are render-only: no stage reruns)
//              "inflow": [{"surface": 0, "size": 256 | [w, h], "pattern": "clear" | "solid" | "checker" | "stripes_u" |
//                          "stripes_v" | "grid", "image": "file.png" | "file.exr" (instead of a pattern), "color": [r, g, b, a], "cells": 8,
//                          "strokes": [{"points": [[u, v], ...], "radius": 0.05, "color": [r, g, b, a],
//                                       "mode": "clear" | "add" | "erase" | "fade", "fade": 0.9}]}]}
//                (core/inflow_texture.h: one texture per surface, its strokes applied in order),
//              "interval": {"phi": {"kind": "u" | "v" | "t" | "disc" | "stripes" | "texture", "surface": 0,
//                                   "centre": [u, v], "radius": 0.25, "stripes": 4, "along": "u" | "v"},
//                           "range": [lo, hi], "iso": [more stream surfaces' values], "times": [time surfaces],
//                           "stripes": {"streamlines": 16 (a power of two), "time": 0, "width": 0.15}}}
//                (interval volumes, stream and time surfaces: core/implicit_params.h, §6)
//
// Errors are ConfigErrors naming the JSON path; ids are unique, 0..254.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/implicit_params.h"

namespace fc {

ImplicitParams parse_implicit(const nlohmann::json& j, const std::string& path);
// Every key; "box": true is written as its six faces.
nlohmann::json implicit_json(const ImplicitParams& p);

}  // namespace fc
