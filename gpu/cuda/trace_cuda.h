#pragma once
// Tracing on the CUDA device: gpu/trace/trace_kernels.h's trace_one_seed, one thread per seed,
// into slots on the device, then the kept lines gathered out of them (gpu/trace/trace.cpp
// decides which are kept, as it does for the CPU).
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/trace_params.h"
#include "core/vector_field.h"
#include "gpu/cuda/cuda_context.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

// Seeds [0, count) into device slots of `capacity` points (the seed at `mid`); per seed its
// first point, point count and ends come back into the host arrays. Throws CudaError.
void trace_seeds_cuda(CudaContext& cuda, const VectorField& field, const TraceConfig& config, Direction direction, const glm::vec3* seeds,
                      std::int64_t count, std::int64_t capacity, int mid, bool normals, std::int32_t* first, std::int32_t* points, LineEnds* ends);

// The last batch's lines that start at slot points from[l], `offsets[l + 1] - offsets[l]` long,
// copied one after the other into positions (and normals, when traced). Throws CudaError.
void gather_lines_cuda(CudaContext& cuda, const std::int64_t* from, const std::uint32_t* offsets, std::size_t lines, glm::vec3* positions,
                       glm::vec3* normals);

}  // namespace fc
