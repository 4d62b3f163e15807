#pragma once
// Per-line function of the filter (gpu/filter/filter_lines.h): whether line l passes every
// threshold. Plain pointers: the CPU's loop and the CUDA kernel run the same body.
#include <cstdint>

#include "core/host_device.h"
#include "core/line_filter.h"

namespace fc {

// One threshold on the per-line values `values` (the attribute a LineFilter names).
struct LineThreshold {
  const float* values = nullptr;
  Compare op = Compare::GreaterEqual;
  float value = 0.f;
};

FC_HOST_DEVICE inline bool passes(float x, Compare op, float value) {
  switch (op) {
    case Compare::Less: return x < value;
    case Compare::LessEqual: return x <= value;
    case Compare::Greater: return x > value;
    case Compare::GreaterEqual: return x >= value;
  }
  return false;
}

FC_HOST_DEVICE inline bool line_passes(const LineThreshold* thresholds, int count, std::int64_t l) {
  for (int k = 0; k < count; ++k)
    if (!passes(thresholds[k].values[l], thresholds[k].op, thresholds[k].value)) return false;
  return true;
}

}  // namespace fc
