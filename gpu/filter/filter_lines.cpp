#include "gpu/filter/filter_lines.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fc {

namespace {
bool passes(float x, const LineFilter& f) {
  switch (f.op) {
    case Compare::Less: return x < f.value;
    case Compare::LessEqual: return x <= f.value;
    case Compare::Greater: return x > f.value;
    case Compare::GreaterEqual: return x >= f.value;
  }
  return false;
}
}  // namespace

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
  // Count: which lines pass, and their sizes.
  const std::size_t nl = in.line_count();
  FilterResult out;
  std::vector<std::uint32_t> sizes;
  for (std::size_t l = 0; l < nl; ++l) {
    bool keep = true;
    for (std::size_t k = 0; k < filters.size() && keep; ++k) keep = passes(attrs[k]->values[l], filters[k]);
    if (keep) {
      out.kept.push_back(std::uint32_t(l));
      sizes.push_back(in.line_size(l));
    }
  }
  // Scan, then write every per-vertex array in parallel.
  LineSet& o = out.lines;
  o.offsets.resize(sizes.size() + 1);
  const std::uint64_t total = exclusive_scan(sizes.data(), sizes.size(), o.offsets.data());
  o.positions.resize(total);
  if (!in.normals.empty()) o.normals.resize(total);
  for (const Attribute& a : in.vertex_attributes) o.vertex_attributes.push_back({a.name, std::vector<float>(total), a.min, a.max});
  const std::uint32_t* kept = out.kept.data();
  parallel_for(backend, std::int64_t(sizes.size()), 64, [&, kept](std::int64_t l) {
    const std::uint32_t src = in.offsets[kept[l]], n = in.line_size(kept[l]), dst = o.offsets[l];
    std::copy_n(in.positions.begin() + src, n, o.positions.begin() + dst);
    if (!in.normals.empty()) std::copy_n(in.normals.begin() + src, n, o.normals.begin() + dst);
    for (std::size_t a = 0; a < in.vertex_attributes.size(); ++a) {
      std::copy_n(in.vertex_attributes[a].values.begin() + src, n, o.vertex_attributes[a].values.begin() + dst);
    }
  });
  for (const Attribute& a : in.line_attributes) {
    std::vector<float> v(out.kept.size());
    for (std::size_t l = 0; l < v.size(); ++l) v[l] = a.values[out.kept[l]];
    o.line_attributes.push_back({a.name, std::move(v), a.min, a.max});
  }
  // Ranges stay those of the input so colour maps do not jump when a filter changes.
  return out;
}

}  // namespace fc
