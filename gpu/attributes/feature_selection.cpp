#include "gpu/attributes/feature_selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fc {

std::vector<float> percentile_ranks(const std::vector<float>& values) {
  std::vector<std::uint32_t> order(values.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) { return std::isfinite(values[i]) ? values[i] : -INFINITY; };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<float> rank(values.size(), 0.f);
  const float scale = values.size() > 1 ? 1.f / float(values.size() - 1) : 0.f;
  for (std::size_t k = 0; k < order.size();) {
    std::size_t e = k;
    while (e + 1 < order.size() && key(order[e + 1]) == key(order[k])) ++e;
    for (std::size_t i = k; i <= e; ++i) rank[order[i]] = std::isfinite(values[order[i]]) ? float(k) * scale : 0.f;
    k = e + 1;
  }
  return rank;
}

namespace {
constexpr std::int64_t kSelectionWindow = 4;  // vertices on each side
}  // namespace

void compute_feature_selections(LineSet& lines, const Backend& backend) {
  const Attribute* curvature = lines.find_vertex_attribute("curvature");
  const Attribute* torsion = lines.find_vertex_attribute("torsion");
  const Attribute* length = lines.find_line_attribute("length");
  if (!curvature || !torsion || !length) throw std::invalid_argument("feature selections need curvature, torsion and length (compute_curve_attributes)");
  // Finite-difference torsion is noisy (it takes third derivatives): the selections read
  // torsion and curvature averaged along each line over a few vertices, so they pick out
  // stretches of lines rather than single vertices.
  const std::size_t nv = lines.vertex_count();
  std::vector<float> smooth_curvature(nv), smooth_torsion(nv);
  parallel_for(backend, std::int64_t(lines.line_count()), 64, [&](std::int64_t line) {
    const std::int64_t first = lines.offsets[std::size_t(line)], end = lines.offsets[std::size_t(line) + 1];
    for (std::int64_t v = first; v < end; ++v) {
      double sum_c = 0.0, sum_t = 0.0;
      int n = 0;
      for (std::int64_t u = std::max(first, v - kSelectionWindow); u <= std::min(end - 1, v + kSelectionWindow); ++u) {
        const float cu = curvature->values[std::size_t(u)], tu = torsion->values[std::size_t(u)];
        if (!std::isfinite(cu) || !std::isfinite(tu)) continue;
        sum_c += cu, sum_t += tu, ++n;
      }
      smooth_curvature[std::size_t(v)] = n ? float(sum_c / n) : NAN;
      smooth_torsion[std::size_t(v)] = n ? float(sum_t / n) : NAN;
    }
  });
  const std::vector<float> c = percentile_ranks(smooth_curvature), l = percentile_ranks(length->values);
  std::vector<float> t = percentile_ranks(smooth_torsion);
  std::vector<float> vortex(nv), turbulence(nv), not_vortex(nv), not_turbulence(nv);
  parallel_for(backend, std::int64_t(lines.line_count()), 64, [&](std::int64_t line) {
    for (std::uint32_t v = lines.offsets[std::size_t(line)]; v < lines.offsets[std::size_t(line) + 1]; ++v) {
      vortex[v] = t[v] * (1.f - c[v]);
      turbulence[v] = c[v] * (1.f - l[std::size_t(line)]);
      not_vortex[v] = 1.f - vortex[v];
      not_turbulence[v] = 1.f - turbulence[v];
    }
  });
  lines.set_vertex_attribute("vortex_core", std::move(vortex));
  lines.set_vertex_attribute("turbulence", std::move(turbulence));
  lines.set_vertex_attribute("not_vortex_core", std::move(not_vortex));
  lines.set_vertex_attribute("not_turbulence", std::move(not_turbulence));
  lines.set_vertex_attribute("torsion_rank", std::move(t));
}

}  // namespace fc
