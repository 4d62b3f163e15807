#pragma once
// A set of polylines as a structure of arrays: positions, per-line offsets, optional ribbon
// normals, and named float attributes per vertex and per line. Every stage reads and writes
// this layout (DESIGN.md: flat arrays in, flat arrays out).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace fc {

// A named float array with its value range, so transfer functions can normalize to [0,1].
struct Attribute {
  std::string name;
  std::vector<float> values;
  float min = 0.f;  // over the finite values
  float max = 0.f;

  // values[i] mapped to [0,1] by the range; 0 when the range is empty.
  float normalized(std::size_t i) const {
    const float d = max - min;
    return d > 0.f ? (values[i] - min) / d : 0.f;
  }
  bool operator==(const Attribute&) const = default;
};

// Recomputes a.min / a.max from a.values (non-finite values are ignored).
void update_range(Attribute& a);

struct LineSet {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> offsets{0};  // line i is [offsets[i], offsets[i+1]); size lines+1
  std::vector<glm::vec3> normals;         // ribbon normals, one per vertex, or empty
  std::vector<Attribute> vertex_attributes;  // each values.size() == vertex_count()
  std::vector<Attribute> line_attributes;    // each values.size() == line_count()

  std::size_t line_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t vertex_count() const { return positions.size(); }
  std::uint32_t line_begin(std::size_t i) const { return offsets[i]; }
  std::uint32_t line_size(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  std::vector<std::uint32_t> line_of_vertex() const;  // which line each vertex belongs to

  const Attribute* find_vertex_attribute(std::string_view name) const;
  const Attribute* find_line_attribute(std::string_view name) const;
  // Adds or replaces an attribute and computes its range.
  Attribute& set_vertex_attribute(std::string name, std::vector<float> values);
  Attribute& set_line_attribute(std::string name, std::vector<float> values);

  bool operator==(const LineSet&) const = default;
};

// Appends one line (positions only; attributes must be added for the whole set afterwards).
void append_line(LineSet& set, const glm::vec3* points, std::size_t count);

// The vertices whose `keep` is non-zero, with their normals and attributes; every line stays
// (line attributes unchanged), shorter where vertices were dropped.
LineSet keep_vertices(const LineSet& set, const std::vector<std::uint8_t>& keep);

// Throws std::invalid_argument naming the first inconsistency (offsets not starting at 0 or
// not increasing, sizes that do not match, duplicate attribute names, non-finite positions).
void validate(const LineSet& set);

}  // namespace fc
