#pragma once
// Chunks of a mesh for culling per channel (renderer/surface_buffers.h): the triangles cut, in
// index order, into runs of a fixed size, each with the box of its vertices. Extrusion emits a
// line's rings one after the other, so a run is a stretch of one or two lines and its box is
// tight; a tile of a wall then draws about the share of the scene it sees.
#include <cstdint>

#include "core/mesh.h"
#include "gpu/backend/backend.h"

namespace fc {

// 32 rings of a 16-sided tube: boxes tight enough along curved lines that a tile of a 4 x 3 wall
// draws 11 % of the tornado tubes (2048: 14 %, 512: 9 %), and a channel's runs of visible chunks
// a few hundred draws at most (bench channels: faster per tile than 2048).
inline constexpr std::uint32_t kTrianglesPerChunk = 1024;

// Sets mesh.chunks (none for a mesh without triangles), with the boxes of their closed pieces
// where mesh.closed is set (set it first). Throws std::invalid_argument for a chunk size of 0.
void chunk_mesh(Mesh& mesh, const Backend& backend, std::uint32_t triangles_per_chunk = kTrianglesPerChunk);

}  // namespace fc
