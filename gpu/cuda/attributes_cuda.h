#pragma once
// Curve and field attributes on the CUDA device: gpu/attributes/curve_attributes_kernels.h's
// bodies, one thread per line (arc length, t, curvature, torsion and the per-line statistics)
// or per grid point and line vertex (the curl field, then speed, vorticity and helicity).
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/vector_field.h"
#include "gpu/attributes/curve_attributes_kernels.h"
#include "gpu/cuda/cuda_context.h"

namespace fc {

// Into the host arrays `out` (per vertex) and `stats` (per line). Throws CudaError.
void curve_attributes_cuda(CudaContext& cuda, const glm::vec3* positions, std::size_t vertices, const std::uint32_t* offsets, std::size_t lines,
                           const CurveOutputs& out, const LineStats& stats);

// Speed, vorticity magnitude and normalized helicity at each point, into the host arrays.
// Throws CudaError.
void field_attributes_cuda(CudaContext& cuda, const VectorField& field, const glm::vec3* points, std::size_t count, float* speed, float* vorticity,
                           float* helicity);

}  // namespace fc
