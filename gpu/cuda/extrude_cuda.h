#pragma once
// Glyph extrusion on the CUDA device: the frames (gpu/extrude/frames_kernels.h, one thread per
// line), then gpu/extrude/extrude_kernels.h's count, a scan (CUB) and the emit, one thread per
// line vertex, in two calls so that the host sizes the Mesh between them.
#include <cstddef>
#include <cstdint>

#include "gpu/cuda/cuda_context.h"
#include "gpu/extrude/extrude_kernels.h"

namespace fc {

struct ExtrudeTotals {
  std::uint64_t vertices = 0, indices = 0, rings = 0;
};

// The count's result: its totals, and the device arrays the emit reads (in the context's buffers).
struct CountedExtrusion {
  ExtrudeTotals totals;
  GlyphTfView glyphs;
  ExtrudeInputs in;
  ExtrudeOffsets offsets;
  std::int64_t vertices = 0;
};

// The frames and the count and scan of `vertices` line vertices on `lines` lines, from the host
// arrays `in` (its tangent, normal and binormal pointers are not read: the frames are made on
// the device, from `traced_normals` when not null). Throws CudaError.
CountedExtrusion count_extrusion_cuda(CudaContext& cuda, const GlyphTfView& glyphs, const ExtrudeInputs& in, const glm::vec3* traced_normals,
                                      std::size_t vertices, std::size_t lines);

// The emit of that count into the host arrays `out`, sized for its totals. Throws CudaError.
void emit_extrusion_cuda(CudaContext& cuda, const CountedExtrusion& counted, const MeshArrays& out);

}  // namespace fc
