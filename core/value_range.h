#pragma once
// What a colour (or opacity) transfer function spans. The geometry carries each attribute
// normalized to [0, 1] over the lines' [min, max]; the transfer function maps a window of that
// instead: by default the robust range of the scene's values (1st to 99th percentile, as
// ParaView's "rescale to data range" is used on skewed data: a few outliers no longer squeeze
// every other line into one colour), or a range the scene fixes. Outside the window, values
// clamp to the ends of the map. The window is a render-only setting (a material's), so moving
// it re-uploads nothing.
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "core/line_set.h"

namespace fc {

struct ValueRange {
  std::string attribute;           // empty: no attribute is mapped
  float min = 0.f, max = 0.f;      // what the normalized values span
  float robust_lo = 0.f, robust_hi = 0.f;  // the percentiles of the values in the scene
  bool operator==(const ValueRange&) const = default;
};

inline constexpr float kRobustLowerQuantile = 0.01f, kRobustUpperQuantile = 0.99f;

// `a`'s range and its robust range over its finite values (nearest-rank quantiles).
ValueRange value_range(const Attribute& a, float lower = kRobustLowerQuantile, float upper = kRobustUpperQuantile);

// The window of normalized values (0 at r.min, 1 at r.max) that [lo, hi] covers. An empty
// range (min == max, every value normalized to 0) gives a window centred on 0, so the value
// takes the middle of the map.
glm::vec2 normalized_window(const ValueRange& r, float lo, float hi);

// The range a transfer function maps, in the attribute's units: `fixed` when the scene gives
// one, else the robust range (widened to [min, max] when it is empty but they are not).
glm::vec2 mapped_range(const ValueRange& r, const std::optional<glm::vec2>& fixed);

}  // namespace fc
