#pragma once
// Per-line and per-vertex functions behind compute_curve_attributes / compute_field_attributes.
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/field_view.h"
#include "core/host_device.h"

namespace fc {

struct CurveOutputs {  // per-vertex arrays, indexed like positions
  float* arc_length;
  float* t;
  float* curvature;
  float* torsion;
};

struct LineStats {  // per-line arrays
  float* length;
  float* vertex_count;
  float* curvature_min; float* curvature_max; float* curvature_mean;
  float* torsion_min; float* torsion_max; float* torsion_mean;
  float* segment_min; float* segment_max; float* segment_mean;
};

struct Derivs {
  glm::vec3 d1{0.f}, d2{0.f};
};

// First and second derivative with respect to arc length at interior vertex i (1 <= i <= n-2)
// by the non-uniform three-point stencil.
FC_HOST_DEVICE inline Derivs derivs_at(const glm::vec3* r, const float* s, int i) {
  const float h1 = s[i] - s[i - 1], h2 = s[i + 1] - s[i];
  Derivs d;
  if (!(h1 > 0.f && h2 > 0.f)) return d;  // repeated point: no direction here
  const glm::vec3 a = r[i] - r[i - 1], b = r[i + 1] - r[i];
  const float den = h1 * h2 * (h1 + h2);
  d.d1 = (h1 * h1 * b + h2 * h2 * a) / den;
  d.d2 = 2.f * (h1 * b - h2 * a) / den;
  return d;
}

FC_HOST_DEVICE inline int clamp_index(int i, int lo, int hi) { return i < lo ? lo : (i > hi ? hi : i); }

// Fills arc length, t, curvature and torsion for one line of n points.
FC_HOST_DEVICE inline void curve_attributes_of_line(const glm::vec3* r, int n, CurveOutputs o,
                                                    std::int64_t first) {
  float* s = o.arc_length + first;
  s[0] = 0.f;
  float scale = 0.f;  // largest coordinate: sets the float noise floor for curvature
  for (int i = 0; i < n; ++i) {
    if (i > 0) s[i] = s[i - 1] + glm::length(r[i] - r[i - 1]);
    const glm::vec3 a = glm::abs(r[i]);
    scale = glm::max(scale, glm::max(a.x, glm::max(a.y, a.z)));
  }
  const float length = s[n - 1];
  for (int i = 0; i < n; ++i) {
    o.t[first + i] = length > 0.f ? s[i] / length : 0.f;
    float kappa = 0.f, tau = 0.f;
    if (n >= 3) {
      const Derivs d = derivs_at(r, s, clamp_index(i, 1, n - 2));
      const glm::vec3 c = glm::cross(d.d1, d.d2);
      const float sp = glm::length(d.d1);
      if (sp > 0.f) kappa = glm::length(c) / (sp * sp * sp);
      // Torsion needs d2 at the neighbours; below the noise floor of float positions the
      // curve is straight and torsion is undefined (reported 0).
      const int a = clamp_index(i - 1, 1, n - 2), b = clamp_index(i + 1, 1, n - 2);
      const int j = clamp_index(i, 1, n - 2);
      const float h = glm::max(s[j + 1] - s[j], s[j] - s[j - 1]);
      const float noise = h > 0.f ? 1e-5f * glm::max(scale, 1e-30f) / (h * h) : 3.4e38f;
      if (b > a && kappa > noise) {
        const glm::vec3 d3 = (derivs_at(r, s, b).d2 - derivs_at(r, s, a).d2) / (s[b] - s[a]);
        tau = std::fabs(glm::dot(c, d3)) / glm::dot(c, c);
      }
    }
    o.curvature[first + i] = kappa;
    o.torsion[first + i] = tau;
  }
}

FC_HOST_DEVICE inline void line_stats_of_line(const glm::vec3* r, int n, const float* kappa,
                                              const float* tau, const float* s, LineStats o,
                                              std::int64_t line) {
  float kmin = 3.4e38f, kmax = 0.f, ksum = 0.f, tmin = 3.4e38f, tmax = 0.f, tsum = 0.f;
  for (int i = 0; i < n; ++i) {
    kmin = glm::min(kmin, kappa[i]); kmax = glm::max(kmax, kappa[i]); ksum += kappa[i];
    tmin = glm::min(tmin, tau[i]); tmax = glm::max(tmax, tau[i]); tsum += tau[i];
  }
  float smin = 3.4e38f, smax = 0.f;
  for (int i = 1; i < n; ++i) {
    const float d = glm::length(r[i] - r[i - 1]);
    smin = glm::min(smin, d);
    smax = glm::max(smax, d);
  }
  const float length = n > 0 ? s[n - 1] : 0.f;
  o.length[line] = length;
  o.vertex_count[line] = float(n);
  o.curvature_min[line] = n ? kmin : 0.f; o.curvature_max[line] = kmax; o.curvature_mean[line] = n ? ksum / float(n) : 0.f;
  o.torsion_min[line] = n ? tmin : 0.f; o.torsion_max[line] = tmax; o.torsion_mean[line] = n ? tsum / float(n) : 0.f;
  o.segment_min[line] = n > 1 ? smin : 0.f;
  o.segment_max[line] = smax;
  o.segment_mean[line] = n > 1 ? length / float(n - 1) : 0.f;
}

// The curl at grid point (x, y, z) by central differences of the grid samples (one-sided on the
// boundary): the vorticity field, computed once so each line vertex needs one more sample.
FC_HOST_DEVICE inline glm::vec3 curl_at_grid_point(const FieldView& f, int x, int y, int z) {
  const int idx[3] = {x, y, z}, dims[3] = {f.nx, f.ny, f.nz};
  const std::int64_t stride[3] = {1, f.nx, std::int64_t(f.nx) * f.ny};
  const std::int64_t at = x + stride[1] * y + stride[2] * z;
  glm::vec3 d[3];  // d[a] = dv/dx_a
  for (int a = 0; a < 3; ++a) {
    const std::int64_t lo = idx[a] > 0 ? at - stride[a] : at, hi = idx[a] + 1 < dims[a] ? at + stride[a] : at;
    const float* vl = f.data + 3 * lo;
    const float* vh = f.data + 3 * hi;
    const float h = float(hi - lo) / float(stride[a]) * f.spacing[a];
    d[a] = glm::vec3(vh[0] - vl[0], vh[1] - vl[1], vh[2] - vl[2]) / h;
  }
  return glm::vec3(d[1].z - d[2].y, d[2].x - d[0].z, d[0].y - d[1].x);
}

// Velocity, vorticity magnitude and normalized helicity at point p (curl: the curl field).
FC_HOST_DEVICE inline void field_attributes_at(const FieldView& f, const FieldView& curl, glm::vec3 point, float& speed,
                                float& vorticity, float& helicity) {
  const F4 p = clamp_to_domain(f, f4(point));
  F4 v{}, w{};
  sample(f, p, v);
  sample(curl, p, w);
  speed = length3(v);
  vorticity = length3(w);
  helicity = speed > 0.f && vorticity > 0.f ? dot3(v, w) / (speed * vorticity) : 0.f;
}

}  // namespace fc
