#pragma once
// The implicit flow stage (implicit-flow-volumes paper §3): for every sample of a grid (the
// field's own, or a superimposed one), the backward advection to the first termination surface,
// stored as (f, u, v, t) and a flag. One element function (gpu/implicit/implicit_kernels.h) run
// by the backend over the samples.
#include <string>
#include <vector>

#include "core/implicit_params.h"
#include "core/implicit_volume.h"
#include "core/vector_field.h"
#include "gpu/backend/backend.h"
#include "gpu/implicit/implicit_kernels.h"

namespace fc {

// Throws std::invalid_argument for bad parameters (naming them) or an invalid field. `mean_of`:
// the values of the field file's array that params.mean names, one a field sample (the caller
// reads them: master/io read_field_scalar); unused for the field's own quantities.
ImplicitVolume compute_implicit_flow(const VectorField& field, const ImplicitParams& params, const Backend& backend, const ProgressFn& progress = {},
                                     const std::vector<float>& mean_of = {});

// The parameters in world units, the time limit's default resolved (tests, benchmarks).
ImplicitConfig resolve_implicit(const VectorField& field, const ImplicitParams& params);

// The grid the samples are on: the field's own, or the superimposed one the parameters name.
SampleGrid implicit_grid(const VectorField& field, const ImplicitParams& params);

// A scalar of kPathMeanScalars on the field's grid (std::invalid_argument for another name).
std::vector<float> path_mean_scalar(const VectorField& field, const std::string& name, const Backend& backend);

// At most this many samples (each takes 10 bytes, 14 with the maximum speed).
inline constexpr std::size_t kMaxImplicitSamples = std::size_t(1) << 28;

}  // namespace fc
