#include "gpu/cuda/extrude_cuda.h"

#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>

#include "gpu/cuda/cuda_check.h"
#include "gpu/extrude/frames_kernels.h"

namespace fc {

namespace {

__global__ void frames_kernel(const glm::vec3* positions, const glm::vec3* traced, const std::uint32_t* offsets, std::int64_t lines, glm::vec3* tangents,
                              glm::vec3* normals, glm::vec3* binormals) {
  const std::int64_t l = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (l >= lines) return;
  const std::uint32_t b = offsets[l];
  line_frames(positions + b, traced ? traced + b : nullptr, int(offsets[l + 1] - b), tangents + b, normals + b, binormals + b);
}

// Counts per line vertex; entry `vertices` is 0, so the exclusive scans end in the totals.
__global__ void count_kernel(GlyphTfView g, ExtrudeInputs in, std::int64_t vertices, std::uint32_t* cv, std::uint32_t* ci, std::uint32_t* cr) {
  const std::int64_t v = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (v > vertices) return;
  const VertexBudget c = v < vertices ? count_line_vertex(g, in, v) : VertexBudget{};
  cv[v] = c.vertices;
  ci[v] = c.indices;
  cr[v] = c.rings;
}

__global__ void emit_kernel(GlyphTfView g, ExtrudeInputs in, ExtrudeOffsets o, MeshArrays mesh, std::int64_t vertices) {
  const std::int64_t v = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (v < vertices) emit_line_vertex(g, in, o, mesh, v);
}

// The glyph transfer function's arrays on the device (sizes as gpu/extrude/extrude.cpp makes them).
GlyphTfView upload_glyphs(CudaContext& cuda, const GlyphTfView& g) {
  const std::size_t stops = std::size_t(g.stops), m = std::size_t(g.m), layouts = 2 * stops - 1;
  GlyphTfView d = g;
  d.points = upload(cuda, "glyph points", g.points, stops * m);
  d.flat = upload(cuda, "glyph flat", g.flat, stops * m);
  d.values = upload(cuda, "glyph values", g.values, stops);
  d.slot_start = upload(cuda, "glyph slot start", g.slot_start, layouts * m);
  d.slot_end = upload(cuda, "glyph slot end", g.slot_end, layouts * m);
  d.layout_size = upload(cuda, "glyph layout size", g.layout_size, layouts);
  d.stop_normals = upload(cuda, "glyph stop normals", g.stop_normals, stops * 2 * m);
  return d;
}

// offsets = exclusive scan of counts (n + 1 entries, the last count 0); returns the total, in
// 64 bits so that a mesh past 2^32 entries is caught.
std::uint64_t scan_counts(CudaContext& cuda, const char* name, const std::uint32_t* counts, std::uint32_t* offsets, std::size_t n) {
  std::uint64_t* total = device_array<std::uint64_t>(cuda, "extrusion total", 1);
  std::size_t scan_bytes = 0, sum_bytes = 0;
  cuda_check(cub::DeviceScan::ExclusiveSum(nullptr, scan_bytes, counts, offsets, n + 1), name);
  cuda_check(cub::DeviceReduce::Sum(nullptr, sum_bytes, counts, total, n + 1), name);
  void* temp = cuda.buffer("extrusion scan scratch", std::max(scan_bytes, sum_bytes));
  cuda_check(cub::DeviceScan::ExclusiveSum(temp, scan_bytes, counts, offsets, n + 1), name);
  cuda_check(cub::DeviceReduce::Sum(temp, sum_bytes, counts, total, n + 1), name);
  std::uint64_t host = 0;
  download(&host, total, 1, name);
  if (host > 0xffffffffull) throw std::length_error("more than 2^32 vertices in one line set");
  return host;
}

}  // namespace

CountedExtrusion count_extrusion_cuda(CudaContext& cuda, const GlyphTfView& glyphs, const ExtrudeInputs& host, const glm::vec3* traced_normals,
                                   std::size_t vertices, std::size_t lines) {
  const GlyphTfView g = upload_glyphs(cuda, glyphs);
  ExtrudeInputs in;
  in.line = upload(cuda, "extrusion line of vertex", host.line, vertices);
  in.offsets = upload(cuda, "extrusion line offsets", host.offsets, lines + 1);
  in.positions = upload(cuda, "extrusion positions", host.positions, vertices);
  in.value = upload(cuda, "extrusion value", host.value, vertices);
  in.param = upload(cuda, "extrusion param", host.param, vertices);
  in.radius = upload(cuda, "extrusion radius", host.radius, vertices);
  in.opacity = upload(cuda, "extrusion opacity", host.opacity, vertices);
  in.color = host.color ? upload(cuda, "extrusion colour", host.color, vertices) : nullptr;
  in.occlusion = host.occlusion ? upload(cuda, "extrusion occlusion", host.occlusion, vertices) : nullptr;
  in.arc = host.arc ? upload(cuda, "extrusion arc length", host.arc, vertices) : nullptr;
  glm::vec3* tangents = device_array<glm::vec3>(cuda, "extrusion tangents", vertices);
  glm::vec3* normals = device_array<glm::vec3>(cuda, "extrusion normals", vertices);
  glm::vec3* binormals = device_array<glm::vec3>(cuda, "extrusion binormals", vertices);
  const glm::vec3* traced = traced_normals ? upload(cuda, "extrusion traced normals", traced_normals, vertices) : nullptr;
  frames_kernel<<<blocks_for(std::int64_t(lines)), kThreadsPerBlock>>>(in.positions, traced, in.offsets, std::int64_t(lines), tangents, normals, binormals);
  cuda_check_kernel("the extrusion's frames kernel");
  in.tangents = tangents;
  in.normals = normals;
  in.binormals = binormals;

  std::uint32_t* cv = device_array<std::uint32_t>(cuda, "extrusion vertex counts", vertices + 1);
  std::uint32_t* ci = device_array<std::uint32_t>(cuda, "extrusion index counts", vertices + 1);
  std::uint32_t* cr = device_array<std::uint32_t>(cuda, "extrusion ring counts", vertices + 1);
  count_kernel<<<blocks_for(std::int64_t(vertices) + 1), kThreadsPerBlock>>>(g, in, std::int64_t(vertices), cv, ci, cr);
  cuda_check_kernel("the extrusion's count kernel");
  std::uint32_t* ov = device_array<std::uint32_t>(cuda, "extrusion vertex offsets", vertices + 1);
  std::uint32_t* oi = device_array<std::uint32_t>(cuda, "extrusion index offsets", vertices + 1);
  std::uint32_t* orings = device_array<std::uint32_t>(cuda, "extrusion ring offsets", vertices + 1);
  ExtrudeTotals totals;
  totals.vertices = scan_counts(cuda, "the extrusion's vertex scan", cv, ov, vertices);
  totals.indices = scan_counts(cuda, "the extrusion's index scan", ci, oi, vertices);
  totals.rings = scan_counts(cuda, "the extrusion's ring scan", cr, orings, vertices);
  return {totals, g, in, {ov, oi, orings}, std::int64_t(vertices)};
}

void emit_extrusion_cuda(CudaContext& cuda, const CountedExtrusion& s, const MeshArrays& host) {
  const ExtrudeTotals& totals = s.totals;
  MeshArrays d;
  d.positions = device_array<glm::vec3>(cuda, "mesh positions", totals.vertices);
  d.normals = device_array<glm::vec3>(cuda, "mesh normals", totals.vertices);
  d.ring_of_vertex = device_array<std::uint32_t>(cuda, "mesh ring of vertex", totals.vertices);
  d.indices = device_array<std::uint32_t>(cuda, "mesh indices", totals.indices);
  d.ring_line = device_array<std::uint32_t>(cuda, "mesh ring line", totals.rings);
  d.ring_center = device_array<glm::vec3>(cuda, "mesh ring centre", totals.rings);
  d.ring_normal = device_array<glm::vec3>(cuda, "mesh ring normal", totals.rings);
  d.ring_binormal = device_array<glm::vec3>(cuda, "mesh ring binormal", totals.rings);
  d.ring_t = device_array<float>(cuda, "mesh ring t", totals.rings);
  d.ring_value = device_array<float>(cuda, "mesh ring value", totals.rings);
  d.ring_color = s.in.color ? device_array<float>(cuda, "mesh ring colour", totals.rings) : nullptr;
  d.ring_radius = device_array<float>(cuda, "mesh ring radius", totals.rings);
  d.ring_opacity = device_array<float>(cuda, "mesh ring opacity", totals.rings);
  d.ring_occlusion = s.in.occlusion ? device_array<std::array<float, 6>>(cuda, "mesh ring occlusion", totals.rings) : nullptr;
  d.ring_arc_length = s.in.arc ? device_array<float>(cuda, "mesh ring arc length", totals.rings) : nullptr;
  emit_kernel<<<blocks_for(s.vertices), kThreadsPerBlock>>>(s.glyphs, s.in, s.offsets, d, s.vertices);
  cuda_check_kernel("the extrusion's emit kernel");
  const char* what = "extrusion: copying the mesh back";
  download(host.positions, d.positions, totals.vertices, what);
  download(host.normals, d.normals, totals.vertices, what);
  download(host.ring_of_vertex, d.ring_of_vertex, totals.vertices, what);
  download(host.indices, d.indices, totals.indices, what);
  download(host.ring_line, d.ring_line, totals.rings, what);
  download(host.ring_center, d.ring_center, totals.rings, what);
  download(host.ring_normal, d.ring_normal, totals.rings, what);
  download(host.ring_binormal, d.ring_binormal, totals.rings, what);
  download(host.ring_t, d.ring_t, totals.rings, what);
  download(host.ring_value, d.ring_value, totals.rings, what);
  if (d.ring_color) download(host.ring_color, d.ring_color, totals.rings, what);
  download(host.ring_radius, d.ring_radius, totals.rings, what);
  download(host.ring_opacity, d.ring_opacity, totals.rings, what);
  if (d.ring_occlusion) download(host.ring_occlusion, d.ring_occlusion, totals.rings, what);
  if (d.ring_arc_length) download(host.ring_arc_length, d.ring_arc_length, totals.rings, what);
}

}  // namespace fc
