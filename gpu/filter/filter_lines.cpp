#include "gpu/filter/filter_lines.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fc {

LineFilter complement(const LineFilter& f) {
  LineFilter c = f;
  switch (f.op) {
    case Compare::Less: c.op = Compare::GreaterEqual; break;
    case Compare::LessEqual: c.op = Compare::Greater; break;
    case Compare::Greater: c.op = Compare::LessEqual; break;
    case Compare::GreaterEqual: c.op = Compare::Less; break;
  }
  return c;
}

LineFilter parse_line_filter(std::string_view text) {
  const std::size_t at = text.find_first_of("<>");
  auto fail = [&](const std::string& why) {
    return std::invalid_argument("filter '" + std::string(text) + "': " + why +
                                 " (expected e.g. length>=0.2; operators < <= > >=)");
  };
  if (at == std::string_view::npos) throw fail("no comparison operator");
  LineFilter f;
  f.attribute = std::string(text.substr(0, at));
  while (!f.attribute.empty() && f.attribute.back() == ' ') f.attribute.pop_back();
  if (f.attribute.empty()) throw fail("no attribute name");
  std::size_t value_at = at + 1;
  const bool eq = value_at < text.size() && text[value_at] == '=';
  if (eq) ++value_at;
  f.op = text[at] == '<' ? (eq ? Compare::LessEqual : Compare::Less)
                         : (eq ? Compare::GreaterEqual : Compare::Greater);
  std::string_view v = text.substr(value_at);
  while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), f.value);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(f.value)) {
    throw fail("'" + std::string(v) + "' is not a number");
  }
  return f;
}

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
