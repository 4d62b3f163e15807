#pragma once
// The implicit flow's backward advection on the CUDA device: gpu/implicit/implicit_kernels.h's
// advect_sample, one thread per sample, the results stored as the CPU stores them.
#include "core/vector_field.h"
#include "gpu/cuda/cuda_context.h"
#include "gpu/implicit/implicit_kernels.h"

namespace fc {

// Every sample of `grid` into the host arrays `out`. Throws CudaError.
void advect_samples_cuda(CudaContext& cuda, const VectorField& field, const ImplicitConfig& config, const TerminationSurface* surfaces, int surface_count,
                         const SampleGrid& grid, const ImplicitArrays& out);

}  // namespace fc
