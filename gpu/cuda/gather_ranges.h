#pragma once
// Compaction's write step on the CUDA device: ranges of a per-vertex array (`components` floats
// a vertex) copied one after the other, one thread per float written. Tracing gathers its kept
// lines out of the slots with it, filtering the kept lines' vertex arrays.
#include <cstdint>

#include "gpu/cuda/cuda_check.h"

namespace fc {

// Range l starts at vertex from[l] of src and is offsets[l + 1] - offsets[l] vertices long; it
// goes to vertex offsets[l] of dst. offsets and from are on the device, `ranges` of them.
__global__ inline void gather_ranges_kernel(const float* src, float* dst, int components, const std::int64_t* from, const std::uint32_t* offsets,
                                            std::int64_t ranges, std::int64_t floats) {
  const std::int64_t k = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (k >= floats) return;
  const std::uint32_t vertex = std::uint32_t(k / components);
  std::int64_t lo = 0, hi = ranges;  // offsets[lo] <= vertex < offsets[hi]
  while (hi - lo > 1) {
    const std::int64_t mid = (lo + hi) / 2;
    if (offsets[mid] <= vertex) lo = mid;
    else hi = mid;
  }
  dst[k] = src[(from[lo] + (vertex - offsets[lo])) * components + k % components];
}

// Launches it for `total` vertices (offsets[ranges]); throws CudaError naming `what`.
inline void gather_ranges(const float* src, float* dst, int components, const std::int64_t* from, const std::uint32_t* offsets, std::int64_t ranges,
                          std::uint32_t total, const char* what) {
  const std::int64_t floats = std::int64_t(total) * components;
  if (floats == 0) return;
  gather_ranges_kernel<<<blocks_for(floats), kThreadsPerBlock>>>(src, dst, components, from, offsets, ranges, floats);
  cuda_check_kernel(what);
}

}  // namespace fc
