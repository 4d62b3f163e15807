#include "gpu/cuda/distance_cuda.h"

#include "gpu/cuda/cuda_check.h"
#include "gpu/distance/traveled_distance_kernels.h"

namespace fc {

namespace {

__global__ void distance_kernel(const glm::vec2* points, int n, float R, int size, std::int64_t entries_per_layer, std::int64_t entries, float* out) {
  const std::int64_t k = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (k >= entries) return;
  const std::int64_t layer = k / entries_per_layer;
  float scratch[kMaxTableGlyphVertices + 2];
  out[k] = distance_entry(points + layer * n, n, R, size, k % entries_per_layer, scratch);
}

}  // namespace

void fill_distance_layers_cuda(CudaContext& cuda, const glm::vec2* points, int n, int layers, float R, int size, float* out) {
  const std::int64_t per_layer = std::int64_t(size) * size, entries = per_layer * layers;
  const glm::vec2* p = upload(cuda, "distance table shapes", points, std::size_t(n) * std::size_t(layers));
  float* d = device_array<float>(cuda, "distance tables", std::size_t(entries));
  distance_kernel<<<blocks_for(entries), kThreadsPerBlock>>>(p, n, R, size, per_layer, entries, d);
  cuda_check_kernel("the traveled-distance kernel");
  download(out, d, std::size_t(entries), "traveled-distance tables: copying them back");
}

}  // namespace fc
