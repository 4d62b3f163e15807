#pragma once
// Per-line functions of the frames (gpu/extrude/frames.h): a line's tangents, then its normals,
// rotation-minimizing (double reflection, Wang et al. 2008) or the traced ones made orthogonal,
// and binormals. Plain pointers: the same bodies run on the CPU pool and in a CUDA kernel.
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

FC_HOST_DEVICE inline glm::vec3 perpendicular_to(glm::vec3 t) {
  const glm::vec3 a = glm::abs(t);
  const glm::vec3 e = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  return glm::normalize(glm::cross(t, e));
}

// n made unit and perpendicular to unit t; `fallback` when n is (nearly) along t.
FC_HOST_DEVICE inline glm::vec3 orthonormalize(glm::vec3 n, glm::vec3 t, glm::vec3 fallback) {
  const glm::vec3 m = n - glm::dot(n, t) * t;
  const float l = glm::length(m);
  return l > 1e-6f ? m / l : fallback;
}

// Unit tangents: central differences, falling back to one-sided ones and then to the previous
// tangent where points repeat or the line doubles back on itself.
FC_HOST_DEVICE inline void line_tangents(const glm::vec3* x, int n, glm::vec3* t) {
  glm::vec3 last(1, 0, 0);
  bool have = false;
  for (int i = 0; i < n; ++i) {
    const int before = i > 0 ? i - 1 : 0, after = i + 1 < n ? i + 1 : n - 1;
    const glm::vec3 candidates[3] = {x[after] - x[before], x[after] - x[i], x[i] - x[before]};
    glm::vec3 d(0.f);
    for (const glm::vec3& c : candidates) {
      const float l = glm::length(c);
      if (l > 1e-12f) {
        d = c / l;
        break;
      }
    }
    if (d == glm::vec3(0.f)) d = last;
    t[i] = d;
    last = d;
    if (!have) {
      // Vertices before the first usable tangent take it too.
      for (int j = 0; j < i; ++j) t[j] = d;
      have = true;
    }
  }
}

FC_HOST_DEVICE inline void rotation_minimizing(const glm::vec3* x, const glm::vec3* t, int n, glm::vec3* r) {
  r[0] = perpendicular_to(t[0]);
  for (int i = 0; i + 1 < n; ++i) {
    const glm::vec3 v1 = x[i + 1] - x[i];
    const float c1 = glm::dot(v1, v1);
    glm::vec3 next = r[i];
    if (c1 > 1e-24f) {
      // Double reflection: reflect (r, t) in the plane bisecting the segment, then in the plane
      // that maps the reflected tangent onto the next tangent.
      const glm::vec3 rl = r[i] - (2.f / c1) * glm::dot(v1, r[i]) * v1;
      const glm::vec3 tl = t[i] - (2.f / c1) * glm::dot(v1, t[i]) * v1;
      const glm::vec3 v2 = t[i + 1] - tl;
      const float c2 = glm::dot(v2, v2);
      next = c2 > 1e-24f ? rl - (2.f / c2) * glm::dot(v2, rl) * v2 : rl;
    }
    r[i + 1] = orthonormalize(next, t[i + 1], orthonormalize(r[i], t[i + 1], perpendicular_to(t[i + 1])));
  }
}

// The frames of one line of n points at x: tangents t, normals r (rotation-minimizing, or from
// `traced` when it is not null) and binormals t x r.
FC_HOST_DEVICE inline void line_frames(const glm::vec3* x, const glm::vec3* traced, int n, glm::vec3* t, glm::vec3* r, glm::vec3* binormal) {
  if (n == 0) return;
  line_tangents(x, n, t);
  if (!traced) {
    rotation_minimizing(x, t, n, r);
  } else {
    for (int i = 0; i < n; ++i) r[i] = orthonormalize(traced[i], t[i], i > 0 ? orthonormalize(r[i - 1], t[i], perpendicular_to(t[i])) : perpendicular_to(t[i]));
  }
  for (int i = 0; i < n; ++i) binormal[i] = glm::cross(t[i], r[i]);
}

}  // namespace fc
