#pragma once
// Traveled-distance tables on the CUDA device: gpu/distance/traveled_distance_kernels.h's
// distance_entry, one thread per table entry of every layer.
#include <glm/vec2.hpp>

#include "gpu/cuda/cuda_context.h"

namespace fc {

// `layers` tables of size x size for the shapes at points[l * n ...] (n vertices each) on the
// circle of radius R, into the host array `out` (layer after layer). Throws CudaError.
void fill_distance_layers_cuda(CudaContext& cuda, const glm::vec2* points, int n, int layers, float R, int size, float* out);

}  // namespace fc
