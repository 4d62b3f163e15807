#pragma once
// Per-line thresholds as plain data (geometric-flow paper §3.1: "thresholds for length and
// curvature to filter out uninteresting lines"), and their text form, "length>=0.2".
#include <string>
#include <string_view>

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

}  // namespace fc
