#pragma once
// Where a segment meets a termination surface, and the surface's (u, v) there (implicit-flow-
// volumes paper §3, §5): the rectangle's edges, the disc's planar coordinates, the sphere's
// longitude and polar angle, the cylinder's angle and height, a box face's two other axes. The
// implicit flow's advection (gpu/implicit/implicit_kernels.h) and painting in the 3D view
// (console) use the same functions, so a stroke lands where the flow reads it.
#include <cmath>
#include <optional>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"
#include "core/implicit_params.h"

namespace fc {

// Where segment a -> b first meets a surface: s in [0, 1] along it, and (u, v) there.
struct SurfaceHit {
  float s = 2.f;  // > 1: no hit
  float u = 0.f, v = 0.f;
};

inline constexpr float kTwoPi = 6.28318530717958647692f;

// An orthonormal basis of the plane perpendicular to unit n (the disc's and the cylinder's
// angle origin): e1 along the world axis least aligned with n, made perpendicular.
FC_HOST_DEVICE inline void disc_basis(glm::vec3 n, glm::vec3& e1, glm::vec3& e2) {
  const glm::vec3 a = glm::abs(n);
  const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  e1 = glm::normalize(axis - glm::dot(axis, n) * n);
  e2 = glm::cross(n, e1);
}

FC_HOST_DEVICE inline float turn_of(float y, float x) {  // atan2 as a fraction of a turn in [0, 1), 0 at -x
  const float t = std::atan2(y, x) / kTwoPi + 0.5f;
  return t >= 1.f ? 0.f : t;
}

// Plane crossing of a -> b with signed distances da, db: s of the first touch.
FC_HOST_DEVICE inline float plane_crossing(float da, float db) {
  if (da == 0.f) return 0.f;
  if ((da > 0.f) == (db > 0.f) && db != 0.f) return 2.f;
  return da / (da - db);
}

// Smallest root in [0, 1] of A s^2 + B s + C (C: the start's value; 0 means on the surface).
FC_HOST_DEVICE inline float first_root(float A, float B, float C) {
  if (C == 0.f) return 0.f;
  if (std::fabs(A) < 1e-30f) {
    if (B == 0.f) return 2.f;
    const float s = -C / B;
    return s >= 0.f && s <= 1.f ? s : 2.f;
  }
  const float disc = B * B - 4.f * A * C;
  if (disc < 0.f) return 2.f;
  const float q = std::sqrt(disc);
  // Both roots without cancellation.
  const float t = -0.5f * (B + (B >= 0.f ? q : -q));
  float s0 = t / A, s1 = t != 0.f ? C / t : s0;
  if (s0 > s1) { const float x = s0; s0 = s1; s1 = x; }
  if (s0 >= 0.f && s0 <= 1.f) return s0;
  if (s1 >= 0.f && s1 <= 1.f) return s1;
  return 2.f;
}

// Rectangle, disc, sphere or cylinder (faces are the domain's boundary: see advect_sample).
FC_HOST_DEVICE inline SurfaceHit hit_surface(const TerminationSurface& m, glm::vec3 a, glm::vec3 b) {
  SurfaceHit h;
  const glm::vec3 d = b - a;
  switch (m.kind) {
    case SurfaceKind::Rectangle: {
      const glm::vec3 n = glm::cross(m.edge_u, m.edge_v);
      const float s = plane_crossing(glm::dot(a - m.origin, n), glm::dot(b - m.origin, n));
      if (s > 1.f) return h;
      const glm::vec3 x = a + s * d - m.origin;
      const float u = glm::dot(x, m.edge_u) / glm::dot(m.edge_u, m.edge_u), v = glm::dot(x, m.edge_v) / glm::dot(m.edge_v, m.edge_v);
      if (u < 0.f || u > 1.f || v < 0.f || v > 1.f) return h;
      return {s, u, v};
    }
    case SurfaceKind::Disc: {
      const float s = plane_crossing(glm::dot(a - m.centre, m.normal), glm::dot(b - m.centre, m.normal));
      if (s > 1.f) return h;
      const glm::vec3 x = a + s * d - m.centre;
      glm::vec3 e1, e2;
      disc_basis(m.normal, e1, e2);
      const float x1 = glm::dot(x, e1), x2 = glm::dot(x, e2);
      if (x1 * x1 + x2 * x2 > m.radius * m.radius) return h;
      return {s, 0.5f + 0.5f * x1 / m.radius, 0.5f + 0.5f * x2 / m.radius};
    }
    case SurfaceKind::Sphere: {
      const glm::vec3 ac = a - m.centre;
      const float s = first_root(glm::dot(d, d), 2.f * glm::dot(ac, d), glm::dot(ac, ac) - m.radius * m.radius);
      if (s > 1.f) return h;
      const glm::vec3 x = glm::normalize(a + s * d - m.centre);
      return {s, turn_of(x.y, x.x), std::acos(glm::clamp(x.z, -1.f, 1.f)) / (kTwoPi * 0.5f)};
    }
    case SurfaceKind::Cylinder: {
      const float length2 = glm::dot(m.axis, m.axis);
      const glm::vec3 w = m.axis / std::sqrt(length2);
      const glm::vec3 ac = a - m.centre;
      const glm::vec3 ap = ac - glm::dot(ac, w) * w, dp = d - glm::dot(d, w) * w;  // perpendicular to the axis
      const float s = first_root(glm::dot(dp, dp), 2.f * glm::dot(ap, dp), glm::dot(ap, ap) - m.radius * m.radius);
      if (s > 1.f) return h;
      const glm::vec3 x = ac + s * d;
      const float v = glm::dot(x, m.axis) / length2;
      if (v < 0.f || v > 1.f) return h;
      glm::vec3 e1, e2;
      disc_basis(w, e1, e2);
      return {s, turn_of(glm::dot(x, e2), glm::dot(x, e1)), v};
    }
    case SurfaceKind::Face: return h;
  }
  return h;
}

// (u, v) of a point on face `face` of the box [lo, hi].
FC_HOST_DEVICE inline void face_uv(int face, glm::vec3 p, glm::vec3 lo, glm::vec3 hi, float& u, float& v) {
  const int axis = face / 2, a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  u = glm::clamp((p[a1] - lo[a1]) / (hi[a1] - lo[a1]), 0.f, 1.f);
  v = glm::clamp((p[a2] - lo[a2]) / (hi[a2] - lo[a2]), 0.f, 1.f);
}

// The face of the box [lo, hi] a boundary point p lies on (the nearest).
FC_HOST_DEVICE inline int face_of(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
  int best = 0;
  float nearest = 3.4e38f;
  for (int a = 0; a < 3; ++a) {
    const float scale = hi[a] - lo[a];
    const float dl = std::fabs(p[a] - lo[a]) / scale, dh = std::fabs(hi[a] - p[a]) / scale;
    if (dl < nearest) nearest = dl, best = 2 * a;
    if (dh < nearest) nearest = dh, best = 2 * a + 1;
  }
  return best;
}

// The first point of the ray o + x d (x in [0, reach]) on the surface, with its (u, v); a face is
// of the box [lo, hi]. None when the ray misses it.
inline std::optional<SurfaceHit> ray_hit(const TerminationSurface& m, glm::vec3 lo, glm::vec3 hi, glm::vec3 o, glm::vec3 d, float reach) {
  if (m.kind != SurfaceKind::Face) {
    const SurfaceHit h = hit_surface(m, o, o + reach * d);
    if (h.s > 1.f) return std::nullopt;
    return h;
  }
  const int axis = m.face / 2;
  const float plane = m.face % 2 ? hi[axis] : lo[axis];
  if (d[axis] == 0.f) return std::nullopt;
  const float x = (plane - o[axis]) / d[axis];
  if (!(x >= 0.f && x <= reach)) return std::nullopt;
  const glm::vec3 p = o + x * d;
  for (int a = 0; a < 3; ++a)
    if (a != axis && (p[a] < lo[a] || p[a] > hi[a])) return std::nullopt;
  SurfaceHit h{x / reach, 0.f, 0.f};
  face_uv(m.face, p, lo, hi, h.u, h.v);
  return h;
}

}  // namespace fc
