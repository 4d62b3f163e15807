#include "gpu/cuda/line_ao_cuda.h"

#include <algorithm>

#include "gpu/cuda/cuda_check.h"

namespace fc {

namespace {

// Each block's working arrays, block after block.
struct ScratchPool {
  double* set_log;
  double *bin_log, *bin_open, *set_delta, *bin_delta;
  std::uint32_t *own_passes, *touched_entry, *touched_all;
  std::uint16_t *changed_sets, *changed_bins;
  std::uint8_t *set_changed, *bin_changed;
  FC_HOST_DEVICE AoScratch of(std::uint32_t block, const AoStencilView& st) const {
    const std::size_t sets = st.set_count, bins = st.bin_count, entries = st.entry_count;
    return {bin_log + block * bins,           bin_open + block * bins,        set_delta + block * sets,     bin_delta + block * bins,
            own_passes + block * entries,     touched_entry + block * entries, touched_all + block * entries, changed_sets + block * sets,
            changed_bins + block * bins,      set_changed + block * sets,     bin_changed + block * bins};
  }
};

__global__ void occlude_kernel(AoStencilView st, const glm::i16vec3* offsets, OpenLogView log, AoLinesView lines, const std::uint32_t* group_first,
                               std::int64_t groups, ScratchPool pool, bool shared_sets, std::array<float, 6>* out) {
  // The sums per set in shared memory where they fit (the atomics then stay on the chip).
  extern __shared__ double shared_set_log[];
  double* set_log = shared_sets ? shared_set_log : pool.set_log + std::size_t(blockIdx.x) * st.set_count;
  const AoScratch scratch = pool.of(blockIdx.x, st);
  for (std::int64_t k = blockIdx.x; k < groups; k += gridDim.x) {
    const std::uint32_t g0 = group_first[k], g1 = group_first[k + 1];
    const glm::ivec3 c(lines.voxel_of_pair[g0]);
    for (std::uint32_t s = threadIdx.x; s < st.set_count; s += blockDim.x) set_log[s] = 0.0;
    __syncthreads();
    for (std::uint32_t e = threadIdx.x; e < st.entry_count; e += blockDim.x) {
      double value;
      if (entry_log(st, offsets, log, lines, c, e, value)) atomicAdd(&set_log[st.bin_set[e]], value);
    }
    __syncthreads();
    if (threadIdx.x == 0) occlusion_of_voxel(st, log, lines, c, g0, g1, set_log, scratch, out);
    __syncthreads();
  }
}

template <class T>
T* zeroed(CudaContext& cuda, const char* name, std::size_t count) {
  T* p = device_array<T>(cuda, name, count);
  cuda_check(cudaMemset(p, 0, (count ? count : 1) * sizeof(T)), name);
  return p;
}

}  // namespace

void occlude_cuda(CudaContext& cuda, const AoStencilView& host_stencil, const glm::i16vec3* offsets, const OpenLogView& open_log, std::size_t table_size,
                  const AoLinesView& host_lines, std::size_t pairs, std::size_t line_count, const std::uint32_t* group_first, std::size_t groups,
                  std::array<float, 6>* out) {
  if (groups == 0) return;
  AoStencilView st = host_stencil;
  const std::size_t rows = std::size_t(2 * st.reach + 1) * std::size_t(2 * st.reach + 1);
  st.row_reach = upload(cuda, "ao row reach", host_stencil.row_reach, rows);
  st.row_base = upload(cuda, "ao row base", host_stencil.row_base, rows);
  st.squared = upload(cuda, "ao squared", host_stencil.squared, st.entry_count);
  st.bin_set = upload(cuda, "ao bin set", host_stencil.bin_set, st.entry_count);
  st.set_first = upload(cuda, "ao set first", host_stencil.set_first, st.set_count + 1);
  st.set_bins = upload(cuda, "ao set bins", host_stencil.set_bins, host_stencil.set_first[st.set_count]);
  st.bin_first = upload(cuda, "ao bin first", host_stencil.bin_first, st.bin_count + 1);
  st.bin_sets = upload(cuda, "ao bin sets", host_stencil.bin_sets, host_stencil.bin_first[st.bin_count]);
  st.hemisphere_of = upload(cuda, "ao hemisphere of bin", host_stencil.hemisphere_of, st.bin_count);
  const glm::i16vec3* d_offsets = upload(cuda, "ao entry offsets", offsets, st.entry_count);
  OpenLogView log = open_log;
  log.table = table_size ? upload(cuda, "ao open log table", open_log.table, table_size) : nullptr;
  AoLinesView lines = host_lines;
  const std::size_t voxels = std::size_t(lines.size) * std::size_t(lines.size) * std::size_t(lines.size);
  lines.voxel_of_pair = upload(cuda, "ao voxel of pair", host_lines.voxel_of_pair, pairs);
  lines.line_of_pair = upload(cuda, "ao line of pair", host_lines.line_of_pair, pairs);
  lines.path_first = upload(cuda, "ao path first", host_lines.path_first, line_count + 1);
  lines.path = upload(cuda, "ao path", host_lines.path, host_lines.path_first[line_count]);
  lines.counts = upload(cuda, "ao counts", host_lines.counts, voxels);
  const std::uint32_t* d_groups = upload(cuda, "ao group first", group_first, groups + 1);

  // As many blocks as keep the device busy, each looping over voxels with its own scratch.
  const unsigned blocks = unsigned(std::min<std::size_t>(groups, 1024));
  const std::size_t sets = st.set_count, bins = st.bin_count, entries = st.entry_count;
  ScratchPool pool;
  pool.set_log = device_array<double>(cuda, "ao set log", blocks * sets);  // where they do not fit shared memory
  pool.bin_log = device_array<double>(cuda, "ao bin log", blocks * bins);
  pool.bin_open = device_array<double>(cuda, "ao bin open", blocks * bins);
  pool.set_delta = zeroed<double>(cuda, "ao set delta", blocks * sets);
  pool.bin_delta = zeroed<double>(cuda, "ao bin delta", blocks * bins);
  pool.own_passes = zeroed<std::uint32_t>(cuda, "ao own passes", blocks * entries);
  pool.touched_entry = device_array<std::uint32_t>(cuda, "ao touched entry", blocks * entries);
  pool.touched_all = device_array<std::uint32_t>(cuda, "ao touched all", blocks * entries);
  pool.changed_sets = device_array<std::uint16_t>(cuda, "ao changed sets", blocks * sets);
  pool.changed_bins = device_array<std::uint16_t>(cuda, "ao changed bins", blocks * bins);
  pool.set_changed = zeroed<std::uint8_t>(cuda, "ao set changed", blocks * sets);
  pool.bin_changed = zeroed<std::uint8_t>(cuda, "ao bin changed", blocks * bins);
  std::array<float, 6>* d_out = device_array<std::array<float, 6>>(cuda, "ao per pair", pairs);
  const bool shared_sets = sets * sizeof(double) <= 32 * 1024;
  occlude_kernel<<<blocks, 256, shared_sets ? sets * sizeof(double) : 0>>>(st, d_offsets, log, lines, d_groups, std::int64_t(groups), pool, shared_sets, d_out);
  cuda_check_kernel("the line AO kernel");
  download(out, d_out, pairs, "line AO: copying it back");
}

}  // namespace fc
