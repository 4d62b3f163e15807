#pragma once
// Integral-line tracing (geometric-flow paper §3.1): particles advected through a vector field
// with RK4 (fixed step) or Dormand-Prince RK45 (adaptive), forward, backward or both, with an
// optional companion particle for the ribbon frame [Tel07].
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "core/line_set.h"
#include "core/vector_field.h"
#include "gpu/backend/backend.h"
#include "core/trace_params.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

struct TraceResult {
  LineSet lines;                      // positions (+ normals when frames are tracked)
  std::vector<std::uint32_t> seed_of_line;  // index into the seeds, per line
  std::vector<LineEnds> ends;         // why each line starts and ends where it does
  std::size_t seeds_outside = 0;      // seeds outside the domain (no line)
  std::size_t seeds_stationary = 0;   // seeds whose line has a single vertex (dropped)
};

// Traces one line per seed. Lines with fewer than two vertices are dropped (seed_of_line tells
// which seed each kept line came from). Throws std::invalid_argument for bad parameters or an
// invalid field. Per-vertex attributes are computed separately (compute_curve_attributes).
// `form`: the CPU's lockstep lanes, or the plain per-seed form a GPU thread runs (the same lines).
TraceResult trace_lines(const VectorField& field, const std::vector<glm::vec3>& seeds,
                        const TraceParams& params, const Backend& backend,
                        const ProgressFn& progress = {}, TraceForm form = TraceForm::Lanes);

}  // namespace fc
