#pragma once
// Filtering by per-line thresholds, then stream compaction (geometric-flow paper §3.1:
// "thresholds for length and curvature to filter out uninteresting lines").
#include <string>
#include <string_view>
#include <vector>

#include "core/line_set.h"
#include "gpu/backend/backend.h"

namespace fc {

enum class Compare { Less, LessEqual, Greater, GreaterEqual };

// Keep a line when line_attributes[attribute] <op> value.
struct LineFilter {
  std::string attribute;
  Compare op = Compare::GreaterEqual;
  float value = 0.f;
  bool operator==(const LineFilter&) const = default;
};

// Parses "length>=0.2", "curvature_mean<5" (operators <, <=, >, >=). Throws
// std::invalid_argument naming the text when it is malformed.
LineFilter parse_line_filter(std::string_view text);

// The filter that keeps exactly the lines `f` drops.
LineFilter complement(const LineFilter& f);

struct FilterResult {
  LineSet lines;                    // dense: only the kept lines, all attributes carried
  std::vector<std::uint32_t> kept;  // index in the input of each kept line
};

// Throws std::invalid_argument when a filter names an attribute the set does not have.
FilterResult filter_lines(const LineSet& lines, const std::vector<LineFilter>& filters,
                          const Backend& backend);

}  // namespace fc
