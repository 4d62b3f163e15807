#pragma once
// Traveled-distance tables (geometric-flow paper §4.2, Fig. 5): for each pair of entry and exit
// angles (psi_in, psi_out) on a glyph's bounding circle, the length of that chord inside the
// glyph. Morphing transfer functions get a stack of tables, `intermediates` shapes between each
// pair of neighbouring stops (trilinear lookup). One element per table entry, computed on the
// backend.
#include <vector>

#include "core/glyph.h"
#include "gpu/backend/backend.h"

namespace fc {

inline constexpr int kMaxTableGlyphVertices = 1024;

struct DistanceTable {
  int size = 0;    // entries per angle; entry (i, j) is psi_in = angle(i), psi_out = angle(j)
  int layers = 0;  // 1 for a single glyph
  float radius = 0.f;              // bounding circle in glyph units, shared by every layer
  std::vector<float> layer_values; // attribute value of each layer, increasing
  std::vector<float> distances;    // layers * size * size, psi_in fastest

  // Entry centres: angle(i) = -pi + (i + 0.5) * 2pi / size, so texture coordinate
  // (psi + pi) / 2pi samples them as a GL_REPEAT texture would.
  float angle(int i) const;
  float at(int layer, int i_in, int j_out) const {
    return distances[(std::size_t(layer) * std::size_t(size) + std::size_t(j_out)) * std::size_t(size) + std::size_t(i_in)];
  }
};

// Length of the chord a -> b inside the polygon (even-odd rule), exact.
float chord_inside(const Glyph& g, glm::vec2 a, glm::vec2 b);

// Throws std::invalid_argument for an invalid glyph (validate), more than
// kMaxTableGlyphVertices vertices, or size < 2.
DistanceTable build_distance_table(const Glyph& glyph, int size, const Backend& backend);
DistanceTable build_distance_table(const GlyphTransferFunction& tf, int size, int intermediates,
                                   const Backend& backend);

// Bilinear in the angles (periodic), linear between layers at attribute value x: what the
// renderer's 3D texture lookup returns.
float lookup(const DistanceTable& t, float psi_in, float psi_out, float x = 0.f);

}  // namespace fc
