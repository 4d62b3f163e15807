#include "gpu/cuda/attributes_cuda.h"

#include "gpu/cuda/cuda_check.h"

namespace fc {

namespace {

__global__ void curve_attributes_kernel(const glm::vec3* r, const std::uint32_t* offsets, std::int64_t lines, CurveOutputs out, LineStats stats) {
  const std::int64_t l = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (l >= lines) return;
  const std::uint32_t first = offsets[l];
  const int n = int(offsets[l + 1] - first);
  if (n == 0) return;
  curve_attributes_of_line(r + first, n, out, first);
  line_stats_of_line(r + first, n, out.curvature + first, out.torsion + first, out.arc_length + first, stats, l);
}

__global__ void curl_kernel(FieldView f, glm::vec3* curl, std::int64_t count) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const int x = int(i % f.nx), y = int(i / f.nx % f.ny), z = int(i / (std::int64_t(f.nx) * f.ny));
  curl[i] = curl_at_grid_point(f, x, y, z);
}

__global__ void field_attributes_kernel(FieldView f, FieldView curl, const glm::vec3* points, std::int64_t count, float* speed, float* vorticity,
                                        float* helicity) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count) field_attributes_at(f, curl, points[i], speed[i], vorticity[i], helicity[i]);
}

}  // namespace

void curve_attributes_cuda(CudaContext& cuda, const glm::vec3* positions, std::size_t vertices, const std::uint32_t* offsets, std::size_t lines,
                           const CurveOutputs& out, const LineStats& stats) {
  if (lines == 0) return;
  const glm::vec3* r = upload(cuda, "attributes positions", positions, vertices);
  const std::uint32_t* o = upload(cuda, "attributes offsets", offsets, lines + 1);
  const CurveOutputs d{device_array<float>(cuda, "attributes arc length", vertices), device_array<float>(cuda, "attributes t", vertices),
                       device_array<float>(cuda, "attributes curvature", vertices), device_array<float>(cuda, "attributes torsion", vertices)};
  // The eleven per-line statistics in one block, one after the other (LineStats' order).
  float* block = device_array<float>(cuda, "attributes line statistics", 11 * lines);
  float* s[11];
  for (int k = 0; k < 11; ++k) s[k] = block + std::size_t(k) * lines;
  const LineStats ds{s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10]};
  curve_attributes_kernel<<<blocks_for(std::int64_t(lines)), kThreadsPerBlock>>>(r, o, std::int64_t(lines), d, ds);
  cuda_check_kernel("the curve attributes kernel");
  const char* what = "curve attributes: copying them back";
  download(out.arc_length, d.arc_length, vertices, what);
  download(out.t, d.t, vertices, what);
  download(out.curvature, d.curvature, vertices, what);
  download(out.torsion, d.torsion, vertices, what);
  float* host[11] = {stats.length,        stats.vertex_count, stats.curvature_min, stats.curvature_max, stats.curvature_mean, stats.torsion_min,
                     stats.torsion_max,   stats.torsion_mean, stats.segment_min,   stats.segment_max,   stats.segment_mean};
  for (int k = 0; k < 11; ++k) download(host[k], s[k], lines, what);
}

void field_attributes_cuda(CudaContext& cuda, const VectorField& field, const glm::vec3* points, std::size_t count, float* speed, float* vorticity,
                           float* helicity) {
  if (count == 0) return;
  const float* samples = &upload(cuda, "field", field.samples.data(), field.samples.size())->x;
  const FieldView f = field_view(samples, field.dims, field.origin, field.spacing);
  const std::int64_t grid = std::int64_t(field.samples.size());
  glm::vec3* curl = device_array<glm::vec3>(cuda, "curl field", std::size_t(grid));
  curl_kernel<<<blocks_for(grid), kThreadsPerBlock>>>(f, curl, grid);
  cuda_check_kernel("the curl kernel");
  const FieldView w = field_view(&curl->x, field.dims, field.origin, field.spacing);
  const glm::vec3* p = upload(cuda, "attributes points", points, count);
  float* ds = device_array<float>(cuda, "attributes speed", count);
  float* dv = device_array<float>(cuda, "attributes vorticity", count);
  float* dh = device_array<float>(cuda, "attributes helicity", count);
  field_attributes_kernel<<<blocks_for(std::int64_t(count)), kThreadsPerBlock>>>(f, w, p, std::int64_t(count), ds, dv, dh);
  cuda_check_kernel("the field attributes kernel");
  const char* what = "field attributes: copying them back";
  download(speed, ds, count, what);
  download(vorticity, dv, count, what);
  download(helicity, dh, count, what);
}

}  // namespace fc
