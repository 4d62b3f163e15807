#pragma once
// Line AO's step 5 on the CUDA device (gpu/ao/line_ao_kernels.h): per occupied voxel a block
// whose threads sum every stencil entry's occupied neighbour into the voxel's sets of ray bins
// (double atomics), then the shared occlusion_of_voxel for its (voxel, line) pairs. The same
// exact method as the CPU's; only the order of the sums differs.
#include <array>
#include <cstddef>
#include <cstdint>

#include "gpu/ao/line_ao_kernels.h"
#include "gpu/cuda/cuda_context.h"

namespace fc {

// Views with host pointers; `offsets`: each stencil entry's offset; `table_size`: the open
// log's table entries (0: none); `pairs`, `lines`, `groups`: the sizes of line_of_pair, the
// paths and group_first (groups + 1 entries). Into the host array out[pair]. Throws CudaError.
void occlude_cuda(CudaContext& cuda, const AoStencilView& stencil, const glm::i16vec3* offsets, const OpenLogView& open_log, std::size_t table_size,
                  const AoLinesView& lines, std::size_t pairs, std::size_t line_count, const std::uint32_t* group_first, std::size_t groups,
                  std::array<float, 6>* out);

}  // namespace fc
