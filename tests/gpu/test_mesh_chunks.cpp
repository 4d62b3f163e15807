// Chunks of a mesh: they cover its triangles in order, each box is exactly the extent of its
// vertices, the box of a closed mesh's pieces holds every line the chunk touches, and bad chunks
// are refused by name.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/common.hpp>

#include "core/glyph.h"
#include "gpu/attributes/curve_attributes.h"
#include "gpu/extrude/extrude.h"
#include "gpu/mesh/mesh_chunks.h"

namespace fc {
namespace {

// Three lines: two long helices and a short straight one.
LineSet three_lines() {
  LineSet lines;
  for (int l = 0; l < 2; ++l) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 60; ++i) {
      const float a = 0.2f * float(i);
      pts.push_back({std::cos(a) + 3.f * float(l), std::sin(a), 0.05f * float(i)});
    }
    append_line(lines, pts.data(), pts.size());
  }
  const glm::vec3 straight[] = {{-2, 0, 0}, {-2, 1, 0}};
  append_line(lines, straight, 2);
  compute_curve_attributes(lines, Backend::cpu(1));
  return lines;
}

ExtrudeParams tube_params() {
  ExtrudeParams p;
  p.radius = 0.1f;
  p.glyph_attribute = "t";
  return p;
}

TEST(MeshChunks, CoverTheTrianglesInOrderWithTheirExactBoxes) {
  const Backend backend = Backend::cpu(2);
  const ExtrudeParams p = tube_params();
  Mesh mesh = extrude_lines(three_lines(), p, backend);
  EXPECT_TRUE(mesh.closed) << "extruded glyphs are closed, with caps";
  ASSERT_GT(mesh.chunks.size(), 1u);
  chunk_mesh(mesh, backend, 100);
  ASSERT_EQ(mesh.chunks.size(), (mesh.triangle_count() + 99) / 100);
  EXPECT_NO_THROW(validate(mesh));
  // Each line's box, from its vertices.
  std::vector<glm::vec3> line_lo(3, glm::vec3(1e30f)), line_hi(3, glm::vec3(-1e30f));
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const std::uint32_t l = mesh.ring_line[mesh.ring_of_vertex[v]];
    line_lo[l] = glm::min(line_lo[l], mesh.positions[v]);
    line_hi[l] = glm::max(line_hi[l], mesh.positions[v]);
  }
  std::uint32_t next = 0;
  for (const MeshChunk& c : mesh.chunks) {
    EXPECT_EQ(c.first_index, next);
    EXPECT_EQ(c.index_count, std::min<std::uint32_t>(300, std::uint32_t(mesh.indices.size()) - next));
    next += c.index_count;
    glm::vec3 lo(1e30f), hi(-1e30f), pieces_lo(1e30f), pieces_hi(-1e30f);
    for (std::uint32_t i = c.first_index; i < c.first_index + c.index_count; ++i) {
      const glm::vec3& q = mesh.positions[mesh.indices[i]];
      lo = glm::min(lo, q), hi = glm::max(hi, q);
      const std::uint32_t l = mesh.ring_line[mesh.ring_of_vertex[mesh.indices[i]]];
      pieces_lo = glm::min(pieces_lo, line_lo[l]), pieces_hi = glm::max(pieces_hi, line_hi[l]);
    }
    EXPECT_EQ(c.lo, lo);
    EXPECT_EQ(c.hi, hi);
    EXPECT_EQ(c.pieces_lo, pieces_lo) << "the box of the whole lines the chunk touches";
    EXPECT_EQ(c.pieces_hi, pieces_hi);
  }
  EXPECT_EQ(next, mesh.indices.size());
  // The same chunks on one thread as on two.
  Mesh again = mesh;
  chunk_mesh(again, Backend::cpu(1), 100);
  EXPECT_EQ(again.chunks, mesh.chunks);
  EXPECT_THROW(chunk_mesh(again, backend, 0), std::invalid_argument);
}

TEST(MeshChunks, OpenMeshesGetChunksButNoClosedPieces) {
  const Backend backend = Backend::cpu(1);
  const ExtrudeParams p = tube_params();
  const Mesh ribbons = extrude_ribbons(three_lines(), p, backend);
  EXPECT_FALSE(ribbons.closed) << "ribbon strips are seen from both sides";
  ASSERT_FALSE(ribbons.chunks.empty());
  for (const MeshChunk& c : ribbons.chunks) {
    EXPECT_EQ(c.pieces_lo, c.lo);
    EXPECT_EQ(c.pieces_hi, c.hi);
  }
  EXPECT_NO_THROW(validate(ribbons));
  Mesh empty;
  chunk_mesh(empty, backend);
  EXPECT_TRUE(empty.chunks.empty());
}

TEST(MeshChunks, ValidationNamesTheFirstBadChunk) {
  const Backend backend = Backend::cpu(1);
  const ExtrudeParams p = tube_params();
  Mesh mesh = extrude_lines(three_lines(), p, backend);
  chunk_mesh(mesh, backend, 50);
  auto message = [](const Mesh& m) {
    try {
      validate(m);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("valid");
  };
  Mesh gap = mesh;
  gap.chunks[2].first_index += 3;
  gap.chunks[2].index_count -= 3;
  EXPECT_EQ(message(gap), "mesh: chunk 2 starts at index " + std::to_string(mesh.chunks[2].first_index + 3) + ", not " +
                              std::to_string(mesh.chunks[2].first_index));
  Mesh short_end = mesh;
  short_end.chunks.pop_back();
  EXPECT_NE(message(short_end).find("the chunks end at index"), std::string::npos) << message(short_end);
  Mesh past = mesh;
  past.chunks.back().index_count += 3;
  EXPECT_NE(message(past).find("is not whole triangles"), std::string::npos) << message(past);
  Mesh small = mesh;
  small.chunks[1].lo.z += 0.05f;
  EXPECT_NE(message(small).find("mesh: chunk 1's box leaves out vertex"), std::string::npos) << message(small);
  Mesh pieces = mesh;
  pieces.chunks[3].pieces_hi = pieces.chunks[3].pieces_lo;
  EXPECT_NE(message(pieces).find("mesh: chunk 3's box of pieces leaves out vertex"), std::string::npos) << message(pieces);
}

}  // namespace
}  // namespace fc
