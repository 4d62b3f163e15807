#include "gpu/extrude/frames.h"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace fc {

namespace {

glm::vec3 perpendicular_to(glm::vec3 t) {
  const glm::vec3 a = glm::abs(t);
  const glm::vec3 e = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  return glm::normalize(glm::cross(t, e));
}

// n made unit and perpendicular to unit t; `fallback` when n is (nearly) along t.
glm::vec3 orthonormalize(glm::vec3 n, glm::vec3 t, glm::vec3 fallback) {
  const glm::vec3 m = n - glm::dot(n, t) * t;
  const float l = glm::length(m);
  return l > 1e-6f ? m / l : fallback;
}

// Unit tangents: central differences, falling back to one-sided ones and then to the previous
// tangent where points repeat or the line doubles back on itself.
void line_tangents(const glm::vec3* x, int n, glm::vec3* t) {
  glm::vec3 last(1, 0, 0);
  bool have = false;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 candidates[3] = {x[std::min(i + 1, n - 1)] - x[std::max(i - 1, 0)],
                                     x[std::min(i + 1, n - 1)] - x[i], x[i] - x[std::max(i - 1, 0)]};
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

void rotation_minimizing(const glm::vec3* x, const glm::vec3* t, int n, glm::vec3* r) {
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

}  // namespace

LineFrames compute_frames(const LineSet& lines, FrameSource source, const Backend& backend) {
  validate(lines);
  if (source == FrameSource::Traced && lines.normals.empty()) {
    throw std::invalid_argument("traced frames need line normals: trace with --frame linearized or companion");
  }
  const std::size_t nv = lines.vertex_count();
  LineFrames f;
  f.tangents.resize(nv);
  f.normals.resize(nv);
  f.binormals.resize(nv);
  parallel_for(backend, std::int64_t(lines.line_count()), 16, [&](std::int64_t l) {
    const std::uint32_t b = lines.offsets[l];
    const int n = int(lines.line_size(std::size_t(l)));
    if (n == 0) return;
    const glm::vec3* x = lines.positions.data() + b;
    glm::vec3* t = f.tangents.data() + b;
    glm::vec3* r = f.normals.data() + b;
    line_tangents(x, n, t);
    if (source == FrameSource::RotationMinimizing) {
      rotation_minimizing(x, t, n, r);
    } else {
      const glm::vec3* traced = lines.normals.data() + b;
      for (int i = 0; i < n; ++i) r[i] = orthonormalize(traced[i], t[i], i > 0 ? orthonormalize(r[i - 1], t[i], perpendicular_to(t[i])) : perpendicular_to(t[i]));
    }
    for (int i = 0; i < n; ++i) f.binormals[b + std::size_t(i)] = glm::cross(t[i], r[i]);
  });
  return f;
}

}  // namespace fc
