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

// A run of a mesh's triangles, in index order, and the box their vertices span: a channel draws
// only the chunks its frustum meets (renderer/surface_buffers.h). In a closed mesh, also the box
// of the closed pieces (lines) its triangles belong to: where that box lies wholly beyond the
// near plane (and a depth cut-off), no back face of the chunk can show, and a pass may cull
// them; nearer, the clipped pieces are open and their insides show.
struct MeshChunk {
  std::uint32_t first_index = 0, index_count = 0;
  glm::vec3 lo{0.f}, hi{0.f};
  glm::vec3 pieces_lo{0.f}, pieces_hi{0.f};
  bool operator==(const MeshChunk&) const = default;
};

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
  // Every triangle's back is hidden behind the mesh's own front faces (extruded glyphs: closed
  // polygons, with caps closing every segment), so a pass may cull back faces.
  bool closed = false;
  // The triangles cut into runs that cover the index buffer in order (gpu/mesh/mesh_chunks.h);
  // empty: the whole mesh is one, never culled.
  std::vector<MeshChunk> chunks;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
  std::size_t ring_count() const { return ring_center.size(); }
  bool operator==(const Mesh&) const = default;
};

// Throws std::invalid_argument naming the first inconsistency: per-vertex or per-ring arrays of
// different lengths, indices or ring references out of range, a non-finite position, chunks
// that do not cover the triangles in order or whose box leaves out one of their vertices.
void validate(const Mesh& mesh);

}  // namespace fc
