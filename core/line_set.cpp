#include "core/line_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fc {

void update_range(Attribute& a) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : a.values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) lo = hi = 0.f;
  a.min = lo;
  a.max = hi;
}

namespace {

const Attribute* find(const std::vector<Attribute>& list, std::string_view name) {
  for (const Attribute& a : list) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

Attribute& set(std::vector<Attribute>& list, std::string name, std::vector<float> values) {
  for (Attribute& a : list) {
    if (a.name == name) {
      a.values = std::move(values);
      update_range(a);
      return a;
    }
  }
  list.push_back({std::move(name), std::move(values)});
  update_range(list.back());
  return list.back();
}

void check_attributes(const std::vector<Attribute>& list, std::size_t expected, const char* kind,
                      std::ostringstream& e) {
  for (std::size_t i = 0; i < list.size() && e.str().empty(); ++i) {
    if (list[i].name.empty()) {
      e << kind << " attribute " << i << " has no name";
    } else if (list[i].values.size() != expected) {
      e << kind << " attribute '" << list[i].name << "' has " << list[i].values.size()
        << " values, expected " << expected;
    } else {
      for (std::size_t j = 0; j < i; ++j) {
        if (list[j].name == list[i].name) {
          e << kind << " attribute '" << list[i].name << "' appears twice";
          break;
        }
      }
    }
  }
}

}  // namespace

std::vector<std::uint32_t> LineSet::line_of_vertex() const {
  std::vector<std::uint32_t> line(vertex_count());
  for (std::size_t l = 0; l < line_count(); ++l) std::fill(line.begin() + offsets[l], line.begin() + offsets[l + 1], std::uint32_t(l));
  return line;
}

const Attribute* LineSet::find_vertex_attribute(std::string_view name) const {
  return find(vertex_attributes, name);
}
const Attribute* LineSet::find_line_attribute(std::string_view name) const {
  return find(line_attributes, name);
}
Attribute& LineSet::set_vertex_attribute(std::string name, std::vector<float> values) {
  return set(vertex_attributes, std::move(name), std::move(values));
}
Attribute& LineSet::set_line_attribute(std::string name, std::vector<float> values) {
  return set(line_attributes, std::move(name), std::move(values));
}

void append_line(LineSet& s, const glm::vec3* points, std::size_t count) {
  if (s.offsets.empty()) s.offsets.push_back(0);
  s.positions.insert(s.positions.end(), points, points + count);
  s.offsets.push_back(std::uint32_t(s.positions.size()));
}

LineSet keep_vertices(const LineSet& s, const std::vector<std::uint8_t>& keep) {
  LineSet out;
  out.offsets.reserve(s.offsets.size());
  std::vector<std::uint32_t> kept;
  for (std::size_t l = 0; l < s.line_count(); ++l) {
    for (std::uint32_t v = s.offsets[l]; v < s.offsets[l + 1]; ++v)
      if (keep[v]) kept.push_back(v);
    out.offsets.push_back(std::uint32_t(kept.size()));
  }
  out.positions.reserve(kept.size());
  for (std::uint32_t v : kept) out.positions.push_back(s.positions[v]);
  if (!s.normals.empty()) {
    out.normals.reserve(kept.size());
    for (std::uint32_t v : kept) out.normals.push_back(s.normals[v]);
  }
  for (const Attribute& a : s.vertex_attributes) {
    Attribute& b = out.vertex_attributes.emplace_back(Attribute{a.name, {}, a.min, a.max});
    b.values.reserve(kept.size());
    for (std::uint32_t v : kept) b.values.push_back(a.values[v]);
  }
  out.line_attributes = s.line_attributes;
  return out;
}

void validate(const LineSet& s) {
  std::ostringstream e;
  if (s.offsets.empty() || s.offsets.front() != 0) {
    e << "line offsets must start with 0";
  } else if (s.offsets.back() != s.positions.size()) {
    e << "last line offset is " << s.offsets.back() << " but there are " << s.positions.size()
      << " positions";
  } else {
    for (std::size_t i = 0; i + 1 < s.offsets.size(); ++i) {
      if (s.offsets[i + 1] < s.offsets[i]) {
        e << "line offsets decrease at line " << i;
        break;
      }
    }
  }
  if (e.str().empty() && !s.normals.empty() && s.normals.size() != s.positions.size()) {
    e << "there are " << s.normals.size() << " normals for " << s.positions.size() << " vertices";
  }
  if (e.str().empty()) check_attributes(s.vertex_attributes, s.vertex_count(), "vertex", e);
  if (e.str().empty()) check_attributes(s.line_attributes, s.line_count(), "line", e);
  if (e.str().empty()) {
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      const glm::vec3 p = s.positions[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        e << "position " << i << " is not finite";
        break;
      }
    }
  }
  if (!e.str().empty()) throw std::invalid_argument(e.str());
}

}  // namespace fc
