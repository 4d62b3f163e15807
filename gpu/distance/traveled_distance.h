#pragma once
// Traveled-distance tables (geometric-flow paper §4.2, Fig. 5): for each pair of entry and exit
// angles (psi_in, psi_out) on a glyph's bounding circle, the length of that chord inside the
// glyph. Morphing transfer functions get a stack of tables, `intermediates` shapes between each
// pair of neighbouring stops (trilinear lookup). One element per table entry, computed on the
// backend.
#include <vector>

#include "core/distance_table.h"
#include "core/glyph.h"
#include "gpu/backend/backend.h"
#include "gpu/distance/traveled_distance_kernels.h"  // kMaxTableGlyphVertices

namespace fc {


// Length of the chord a -> b inside the polygon (even-odd rule), exact.
float chord_inside(const Glyph& g, glm::vec2 a, glm::vec2 b);

// Throws std::invalid_argument for an invalid glyph (validate), more than
// kMaxTableGlyphVertices vertices, or size < 2.
DistanceTable build_distance_table(const Glyph& glyph, int size, const Backend& backend);
DistanceTable build_distance_table(const GlyphTransferFunction& tf, int size, int intermediates,
                                   const Backend& backend);

}  // namespace fc
