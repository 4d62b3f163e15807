#pragma once
// The dense-lines paper's selections on curve properties (§5, §7.2), as per-vertex attributes a
// transfer function reads: vortex cores are where torsion is high and curvature low (Fig. 6),
// turbulence where curvature is high on short lines (Fig. 7); each also inverted. Curvature,
// torsion and length are heavy-tailed, so each enters by its percentile rank, not its range.
#include "core/line_set.h"
#include "gpu/backend/backend.h"

namespace fc {

// Adds vertex attributes vortex_core, turbulence, not_vortex_core and not_turbulence, in [0, 1],
// from torsion and curvature averaged over 9 vertices along each line, and torsion_rank (that
// torsion's rank: the paper's Fig. 6 colours by it). Needs curvature, torsion (vertex) and
// length (line): compute_curve_attributes first.
void compute_feature_selections(LineSet& lines, const Backend& backend);

// Each value's percentile rank in [0, 1] (ties share the lower rank; NaN ranks 0).
std::vector<float> percentile_ranks(const std::vector<float>& values);

}  // namespace fc
