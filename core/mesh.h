#pragma once
// Extruded line geometry (geometric-flow paper §3.5): an indexed triangle mesh whose vertices
// point at rings, one ring per cross-section placed along a line. What the renderer needs per
// cross-section (centerline point and frame for the volumetric lookup, t, the mapped attribute,
// radius, opacity factor, AO) is stored once per ring, not once per mesh vertex.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace fc {

struct Mesh {
  // Per mesh vertex.
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> ring_of_vertex;
  // Triangles, counter-clockwise seen from outside.
  std::vector<std::uint32_t> indices;
  // Per ring (a cross-section, or a cap).
  std::vector<std::uint32_t> ring_line;   // line index in the LineSet
  std::vector<glm::vec3> ring_center;     // centerline point
  std::vector<glm::vec3> ring_normal;     // frame: glyph y axis
  std::vector<glm::vec3> ring_binormal;   // frame: glyph z axis (tangent = normal x binormal)
  std::vector<float> ring_t;              // normalized parameter along the line
  std::vector<float> ring_value;          // the glyph transfer function's attribute, in [0,1]
  std::vector<float> ring_color;          // the colour attribute, in [0,1]; empty: ring_value
  std::vector<float> ring_radius;         // world scale of the glyph
  std::vector<float> ring_opacity;        // longitudinal opacity kernel factor
  std::vector<float> ring_ao;             // ambient occlusion, 1 = open (filled by line AO)
  // Line AO per direction (+x, -x, +y, -y, +z, -z; 0 = open) from the line's vertices, when
  // the lines carry it (ao_px ... ao_nz); empty otherwise.
  std::vector<std::array<float, 6>> ring_occlusion;
  std::vector<float> ring_arc_length;     // Euclidean arc length along the line (pulses); empty: none

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
  std::size_t ring_count() const { return ring_center.size(); }
  bool operator==(const Mesh&) const = default;
};

// Throws std::invalid_argument naming the first inconsistency: per-vertex or per-ring arrays of
// different lengths, indices or ring references out of range, a non-finite position.
void validate(const Mesh& mesh);

}  // namespace fc
