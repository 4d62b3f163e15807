#pragma once
// Line filtering on the CUDA device: gpu/filter/filter_kernels.h's line_passes, one thread per
// line, then the kept lines' indices in order (cub::DeviceSelect::Flagged, order-preserving,
// so the result is the CPU's), their sizes scanned, and each per-vertex array gathered.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gpu/cuda/cuda_context.h"
#include "gpu/filter/filter_kernels.h"

namespace fc {

// The lines (of `lines`) that pass every threshold (their value pointers on the host), in order.
// Throws CudaError.
std::vector<std::uint32_t> select_lines_cuda(CudaContext& cuda, const LineThreshold* thresholds, int count, std::size_t lines);

// A per-vertex array of the input and the one it is compacted into, `components` floats a vertex.
struct VertexArrayPair {
  const float* in = nullptr;
  float* out = nullptr;
  int components = 1;
};

// The kept lines' vertices (input lines start at in_offsets, of `vertices` in all; out_offsets:
// the kept lines' scanned sizes, kept.size() + 1 of them) of every array. Throws CudaError.
void gather_kept_lines_cuda(CudaContext& cuda, const std::uint32_t* in_offsets, std::size_t vertices, const std::vector<std::uint32_t>& kept,
                            const std::uint32_t* out_offsets, const std::vector<VertexArrayPair>& arrays);

}  // namespace fc
