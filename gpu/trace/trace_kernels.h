#pragma once
// Per-element tracing functions: one particle, one direction. No allocation, no exceptions, no
// std containers, so the same code runs in the CPU backend's loop and (later) a CUDA kernel.
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/field_view.h"
#include "core/host_device.h"
#include "gpu/trace/trace_params.h"

namespace fc {

// TraceParams with every length resolved to world units.
struct TraceConfig {
  Integrator integrator = Integrator::Rk4;
  float h = 0.f, h_min = 0.f, h_max = 0.f;  // step lengths
  float tolerance = 0.f;                    // RK45 position error per step
  float offset = 0.f;                       // companion distance (0: no frame tracking)
  float max_length = 0.f;
  float min_speed = 0.f;
  int max_steps = 0;
};

// Where one direction of one line is written: point k (k = 1, 2, ...) goes to
// positions[k * stride]; the seed itself (k = 0) is written by the caller.
struct LineCursor {
  glm::vec3* positions = nullptr;
  glm::vec3* normals = nullptr;  // null when frames are not tracked
  int stride = 1;                // +1 forward, -1 backward
};

struct DirectionResult {
  int points = 0;  // points written after the seed
  StopReason reason = StopReason::MaxSteps;
};

FC_HOST_DEVICE inline bool finite3(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The point where segment p->q (p inside, q outside) leaves the domain box, placed exactly on
// the face it crosses.
FC_HOST_DEVICE inline glm::vec3 clip_to_boundary(const FieldView& f, glm::vec3 p, glm::vec3 q) {
  float s = 1.f;
  int axis = -1;
  float face = 0.f;
  for (int a = 0; a < 3; ++a) {
    const float d = q[a] - p[a];
    if (q[a] > f.upper[a] && d > 0.f) {
      const float sa = (f.upper[a] - p[a]) / d;
      if (sa < s) { s = sa; axis = a; face = f.upper[a]; }
    } else if (q[a] < f.origin[a] && d < 0.f) {
      const float sa = (f.origin[a] - p[a]) / d;
      if (sa < s) { s = sa; axis = a; face = f.origin[a]; }
    }
  }
  s = s < 0.f ? 0.f : s;
  glm::vec3 r = p + s * (q - p);
  if (axis >= 0) r[axis] = face;
  return clamp_to_domain(f, r);
}

// Distance from p (inside) along unit direction d to the domain boundary.
FC_HOST_DEVICE inline float distance_to_boundary(const FieldView& f, glm::vec3 p, glm::vec3 d) {
  float s = 3.4e38f;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0.f) s = glm::min(s, (f.upper[a] - p[a]) / d[a]);
    if (d[a] < 0.f) s = glm::min(s, (f.origin[a] - p[a]) / d[a]);
  }
  return s < 0.f ? 0.f : s;
}

// Classic RK4 from p with k1 = v(p) already known.
FC_HOST_DEVICE inline SampleStatus rk4_step(const FieldView& f, glm::vec3 p, glm::vec3 k1, float dt,
                                            glm::vec3& out) {
  glm::vec3 k2, k3, k4;
  if (sample(f, p + (0.5f * dt) * k1, k2) != SampleStatus::Ok) return SampleStatus::Outside;
  if (sample(f, p + (0.5f * dt) * k2, k3) != SampleStatus::Ok) return SampleStatus::Outside;
  if (sample(f, p + dt * k3, k4) != SampleStatus::Ok) return SampleStatus::Outside;
  out = p + (dt * (1.f / 6.f)) * (k1 + 2.f * (k2 + k3) + k4);
  return SampleStatus::Ok;
}

// One Dormand-Prince 5(4) attempt from p with k1 = v(p). On success `out` is the 5th-order
// point, `k_out` = v(out) (first-same-as-last), `err` the norm of the 5th-4th order difference.
// Returns Outside if a stage left the domain; `last_stage_outside` tells whether only the final
// point (out) did, in which case `out` is still valid.
FC_HOST_DEVICE inline SampleStatus dopri5_step(const FieldView& f, glm::vec3 p, glm::vec3 k1,
                                               float dt, glm::vec3& out, glm::vec3& k_out,
                                               float& err, bool& last_stage_outside) {
  last_stage_outside = false;
  glm::vec3 k2, k3, k4, k5, k6, k7;
  if (sample(f, p + dt * (0.2f * k1), k2) != SampleStatus::Ok) return SampleStatus::Outside;
  if (sample(f, p + dt * ((3.f / 40.f) * k1 + (9.f / 40.f) * k2), k3) != SampleStatus::Ok)
    return SampleStatus::Outside;
  if (sample(f, p + dt * ((44.f / 45.f) * k1 - (56.f / 15.f) * k2 + (32.f / 9.f) * k3), k4) !=
      SampleStatus::Ok)
    return SampleStatus::Outside;
  if (sample(f,
             p + dt * ((19372.f / 6561.f) * k1 - (25360.f / 2187.f) * k2 +
                       (64448.f / 6561.f) * k3 - (212.f / 729.f) * k4),
             k5) != SampleStatus::Ok)
    return SampleStatus::Outside;
  if (sample(f,
             p + dt * ((9017.f / 3168.f) * k1 - (355.f / 33.f) * k2 + (46732.f / 5247.f) * k3 +
                       (49.f / 176.f) * k4 - (5103.f / 18656.f) * k5),
             k6) != SampleStatus::Ok)
    return SampleStatus::Outside;
  out = p + dt * ((35.f / 384.f) * k1 + (500.f / 1113.f) * k3 + (125.f / 192.f) * k4 -
                  (2187.f / 6784.f) * k5 + (11.f / 84.f) * k6);
  if (sample(f, out, k7) != SampleStatus::Ok) {
    last_stage_outside = true;
    return SampleStatus::Outside;
  }
  const glm::vec3 e = dt * ((71.f / 57600.f) * k1 - (71.f / 16695.f) * k3 + (71.f / 1920.f) * k4 -
                            (17253.f / 339200.f) * k5 + (22.f / 525.f) * k6 - (1.f / 40.f) * k7);
  err = glm::length(e);
  k_out = k7;
  return SampleStatus::Ok;
}

// Any unit vector perpendicular to t (|t| > 0).
FC_HOST_DEVICE inline glm::vec3 any_perpendicular(glm::vec3 t) {
  const glm::vec3 a = glm::abs(t);
  const glm::vec3 e = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                      : a.y <= a.z            ? glm::vec3(0, 1, 0)
                                              : glm::vec3(0, 0, 1);
  return glm::normalize(glm::cross(t, e));
}

// n made perpendicular to the unit tangent t (parallel transport's projection step).
FC_HOST_DEVICE inline glm::vec3 transport_normal(glm::vec3 n, glm::vec3 t) {
  const glm::vec3 m = n - glm::dot(n, t) * t;
  const float l = glm::length(m);
  return l > 1e-6f ? m / l : any_perpendicular(t);
}

// Two-particle frame tracking [Tel07]: the companion q, kept at distance `offset` from p
// perpendicular to the flow, is advected with the same time step; the direction from the new
// p to the new q is the ribbon normal. The companion is re-placed at exactly `offset` after each
// step so it never drifts onto a different streamline far away. Falls back to parallel transport
// where the companion leaves the domain.
FC_HOST_DEVICE inline glm::vec3 advance_companion(const FieldView& f, glm::vec3& q, glm::vec3 n,
                                                  float dt, glm::vec3 p_new, glm::vec3 t_new,
                                                  float offset) {
  glm::vec3 kq, q_new;
  glm::vec3 n_new;
  if (sample(f, q, kq) == SampleStatus::Ok && rk4_step(f, q, kq, dt, q_new) == SampleStatus::Ok) {
    const glm::vec3 d = q_new - p_new;
    const glm::vec3 m = d - glm::dot(d, t_new) * t_new;
    const float l = glm::length(m);
    n_new = l > 1e-3f * offset ? m / l : transport_normal(n, t_new);
  } else {
    n_new = transport_normal(n, t_new);
  }
  q = p_new + offset * n_new;
  return n_new;
}

FC_HOST_DEVICE inline glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
  const float l = glm::length(v);
  return l > 0.f ? v / l : fallback;
}

// Traces one direction (sign = +1 forward, -1 backward) from seed p0 with v0 = v(p0), writing
// the points after the seed through `out`. n0 is the initial frame normal (perpendicular to
// v0). `length` tracks arc length for max_length.
FC_HOST_DEVICE inline DirectionResult trace_direction(const FieldView& f, const TraceConfig& c,
                                                      glm::vec3 p0, glm::vec3 v0, glm::vec3 n0,
                                                      float sign, LineCursor out) {
  DirectionResult r;
  glm::vec3 p = p0, v = v0, n = n0;
  glm::vec3 q = p0 + c.offset * n0;
  const bool frame = out.normals != nullptr;
  float length = 0.f;
  float h = c.h;
  auto emit = [&](glm::vec3 point, glm::vec3 normal) {
    ++r.points;
    out.positions[r.points * out.stride] = point;
    if (frame) out.normals[r.points * out.stride] = normal;
  };
  // Ends the line at `point` (on the boundary, or at max_length).
  auto finish = [&](glm::vec3 point, StopReason why) {
    if (frame) n = transport_normal(n, unit_or(point - p, unit_or(v, n)) );
    if (glm::length(point - p) > 0.f) emit(point, n);
    r.reason = why;
    return r;
  };

  for (int step = 0; step < c.max_steps; ++step) {
    const float speed = glm::length(v);
    if (!std::isfinite(speed)) { r.reason = StopReason::InvalidField; return r; }
    if (!(speed > c.min_speed)) { r.reason = StopReason::CriticalPoint; return r; }

    glm::vec3 pn, vn;
    float dt = 0.f;
    bool leaves = false;  // pn is a point outside the domain to clip to
    if (c.integrator == Integrator::Rk4) {
      dt = sign * h / speed;
      if (rk4_step(f, p, v, dt, pn) != SampleStatus::Ok) {
        // A stage left the domain: end with an Euler step to the boundary.
        const glm::vec3 d = (sign / speed) * v;
        const float s = distance_to_boundary(f, p, d);
        if (s <= h) return finish(clamp_to_domain(f, p + s * d), StopReason::Boundary);
        pn = p + h * d;
      }
      if (!finite3(pn)) { r.reason = StopReason::InvalidField; return r; }
      if (sample(f, pn, vn) != SampleStatus::Ok) leaves = true;
    } else {
      for (;;) {  // shrink the step until the error is within tolerance
        dt = sign * h / speed;
        float err = 0.f;
        bool last_outside = false;
        const SampleStatus st = dopri5_step(f, p, v, dt, pn, vn, err, last_outside);
        if (st == SampleStatus::Ok) {
          if (!std::isfinite(err)) { r.reason = StopReason::InvalidField; return r; }
          if (err <= c.tolerance || h <= c.h_min) {
            const float grow = err > 0.f ? 0.9f * std::pow(c.tolerance / err, 0.2f) : 5.f;
            h = glm::clamp(h * glm::min(grow, 5.f), c.h_min, c.h_max);
            break;
          }
          h = glm::max(h * glm::max(0.2f, 0.9f * std::pow(c.tolerance / err, 0.2f)), c.h_min);
        } else if (last_outside) {
          leaves = true;
          break;
        } else if (h > c.h_min) {
          h = glm::max(0.5f * h, c.h_min);
        } else {
          const glm::vec3 d = (sign / speed) * v;
          const float s = distance_to_boundary(f, p, d);
          if (s <= h) return finish(clamp_to_domain(f, p + s * d), StopReason::Boundary);
          pn = p + h * d;
          if (sample(f, pn, vn) != SampleStatus::Ok) leaves = true;
          break;
        }
      }
      if (!finite3(pn)) { r.reason = StopReason::InvalidField; return r; }
    }
    if (leaves) return finish(clip_to_boundary(f, p, pn), StopReason::Boundary);

    const float seg = glm::length(pn - p);
    // Steps are sized to move h; one that moves far less has met a critical point inside the
    // step (near a sink dt = h/|v| grows without bound and the particle would circle it).
    if (seg < 0.1f * h) {
      if (seg > 0.f) emit(pn, n);
      r.reason = StopReason::CriticalPoint;
      return r;
    }
    if (length + seg >= c.max_length) {
      const float s = seg > 0.f ? (c.max_length - length) / seg : 0.f;
      return finish(p + s * (pn - p), StopReason::MaxLength);
    }
    length += seg;
    if (frame) {
      const glm::vec3 t_new = unit_or(sign * vn, unit_or(pn - p, n));
      n = advance_companion(f, q, n, dt, pn, t_new, c.offset);
    }
    emit(pn, n);
    p = pn;
    v = vn;
  }
  r.reason = StopReason::MaxSteps;
  return r;
}

// Output slots: one per seed, `capacity` points each, the seed at index `mid` of its slot.
struct SlotView {
  glm::vec3* positions = nullptr;
  glm::vec3* normals = nullptr;  // null without frame tracking
  std::int64_t capacity = 0;
  int mid = 0;
  std::int32_t* first = nullptr;  // per seed: first point's index within the slot
  std::int32_t* count = nullptr;  // per seed: points in the line (0: seed outside the domain)
  LineEnds* ends = nullptr;
};

// Traces seed i into its slot: backward points to the left of mid (nearest first), forward to
// the right, so the slot holds the joined line in order.
FC_HOST_DEVICE inline void trace_one_seed(const FieldView& f, const TraceConfig& c,
                                          Direction direction, const glm::vec3* seeds,
                                          SlotView slots, std::int64_t i) {
  const glm::vec3 p0 = seeds[i];
  glm::vec3 v0;
  if (!finite3(p0) || sample(f, p0, v0) != SampleStatus::Ok) {
    slots.first[i] = slots.mid;
    slots.count[i] = 0;
    slots.ends[i] = LineEnds{StopReason::Boundary, StopReason::Boundary};
    return;
  }
  const std::int64_t base = i * slots.capacity + slots.mid;
  glm::vec3* pos = slots.positions + base;
  glm::vec3* nor = slots.normals ? slots.normals + base : nullptr;
  const float speed0 = glm::length(v0);
  const glm::vec3 n0 =
      speed0 > 0.f && std::isfinite(speed0) ? any_perpendicular(v0 / speed0) : glm::vec3(0, 0, 1);
  pos[0] = p0;
  if (nor) nor[0] = n0;
  LineEnds ends;
  int back = 0, fwd = 0;
  if (direction != Direction::Forward) {
    const DirectionResult b = trace_direction(f, c, p0, v0, n0, -1.f, LineCursor{pos, nor, -1});
    back = b.points;
    ends.start = b.reason;
  }
  if (direction != Direction::Backward) {
    const DirectionResult fr = trace_direction(f, c, p0, v0, n0, +1.f, LineCursor{pos, nor, +1});
    fwd = fr.points;
    ends.end = fr.reason;
  }
  if (direction == Direction::Backward) {
    // A backward-only line runs from its far end to the seed: reported as start, end = seed.
    ends.end = StopReason::Seed;
  }
  slots.first[i] = slots.mid - back;
  slots.count[i] = back + 1 + fwd;
  slots.ends[i] = ends;
}

}  // namespace fc
