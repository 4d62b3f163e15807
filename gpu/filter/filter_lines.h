#pragma once
// Filtering by per-line thresholds, then stream compaction (geometric-flow paper §3.1:
// "thresholds for length and curvature to filter out uninteresting lines").
#include <string>
#include <string_view>
#include <vector>

#include "core/line_filter.h"
#include "core/line_set.h"
#include "gpu/backend/backend.h"

namespace fc {

struct FilterResult {
  LineSet lines;                    // dense: only the kept lines, all attributes carried
  std::vector<std::uint32_t> kept;  // index in the input of each kept line
};

// Throws std::invalid_argument when a filter names an attribute the set does not have.
FilterResult filter_lines(const LineSet& lines, const std::vector<LineFilter>& filters,
                          const Backend& backend);

}  // namespace fc
