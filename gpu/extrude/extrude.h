#pragma once
// Glyph extrusion (geometric-flow paper §3.2-3.5): cross-sectional glyphs, morphed by the glyph
// transfer function, placed along each line on its frame and scaled by the longitudinal kernel,
// joined by side quads, with caps closing every extruded segment. Count pass (exact vertex,
// triangle and ring budget per line vertex), exclusive scan, emit pass: every stage is one
// element per line vertex, so the output order does not depend on the backend.
#include <string>

#include "core/extrude_params.h"
#include "core/line_set.h"
#include "core/mesh.h"
#include "gpu/backend/backend.h"
#include "gpu/extrude/frames.h"

namespace fc {

// Throws std::invalid_argument naming the problem: invalid glyphs or kernels, attributes the
// line set does not have, stops of different orientation, a non-positive radius.
Mesh extrude_lines(const LineSet& lines, const ExtrudeParams& params, const Backend& backend);
// The same into `mesh`, reusing its storage: the master re-extrudes as parameters change, and
// writing into memory that is already mapped avoids a page fault every 4 KiB of output.
void extrude_lines(const LineSet& lines, const ExtrudeParams& params, const Backend& backend, Mesh& mesh);

// Ribbons as quads between adjacent vertices (§3.5): a strip of half-width radius x kernel along
// each vertex's frame normal, normals along the binormal (lit from both sides).
Mesh extrude_ribbons(const LineSet& lines, const ExtrudeParams& params, const Backend& backend);

}  // namespace fc
