#include "gpu/filter/filter_lines.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "gpu/filter/filter_kernels.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/filter_cuda.h"
#endif

namespace fc {

FilterResult filter_lines(const LineSet& in, const std::vector<LineFilter>& filters,
                          const Backend& backend) {
  validate(in);
  std::vector<const Attribute*> attrs;
  for (const LineFilter& f : filters) {
    const Attribute* a = in.find_line_attribute(f.attribute);
    if (!a) {
      std::string known;
      for (const Attribute& b : in.line_attributes) known += (known.empty() ? "" : ", ") + b.name;
      throw std::invalid_argument("filter on '" + f.attribute + "': no such line attribute (have: " +
                                  (known.empty() ? "none" : known) + ")");
    }
    attrs.push_back(a);
  }
  std::vector<LineThreshold> thresholds;
  for (std::size_t k = 0; k < filters.size(); ++k) thresholds.push_back({attrs[k]->values.data(), filters[k].op, filters[k].value});
  // Count: which lines pass, in order.
  const std::size_t nl = in.line_count();
  FilterResult out;
  auto select_on_cpu = [&] {
    std::vector<std::uint32_t> kept;
    for (std::size_t l = 0; l < nl; ++l)
      if (line_passes(thresholds.data(), int(thresholds.size()), std::int64_t(l))) kept.push_back(std::uint32_t(l));
    return kept;
  };
#if FLOWCAVE_HAS_CUDA
  out.kept = run_stage(
      backend, "filtering", [&](CudaContext& cuda) { return select_lines_cuda(cuda, thresholds.data(), int(thresholds.size()), nl); }, select_on_cpu);
#else
  out.kept = select_on_cpu();
#endif
  // Scan their sizes, then write every per-vertex array.
  std::vector<std::uint32_t> sizes;
  for (std::uint32_t l : out.kept) sizes.push_back(in.line_size(l));
  LineSet& o = out.lines;
  o.offsets.resize(sizes.size() + 1);
  const std::uint64_t total = exclusive_scan(sizes.data(), sizes.size(), o.offsets.data());
  o.positions.resize(total);
  if (!in.normals.empty()) o.normals.resize(total);
  for (const Attribute& a : in.vertex_attributes) o.vertex_attributes.push_back({a.name, std::vector<float>(total), a.min, a.max});
  const std::uint32_t* kept = out.kept.data();
  auto gather_on_cpu = [&] {
    parallel_for(backend, std::int64_t(sizes.size()), 64, [&, kept](std::int64_t l) {
      const std::uint32_t src = in.offsets[kept[l]], n = in.line_size(kept[l]), dst = o.offsets[l];
      std::copy_n(in.positions.begin() + src, n, o.positions.begin() + dst);
      if (!in.normals.empty()) std::copy_n(in.normals.begin() + src, n, o.normals.begin() + dst);
      for (std::size_t a = 0; a < in.vertex_attributes.size(); ++a) {
        std::copy_n(in.vertex_attributes[a].values.begin() + src, n, o.vertex_attributes[a].values.begin() + dst);
      }
    });
  };
#if FLOWCAVE_HAS_CUDA
  auto gather_on_cuda = [&](CudaContext& cuda) {
    std::vector<VertexArrayPair> arrays{{&in.positions[0].x, &o.positions[0].x, 3}};
    if (!in.normals.empty()) arrays.push_back({&in.normals[0].x, &o.normals[0].x, 3});
    for (std::size_t a = 0; a < in.vertex_attributes.size(); ++a) arrays.push_back({in.vertex_attributes[a].values.data(), o.vertex_attributes[a].values.data(), 1});
    gather_kept_lines_cuda(cuda, in.offsets.data(), in.vertex_count(), out.kept, o.offsets.data(), arrays);
  };
  if (total > 0) run_stage(backend, "filtering", gather_on_cuda, gather_on_cpu);
#else
  gather_on_cpu();
#endif
  for (const Attribute& a : in.line_attributes) {
    std::vector<float> v(out.kept.size());
    for (std::size_t l = 0; l < v.size(); ++l) v[l] = a.values[out.kept[l]];
    o.line_attributes.push_back({a.name, std::move(v), a.min, a.max});
  }
  // Ranges stay those of the input so colour maps do not jump when a filter changes.
  return out;
}

}  // namespace fc
