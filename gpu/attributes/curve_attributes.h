#pragma once
// Curve attributes of integral lines (dense-lines paper §4; geometric-flow paper §5.1).
//
// Per vertex, from the line alone: arc_length, t (arc length normalized per line to [0,1]:
// with fixed-length steps this is the paper's parametric distance "proportional to the
// integration step"), curvature (eq. 3) and torsion (eq. 4, as an absolute value like the
// paper). Derivatives are finite differences with respect to arc length, non-uniform
// three-point stencils, so adaptive (RK45) and clipped steps are handled.
// Per line: length, vertex_count, curvature/torsion/segment_length min, max and mean.
//
// Per vertex, from the field: velocity_magnitude, vorticity_magnitude (|curl v|: the curl by
// central differences on the grid, interpolated trilinearly) and normalized_helicity
// (v.w / (|v||w|), in [-1,1]).
#include "core/line_set.h"
#include "core/vector_field.h"
#include "gpu/backend/backend.h"

namespace fc {

void compute_curve_attributes(LineSet& lines, const Backend& backend);
// The vorticity field (curl of v) on the same grid.
VectorField curl_field(const VectorField& field, const Backend& backend);
void compute_field_attributes(LineSet& lines, const VectorField& field, const Backend& backend,
                              const ProgressFn& progress = {});

}  // namespace fc
