#include "core/value_range.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fc {

ValueRange value_range(const Attribute& a, float lower, float upper) {
  ValueRange r;
  r.attribute = a.name;
  r.min = a.min;
  r.max = a.max;
  std::vector<float> v;
  v.reserve(a.values.size());
  for (float x : a.values)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) {
    r.robust_lo = r.robust_hi = a.min;
    return r;
  }
  // Nearest rank: the smallest value with at least that share of the values at or below it
  // (the share shrunk by a millionth, so that 0.99f of 100 values is the 99th, not the 100th).
  auto rank = [&](float q) {
    return std::min(v.size() - 1, std::size_t(std::max(0.0, std::ceil(double(q) * double(v.size()) * (1.0 - 1e-6)) - 1.0)));
  };
  const std::size_t lo = rank(lower), hi = rank(upper);
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(lo), v.end());
  r.robust_lo = v[lo];
  std::nth_element(v.begin() + std::ptrdiff_t(lo), v.begin() + std::ptrdiff_t(hi), v.end());
  r.robust_hi = v[hi];
  return r;
}

glm::vec2 normalized_window(const ValueRange& r, float lo, float hi) {
  const float d = r.max - r.min;
  if (!(d > 0.f)) return {-0.5f, 0.5f};
  return {(lo - r.min) / d, (hi - r.min) / d};
}

glm::vec2 mapped_range(const ValueRange& r, const std::optional<glm::vec2>& fixed) {
  if (fixed) return *fixed;
  if (r.robust_hi > r.robust_lo) return {r.robust_lo, r.robust_hi};
  return {r.min, r.max};
}

}  // namespace fc
