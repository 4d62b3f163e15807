#pragma once
// A traveled-distance table (geometric-flow paper §4.2, Fig. 5) as plain data: built by
// gpu/distance, sampled by the renderer as a 3D texture and by tests through lookup().
#include <vector>

namespace fc {

struct DistanceTable {
  int size = 0;    // entries per angle; entry (i, j) is psi_in = angle(i), psi_out = angle(j)
  int layers = 0;  // 1 for a single glyph
  float radius = 0.f;              // bounding circle in glyph units, shared by every layer
  std::vector<float> layer_values; // attribute value of each layer, increasing
  std::vector<float> distances;    // layers * size * size, psi_in fastest

  // Entry centres: angle(i) = -pi + (i + 0.5) * 2pi / size, so texture coordinate
  // (psi + pi) / 2pi samples them as a GL_REPEAT texture would.
  float angle(int i) const;
  bool operator==(const DistanceTable&) const = default;
  float at(int layer, int i_in, int j_out) const {
    return distances[(std::size_t(layer) * std::size_t(size) + std::size_t(j_out)) * std::size_t(size) + std::size_t(i_in)];
  }
};

// Bilinear in the angles (periodic), linear between layers at attribute value x: what the
// renderer's 3D texture lookup returns.
float lookup(const DistanceTable& t, float psi_in, float psi_out, float x = 0.f);

}  // namespace fc
