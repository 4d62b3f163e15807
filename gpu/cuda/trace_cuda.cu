#include "gpu/cuda/trace_cuda.h"

#include "gpu/cuda/cuda_check.h"
#include "gpu/cuda/gather_ranges.h"

namespace fc {

namespace {

__global__ void trace_seeds_kernel(FieldView f, TraceConfig c, Direction direction, const glm::vec3* seeds, SlotView slots, std::int64_t count) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count) trace_one_seed(f, c, direction, seeds, slots, i);
}

}  // namespace

void trace_seeds_cuda(CudaContext& cuda, const VectorField& field, const TraceConfig& config, Direction direction, const glm::vec3* seeds,
                      std::int64_t count, std::int64_t capacity, int mid, bool normals, std::int32_t* first, std::int32_t* points, LineEnds* ends) {
  if (count == 0) return;
  const float* samples = &upload(cuda, "field", field.samples.data(), field.samples.size())->x;
  const FieldView f = field_view(samples, field.dims, field.origin, field.spacing);
  const std::size_t slot_points = std::size_t(count) * std::size_t(capacity);
  SlotView slots;
  slots.positions = device_array<glm::vec3>(cuda, "trace slot positions", slot_points);
  slots.normals = normals ? device_array<glm::vec3>(cuda, "trace slot normals", slot_points) : nullptr;
  slots.capacity = capacity;
  slots.mid = mid;
  slots.first = device_array<std::int32_t>(cuda, "trace first", std::size_t(count));
  slots.count = device_array<std::int32_t>(cuda, "trace count", std::size_t(count));
  slots.ends = device_array<LineEnds>(cuda, "trace ends", std::size_t(count));
  const glm::vec3* device_seeds = upload(cuda, "trace seeds", seeds, std::size_t(count));
  trace_seeds_kernel<<<blocks_for(count), kThreadsPerBlock>>>(f, config, direction, device_seeds, slots, count);
  cuda_check_kernel("tracing kernel");
  download(first, slots.first, std::size_t(count), "tracing: copying the line starts back");
  download(points, slots.count, std::size_t(count), "tracing: copying the line lengths back");
  download(ends, slots.ends, std::size_t(count), "tracing: copying the line ends back");
}

void gather_lines_cuda(CudaContext& cuda, const std::int64_t* from, const std::uint32_t* offsets, std::size_t lines, glm::vec3* positions,
                       glm::vec3* normals) {
  const std::uint32_t total = offsets[lines];
  if (total == 0) return;
  // The slots of the last batch: asking for no more than they hold returns the same blocks.
  const glm::vec3* slot_positions = device_array<glm::vec3>(cuda, "trace slot positions", 0);
  const glm::vec3* slot_normals = normals ? device_array<glm::vec3>(cuda, "trace slot normals", 0) : nullptr;
  const std::int64_t* device_from = upload(cuda, "gather from", from, lines);
  const std::uint32_t* device_offsets = upload(cuda, "gather offsets", offsets, lines + 1);
  glm::vec3* out_positions = device_array<glm::vec3>(cuda, "gathered positions", total);
  glm::vec3* out_normals = normals ? device_array<glm::vec3>(cuda, "gathered normals", total) : nullptr;
  gather_ranges(&slot_positions->x, &out_positions->x, 3, device_from, device_offsets, std::int64_t(lines), total, "gathering the traced lines");
  if (normals) gather_ranges(&slot_normals->x, &out_normals->x, 3, device_from, device_offsets, std::int64_t(lines), total, "gathering the traced normals");
  download(positions, out_positions, total, "tracing: copying the lines back");
  if (normals) download(normals, out_normals, total, "tracing: copying the line normals back");
}

}  // namespace fc
