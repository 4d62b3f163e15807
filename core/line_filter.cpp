#include "core/line_filter.h"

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

}  // namespace fc
