#pragma once
// Per-entry function of the traveled-distance table: the chord between two points on the
// bounding circle, cut by the polygon's edges, summed over the pieces whose midpoints are
// inside (even-odd). Testing midpoints instead of alternating at crossings keeps rays through
// vertices and along edges right.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/host_device.h"

namespace fc {

inline constexpr int kMaxTableGlyphVertices = 1024;

FC_HOST_DEVICE inline bool inside_polygon(const glm::vec2* p, int n, glm::vec2 q) {
  bool in = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    if ((p[i].y > q.y) != (p[j].y > q.y)) {
      const float x = p[j].x + (q.y - p[j].y) * (p[i].x - p[j].x) / (p[i].y - p[j].y);
      if (q.x < x) in = !in;
    }
  }
  return in;
}

// `scratch` holds at least n + 2 floats.
FC_HOST_DEVICE inline float chord_inside_polygon(const glm::vec2* p, int n, glm::vec2 a, glm::vec2 b, float* scratch) {
  const glm::vec2 d = b - a;
  const float len = glm::length(d);
  if (!(len > 0.f)) return 0.f;
  int k = 0;
  scratch[k++] = 0.f;
  for (int i = 0; i < n; ++i) {
    const glm::vec2 e0 = p[i], e = p[(i + 1) % n] - e0;
    const float den = d.x * e.y - d.y * e.x;
    if (den == 0.f) continue;  // parallel: the midpoint tests handle overlap
    const glm::vec2 w = e0 - a;
    const float s = (w.x * e.y - w.y * e.x) / den;  // along the chord
    const float t = (w.x * d.y - w.y * d.x) / den;  // along the edge
    if (s > 0.f && s < 1.f && t >= 0.f && t <= 1.f) scratch[k++] = s;
  }
  scratch[k++] = 1.f;
  for (int i = 1; i < k; ++i) {  // insertion sort: a handful of crossings
    const float v = scratch[i];
    int j = i - 1;
    while (j >= 0 && scratch[j] > v) {
      scratch[j + 1] = scratch[j];
      --j;
    }
    scratch[j + 1] = v;
  }
  float inside = 0.f;
  for (int i = 0; i + 1 < k; ++i) {
    const float s0 = scratch[i], s1 = scratch[i + 1];
    if (s1 - s0 <= 0.f) continue;
    if (inside_polygon(p, n, a + (0.5f * (s0 + s1)) * d)) inside += s1 - s0;
  }
  return inside * len;
}

// Entry e of a size x size table for the polygon p on the circle of radius R: the chord from
// the angle of column e % size to that of row e / size (cell centres over [-pi, pi)). `scratch`
// holds at least n + 2 floats.
FC_HOST_DEVICE inline float distance_entry(const glm::vec2* p, int n, float R, int size, std::int64_t e, float* scratch) {
  constexpr float kPi = 3.14159265358979323846f;
  const int i = int(e % size), j = int(e / size);
  const float step = 2.f * kPi / float(size);
  const float a_in = -kPi + (float(i) + 0.5f) * step, a_out = -kPi + (float(j) + 0.5f) * step;
  return chord_inside_polygon(p, n, R * glm::vec2(std::cos(a_in), std::sin(a_in)), R * glm::vec2(std::cos(a_out), std::sin(a_out)), scratch);
}

}  // namespace fc
