#include "gpu/attributes/curve_attributes.h"

#include <vector>

#include "gpu/attributes/curve_attributes_kernels.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/attributes_cuda.h"
#endif

namespace fc {

void compute_curve_attributes(LineSet& lines, const Backend& backend) {
  validate(lines);
  const std::size_t nv = lines.vertex_count(), nl = lines.line_count();
  std::vector<float> arc(nv), t(nv), kappa(nv), tau(nv);
  std::vector<std::vector<float>> stats(11, std::vector<float>(nl));
  const CurveOutputs out{arc.data(), t.data(), kappa.data(), tau.data()};
  const LineStats ls{stats[0].data(), stats[1].data(), stats[2].data(), stats[3].data(),
                     stats[4].data(), stats[5].data(), stats[6].data(), stats[7].data(),
                     stats[8].data(), stats[9].data(), stats[10].data()};
  const glm::vec3* r = lines.positions.data();
  const std::uint32_t* offsets = lines.offsets.data();
  auto on_cpu = [&] {
    parallel_for(backend, std::int64_t(nl), 32, [=](std::int64_t l) {
      const std::uint32_t first = offsets[l];
      const int n = int(offsets[l + 1] - first);
      if (n == 0) return;
      curve_attributes_of_line(r + first, n, out, first);
      line_stats_of_line(r + first, n, out.curvature + first, out.torsion + first, out.arc_length + first, ls, l);
    });
  };
#if FLOWCAVE_HAS_CUDA
  run_stage(backend, "curve attributes", [&](CudaContext& cuda) { curve_attributes_cuda(cuda, r, nv, offsets, nl, out, ls); }, on_cpu);
#else
  on_cpu();
#endif
  lines.set_vertex_attribute("arc_length", std::move(arc));
  lines.set_vertex_attribute("t", std::move(t));
  lines.set_vertex_attribute("curvature", std::move(kappa));
  lines.set_vertex_attribute("torsion", std::move(tau));
  const char* names[11] = {"length", "vertex_count", "curvature_min", "curvature_max",
                           "curvature_mean", "torsion_min", "torsion_max", "torsion_mean",
                           "segment_length_min", "segment_length_max", "segment_length_mean"};
  for (int i = 0; i < 11; ++i) lines.set_line_attribute(names[i], std::move(stats[i]));
}

VectorField curl_field(const VectorField& field, const Backend& backend) {
  validate(field, /*allow_non_finite=*/true);
  VectorField curl{field.dims, field.origin, field.spacing, std::vector<glm::vec3>(field.samples.size())};
  const FieldView f = view(field);
  glm::vec3* out = curl.samples.data();
  const int nx = field.dims.x, ny = field.dims.y;
  parallel_for(backend, std::int64_t(field.dims.z) * ny, 8, [=](std::int64_t row) {
    const int y = int(row % ny), z = int(row / ny);
    for (int x = 0; x < nx; ++x) out[row * nx + x] = curl_at_grid_point(f, x, y, z);
  });
  return curl;
}

void compute_field_attributes(LineSet& lines, const VectorField& field, const Backend& backend,
                              const ProgressFn& progress) {
  validate(field, /*allow_non_finite=*/true);
  const std::size_t nv = lines.vertex_count();
  std::vector<float> speed(nv), vort(nv), hel(nv);
  const glm::vec3* r = lines.positions.data();
  float* sp = speed.data();
  float* vo = vort.data();
  float* he = hel.data();
  auto on_cpu = [&] {
    const VectorField curl = curl_field(field, backend);
    const FieldView f = view(field), w = view(curl);
    parallel_for(
        backend, std::int64_t(nv), 4096, [=](std::int64_t i) { field_attributes_at(f, w, r[i], sp[i], vo[i], he[i]); }, progress);
  };
#if FLOWCAVE_HAS_CUDA
  run_stage(backend, "field attributes", [&](CudaContext& cuda) { field_attributes_cuda(cuda, field, r, nv, sp, vo, he); }, on_cpu);
#else
  on_cpu();
#endif
  lines.set_vertex_attribute("velocity_magnitude", std::move(speed));
  lines.set_vertex_attribute("vorticity_magnitude", std::move(vort));
  lines.set_vertex_attribute("normalized_helicity", std::move(hel));
}

}  // namespace fc
