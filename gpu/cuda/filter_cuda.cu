#include "gpu/cuda/filter_cuda.h"

#include <cub/device/device_select.cuh>

#include "gpu/cuda/cuda_check.h"
#include "gpu/cuda/gather_ranges.h"

namespace fc {

namespace {

// Per line: whether it passes, and its index (what the selection keeps).
__global__ void flag_lines_kernel(const LineThreshold* thresholds, int count, std::int64_t lines, std::uint8_t* flags, std::uint32_t* index) {
  const std::int64_t l = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (l >= lines) return;
  flags[l] = line_passes(thresholds, count, l);
  index[l] = std::uint32_t(l);
}

__global__ void range_starts_kernel(const std::uint32_t* kept, const std::uint32_t* in_offsets, std::int64_t count, std::int64_t* from) {
  const std::int64_t l = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (l < count) from[l] = in_offsets[kept[l]];
}

}  // namespace

std::vector<std::uint32_t> select_lines_cuda(CudaContext& cuda, const LineThreshold* thresholds, int count, std::size_t lines) {
  if (lines == 0) return {};
  // The thresholds with their values on the device (one block of count x lines floats).
  float* values = device_array<float>(cuda, "filter values", std::size_t(count) * lines);
  std::vector<LineThreshold> device(thresholds, thresholds + count);
  for (int k = 0; k < count; ++k) {
    cuda_check(cudaMemcpy(values + std::size_t(k) * lines, thresholds[k].values, lines * sizeof(float), cudaMemcpyHostToDevice), "filter values");
    device[std::size_t(k)].values = values + std::size_t(k) * lines;
  }
  const LineThreshold* t = upload(cuda, "filter thresholds", device.data(), device.size());
  std::uint8_t* flags = device_array<std::uint8_t>(cuda, "filter flags", lines);
  std::uint32_t* index = device_array<std::uint32_t>(cuda, "filter line index", lines);
  flag_lines_kernel<<<blocks_for(std::int64_t(lines)), kThreadsPerBlock>>>(t, count, std::int64_t(lines), flags, index);
  cuda_check_kernel("the filter kernel");
  std::uint32_t* kept = device_array<std::uint32_t>(cuda, "filter kept", lines);
  std::uint32_t* kept_count = device_array<std::uint32_t>(cuda, "filter kept count", 1);
  std::size_t bytes = 0;
  cuda_check(cub::DeviceSelect::Flagged(nullptr, bytes, index, flags, kept, kept_count, std::int64_t(lines)), "selecting the kept lines");
  cuda_check(cub::DeviceSelect::Flagged(cuda.buffer("filter select scratch", bytes), bytes, index, flags, kept, kept_count, std::int64_t(lines)),
             "selecting the kept lines");
  std::uint32_t n = 0;
  download(&n, kept_count, 1, "filter: copying the kept count back");
  std::vector<std::uint32_t> out(n);
  download(out.data(), kept, n, "filter: copying the kept lines back");
  return out;
}

void gather_kept_lines_cuda(CudaContext& cuda, const std::uint32_t* in_offsets, std::size_t vertices, const std::vector<std::uint32_t>& kept,
                            const std::uint32_t* out_offsets, const std::vector<VertexArrayPair>& arrays) {
  const std::size_t n = kept.size();
  const std::uint32_t total = out_offsets[n];
  if (total == 0) return;
  const std::uint32_t* d_kept = upload(cuda, "filter kept", kept.data(), n);
  const std::uint32_t* d_in = upload(cuda, "filter input offsets", in_offsets, n ? std::size_t(kept.back()) + 2 : 1);
  std::int64_t* from = device_array<std::int64_t>(cuda, "filter range starts", n);
  range_starts_kernel<<<blocks_for(std::int64_t(n)), kThreadsPerBlock>>>(d_kept, d_in, std::int64_t(n), from);
  cuda_check_kernel("the filter's range starts");
  const std::uint32_t* d_out = upload(cuda, "filter output offsets", out_offsets, n + 1);
  for (const VertexArrayPair& a : arrays) {
    const std::size_t c = std::size_t(a.components);
    const float* src = upload(cuda, "filter array in", a.in, vertices * c);
    float* dst = device_array<float>(cuda, "filter array out", std::size_t(total) * c);
    gather_ranges(src, dst, a.components, from, d_out, std::int64_t(n), total, "gathering the kept lines");
    download(a.out, dst, std::size_t(total) * c, "filter: copying the kept lines back");
  }
}

}  // namespace fc
