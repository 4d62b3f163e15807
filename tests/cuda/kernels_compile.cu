// The element functions the CUDA backend will launch (issue 18), compiled for the device: the
// tracer's plain per-seed form and the implicit flow's per-sample advection, each as the body of
// a kernel with one thread per element; the extrusion, traveled-distance and curve-attribute
// kernel headers are parsed as device code too. CTest compiles this with nvcc where it is found
// (cuda.kernels_compile), so a kernel body that stops compiling for the GPU fails CI even on a
// machine without one; the launchers and their tests on a device come with the backend.
#include "gpu/attributes/curve_attributes_kernels.h"
#include "gpu/distance/traveled_distance_kernels.h"
#include "gpu/extrude/extrude_kernels.h"
#include "gpu/implicit/implicit_kernels.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

__global__ void trace_seeds_kernel(FieldView f, TraceConfig c, Direction direction, const glm::vec3* seeds, SlotView slots, std::int64_t count) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count) trace_one_seed(f, c, direction, seeds, slots, i);
}

__global__ void advect_samples_kernel(FieldView f, ImplicitConfig c, const TerminationSurface* surfaces, int n, const glm::vec3* positions,
                                      ImplicitSample* out, std::int64_t count) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count) out[i] = advect_sample(f, c, surfaces, n, positions[i]);
}

}  // namespace fc
