#pragma once
// Per-element tracing functions: one particle, one direction. No allocation, no exceptions, no
// std containers; points and velocities are F4 lanes (core/float4.h), so the same code runs in
// the CPU backend's loop and, with the CUDA F4, in a kernel.
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/field_view.h"
#include "core/host_device.h"
#include "core/trace_params.h"

namespace fc {

// TraceParams with every length resolved to world units.
struct TraceConfig {
  Integrator integrator = Integrator::Rk4;
  float h = 0.f, h_min = 0.f, h_max = 0.f;  // step lengths
  float tolerance = 0.f;                    // RK45 position error per step
  FrameMode frame = FrameMode::None;
  float offset = 0.f;                       // companion distance (FrameMode::Companion)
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

// The point where segment p->q (p inside, q outside) leaves the domain box, placed exactly on
// the face it crosses.
FC_HOST_DEVICE inline F4 clip_to_boundary(const FieldView& f, F4 p, F4 q) {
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
  F4 r = p + s * (q - p);
  if (axis >= 0) r[axis] = face;
  return clamp_to_domain(f, r);
}

// Distance from p (inside) along unit direction d to the domain boundary.
FC_HOST_DEVICE inline float distance_to_boundary(const FieldView& f, F4 p, F4 d) {
  float s = 3.4e38f;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0.f) s = glm::min(s, (f.upper[a] - p[a]) / d[a]);
    if (d[a] < 0.f) s = glm::min(s, (f.origin[a] - p[a]) / d[a]);
  }
  return s < 0.f ? 0.f : s;
}

// Classic RK4 from p with k1 = v(p) already known.
FC_HOST_DEVICE inline SampleStatus rk4_step(const FieldView& f, F4 p, F4 k1, float dt, F4& out) {
  F4 k2, k3, k4;
  if (sample(f, p + (0.5f * dt) * k1, k2) != SampleStatus::Ok) return SampleStatus::Outside;
  if (sample(f, p + (0.5f * dt) * k2, k3) != SampleStatus::Ok) return SampleStatus::Outside;
  if (sample(f, p + dt * k3, k4) != SampleStatus::Ok) return SampleStatus::Outside;
  out = p + (dt * (1.f / 6.f)) * (k1 + 2.f * (k2 + k3) + k4);
  return SampleStatus::Ok;
}

// One Dormand-Prince 5(4) attempt for each of K particles (those with `live`), stage by stage
// across the lanes so their chains of samples overlap in the CPU's pipeline (K = 1: the plain
// form, dopri5_step). From p with k1 = v(p): on success `out` is the 5th-order point, `k_out`
// = v(out) (first-same-as-last), `err` the norm of the 5th-4th order difference. `status` is
// Outside if a stage left the domain; `last_stage_outside` tells whether only the final point
// (out) did, in which case `out` is still valid. With Extend, a stage outside samples the field
// at its nearest point of the box instead (the field continued outward, constant along each
// face's normal; a NaN position lands on the box too, and the caller's finiteness check of
// `out` catches it): every attempt completes, and the caller finds where its path leaves.
template <bool Extend>
FC_HOST_DEVICE __attribute__((always_inline)) inline bool stage_sample(const FieldView& f, F4 q, F4& out) {
  if constexpr (Extend) {
    sample_nearest_inside(f, q, out);
    return true;
  } else {
    return sample(f, q, out) == SampleStatus::Ok;
  }
}

template <int K, bool Extend = false>
FC_HOST_DEVICE inline void dopri5_lanes(const FieldView& f, const F4* p, const F4* k1, const float* dt, const bool* live, F4* out, F4* k_out, float* err,
                         SampleStatus* status, bool* last_stage_outside) {
  F4 k2[K], k3[K], k4[K], k5[K], k6[K], k7[K];
  bool ok[K];
  for (int j = 0; j < K; ++j) {
    last_stage_outside[j] = false;
    ok[j] = live[j] && stage_sample<Extend>(f, p[j] + dt[j] * (0.2f * k1[j]), k2[j]);
  }
  for (int j = 0; j < K; ++j)
    ok[j] = ok[j] && stage_sample<Extend>(f, p[j] + dt[j] * ((3.f / 40.f) * k1[j] + (9.f / 40.f) * k2[j]), k3[j]);
  for (int j = 0; j < K; ++j)
    ok[j] = ok[j] && stage_sample<Extend>(f, p[j] + dt[j] * ((44.f / 45.f) * k1[j] - (56.f / 15.f) * k2[j] + (32.f / 9.f) * k3[j]), k4[j]);
  for (int j = 0; j < K; ++j)
    ok[j] = ok[j] && stage_sample<Extend>(f,
                                          p[j] + dt[j] * ((19372.f / 6561.f) * k1[j] - (25360.f / 2187.f) * k2[j] + (64448.f / 6561.f) * k3[j] -
                                                          (212.f / 729.f) * k4[j]),
                                          k5[j]);
  for (int j = 0; j < K; ++j)
    ok[j] = ok[j] && stage_sample<Extend>(f,
                                          p[j] + dt[j] * ((9017.f / 3168.f) * k1[j] - (355.f / 33.f) * k2[j] + (46732.f / 5247.f) * k3[j] +
                                                          (49.f / 176.f) * k4[j] - (5103.f / 18656.f) * k5[j]),
                                          k6[j]);
  for (int j = 0; j < K; ++j) {
    status[j] = SampleStatus::Outside;
    if (!ok[j]) continue;
    out[j] = p[j] + dt[j] * ((35.f / 384.f) * k1[j] + (500.f / 1113.f) * k3[j] + (125.f / 192.f) * k4[j] - (2187.f / 6784.f) * k5[j] +
                             (11.f / 84.f) * k6[j]);
    if (!stage_sample<Extend>(f, out[j], k7[j])) {
      last_stage_outside[j] = true;
      continue;
    }
    const F4 e = dt[j] * ((71.f / 57600.f) * k1[j] - (71.f / 16695.f) * k3[j] + (71.f / 1920.f) * k4[j] - (17253.f / 339200.f) * k5[j] +
                          (22.f / 525.f) * k6[j] - (1.f / 40.f) * k7[j]);
    err[j] = length3(e);
    k_out[j] = k7[j];
    status[j] = SampleStatus::Ok;
  }
}

FC_HOST_DEVICE inline SampleStatus dopri5_step(const FieldView& f, F4 p, F4 k1, float dt, F4& out, F4& k_out, float& err, bool& last_stage_outside) {
  const bool live = true;
  SampleStatus status;
  dopri5_lanes<1>(f, &p, &k1, &dt, &live, &out, &k_out, &err, &status, &last_stage_outside);
  return status;
}

FC_HOST_DEVICE inline F4 normalize3(F4 v) { return v / splat(length3(v)); }

// Any unit vector perpendicular to t (|t| > 0).
FC_HOST_DEVICE inline F4 any_perpendicular(F4 t) {
  const float ax = std::fabs(t[0]), ay = std::fabs(t[1]), az = std::fabs(t[2]);
  const F4 e = ax <= ay && ax <= az ? f4(1, 0, 0) : ay <= az ? f4(0, 1, 0) : f4(0, 0, 1);
  return normalize3(cross3(t, e));
}

// n made perpendicular to the unit tangent t (parallel transport's projection step).
FC_HOST_DEVICE inline F4 transport_normal(F4 n, F4 t) {
  const F4 m = n - dot3(n, t) * t;
  const float l = length3(m);
  return l > 1e-6f ? m / splat(l) : any_perpendicular(t);
}

FC_HOST_DEVICE inline F4 unit_or(F4 v, F4 fallback) {
  const float l = length3(v);
  return l > 0.f ? v / splat(l) : fallback;
}

// One direction of one line in flight: the state a launcher keeps between steps, so that it can
// advance several particles in lockstep (the CPU backend interleaves lanes to hide the latency
// of each particle's dependent chain of samples).
struct Particle {
  F4 p{}, v{}, n{}, q{};  // position, velocity, frame normal, companion position (Companion)
  F4 grad[3]{};           // velocity gradient at p (Linearized)
  float length = 0.f;     // arc length so far
  float h = 0.f;          // step length (RK45 adapts it)
  float sign = 1.f;       // +1 forward, -1 backward
  int step = 0;
  DirectionResult r;
  LineCursor out;
  bool done = false;
};

FC_HOST_DEVICE inline Particle start_direction(const FieldView& f, const TraceConfig& c, F4 p0, F4 v0, F4 n0, float sign,
                                LineCursor out) {
  Particle s;
  s.p = p0;
  s.v = v0;
  s.n = n0;
  s.q = c.frame == FrameMode::Companion ? p0 + c.offset * n0 : n0;
  s.h = c.h;
  if (c.frame == FrameMode::Linearized && out.normals) {
    F4 v;
    sample(f, p0, v, s.grad);
  }
  s.sign = sign;
  s.out = out;
  return s;
}

FC_HOST_DEVICE inline void emit(Particle& s, F4 point) {
  ++s.r.points;
  s.out.positions[s.r.points * s.out.stride] = to_vec3(point);
  if (s.out.normals) s.out.normals[s.r.points * s.out.stride] = to_vec3(s.n);
}

FC_HOST_DEVICE inline void stop(Particle& s, StopReason why) {
  s.r.reason = why;
  s.done = true;
}

// Ends the line at `point` (on the boundary, or at max_length).
FC_HOST_DEVICE inline void end_at(Particle& s, F4 point, StopReason why) {
  if (s.out.normals) s.n = transport_normal(s.n, unit_or(point - s.p, unit_or(s.v, s.n)));
  if (length3(point - s.p) > 0.f) emit(s, point);
  stop(s, why);
}

// Before a step: false (and the particle stopped) at max_steps, NaN or below min_speed.
FC_HOST_DEVICE inline bool begin_step(const TraceConfig& c, Particle& s, float& speed) {
  if (s.step >= c.max_steps) {
    stop(s, StopReason::MaxSteps);
    return false;
  }
  speed = length3(s.v);
  if (speed > c.min_speed && speed < 3.4e38f) return true;
  stop(s, std::isfinite(speed) ? StopReason::CriticalPoint : StopReason::InvalidField);
  return false;
}

// A stage left the domain: end with an Euler step to the boundary, or, when the boundary is
// further than a step, take that Euler step. Returns false when the line ended.
FC_HOST_DEVICE inline bool euler_toward_boundary(const FieldView& f, Particle& s, float speed, F4& pn) {
  const F4 d = (s.sign / speed) * s.v;
  const float dist = distance_to_boundary(f, s.p, d);
  if (dist <= s.h) {
    end_at(s, clamp_to_domain(f, s.p + dist * d), StopReason::Boundary);
    return false;
  }
  pn = s.p + s.h * d;
  return true;
}

// After the integrator moved the particle to pn (vn = v(pn) unless `leaves`), with the frame
// offset carried to `frame_dir` when `frame_ok` (companion minus pn, or the linearized
// offset): the bookkeeping every integrator shares.
FC_HOST_DEVICE inline void complete_step(const FieldView& f, const TraceConfig& c, Particle& s, F4 pn, F4 vn,
                          bool leaves, bool frame_ok, F4 frame_dir) {
  ++s.step;
  if (!finite3(pn)) return stop(s, StopReason::InvalidField);
  if (leaves) return end_at(s, clip_to_boundary(f, s.p, pn), StopReason::Boundary);
  const float seg = length3(pn - s.p);
  // Steps are sized to move h; one that moves far less has met a critical point inside the
  // step (near a sink dt = h/|v| grows without bound and the particle would circle it).
  if (seg < 0.1f * s.h) {
    if (seg > 0.f) emit(s, pn);
    return stop(s, StopReason::CriticalPoint);
  }
  if (s.length + seg >= c.max_length) {
    return end_at(s, s.p + ((c.max_length - s.length) / seg) * (pn - s.p), StopReason::MaxLength);
  }
  s.length += seg;
  if (s.out.normals) {
    // Two-particle frame tracking [Tel07]: the carried offset, made perpendicular to the flow,
    // is the ribbon normal. It is then reset to that unit normal (at `offset` for a real
    // companion) so it never drifts onto a far streamline; where the companion left the domain
    // the normal is parallel-transported instead.
    const float vl = length3(vn);
    const F4 t = vl > 0.f ? (s.sign / vl) * vn : unit_or(pn - s.p, s.n);
    const F4 m = frame_dir - dot3(frame_dir, t) * t;
    const float m2 = dot3(m, m);
    const F4 n_new = frame_ok && m2 > 1e-6f * dot3(frame_dir, frame_dir) ? m * (1.f / std::sqrt(m2)) : transport_normal(s.n, t);
    s.n = n_new;
    s.q = c.frame == FrameMode::Companion ? pn + c.offset * n_new : n_new;
  }
  emit(s, pn);
  s.p = pn;
  s.v = vn;
}

// One RK4 step for each of K particles, stage by stage across the lanes so the K independent
// chains of samples overlap in the CPU's pipeline (K = 1 is the plain per-thread form). With
// FrameMode::Linearized the frame offset d rides along: m_i = J(stage i) d_i, the same RK4
// weights, gradients from the stage samples themselves.
template <int K, FrameMode M>
FC_HOST_DEVICE inline void advance_rk4(const FieldView& f, const TraceConfig& c, Particle* lanes) {
  constexpr bool lin = M == FrameMode::Linearized, comp = M == FrameMode::Companion;
  float dt[K], speed[K];
  bool live[K], ok[K], cok[K];
  F4 k2[K], k3[K], k4[K], pn[K], vn[K], q1[K], q2[K], q3[K], q4[K], qn[K];
  if constexpr (K == 1) {
    // Every read is behind its lane's ok, which GCC cannot see through in the one-lane form
    // (it warns); zeroing the eight-lane form's arrays on every step would cost 5 % of tracing.
    k2[0] = k3[0] = k4[0] = pn[0] = vn[0] = q1[0] = q2[0] = q3[0] = q4[0] = qn[0] = F4{};
  }
  // Linearized: J(stage) applied to the stage's offset, straight from the stage sample.
  auto jd = [&f](F4 d, F4& m) {
    const F4 dg = d * f.inv_spacing4;
    return [&m, dg](F4 gx, F4 gy, F4 gz) { m = dg[0] * gx + dg[1] * gy + dg[2] * gz; };
  };
  for (int j = 0; j < K; ++j) {
    live[j] = !lanes[j].done && begin_step(c, lanes[j], speed[j]);
    dt[j] = live[j] ? lanes[j].sign * lanes[j].h / speed[j] : 0.f;
    ok[j] = live[j];
    cok[j] = live[j] && M != FrameMode::None && lanes[j].out.normals != nullptr;
    if (lin && cok[j]) q1[j] = apply_gradient(lanes[j].grad, lanes[j].q);  // m1
  }
  for (int j = 0; j < K; ++j) {
    const Particle& s = lanes[j];
    const F4 at = s.p + (0.5f * dt[j]) * s.v;
    if constexpr (lin) {
      if (ok[j]) ok[j] = sample_with_gradient(f, at, k2[j], jd(s.q + (0.5f * dt[j]) * q1[j], q2[j])) == SampleStatus::Ok;
    } else {
      if (ok[j]) ok[j] = sample(f, at, k2[j]) == SampleStatus::Ok;
    }
    if (comp && cok[j]) cok[j] = sample(f, s.q, q1[j]) == SampleStatus::Ok;
  }
  for (int j = 0; j < K; ++j) {
    const Particle& s = lanes[j];
    const F4 at = s.p + (0.5f * dt[j]) * k2[j];
    if constexpr (lin) {
      if (ok[j]) ok[j] = sample_with_gradient(f, at, k3[j], jd(s.q + (0.5f * dt[j]) * q2[j], q3[j])) == SampleStatus::Ok;
    } else {
      if (ok[j]) ok[j] = sample(f, at, k3[j]) == SampleStatus::Ok;
    }
    if (comp && cok[j]) cok[j] = sample(f, s.q + (0.5f * dt[j]) * q1[j], q2[j]) == SampleStatus::Ok;
  }
  for (int j = 0; j < K; ++j) {
    const Particle& s = lanes[j];
    const F4 at = s.p + dt[j] * k3[j];
    if constexpr (lin) {
      if (ok[j]) ok[j] = sample_with_gradient(f, at, k4[j], jd(s.q + dt[j] * q3[j], q4[j])) == SampleStatus::Ok;
    } else {
      if (ok[j]) ok[j] = sample(f, at, k4[j]) == SampleStatus::Ok;
    }
    if (comp && cok[j]) cok[j] = sample(f, s.q + (0.5f * dt[j]) * q2[j], q3[j]) == SampleStatus::Ok;
  }
  for (int j = 0; j < K; ++j) {
    const Particle& s = lanes[j];
    if (ok[j]) pn[j] = s.p + (dt[j] * (1.f / 6.f)) * (s.v + 2.f * (k2[j] + k3[j]) + k4[j]);
    if (lin && ok[j] && cok[j]) qn[j] = s.q + (dt[j] * (1.f / 6.f)) * (q1[j] + 2.f * (q2[j] + q3[j]) + q4[j]);
    if (comp && cok[j]) cok[j] = sample(f, s.q + dt[j] * q3[j], q4[j]) == SampleStatus::Ok;
    if (comp && cok[j]) qn[j] = s.q + (dt[j] * (1.f / 6.f)) * (q1[j] + 2.f * (q2[j] + q3[j]) + q4[j]);
  }
  for (int j = 0; j < K; ++j) {
    if (!live[j]) continue;
    Particle& s = lanes[j];
    if (!ok[j]) {
      if (!euler_toward_boundary(f, s, speed[j], pn[j])) continue;
      cok[j] = cok[j] && comp;  // the linearized offset needs all four stages
    }
    bool leaves;
    if constexpr (lin) leaves = finite3(pn[j]) && sample(f, pn[j], vn[j], s.grad) != SampleStatus::Ok;
    else leaves = finite3(pn[j]) && sample(f, pn[j], vn[j]) != SampleStatus::Ok;
    const F4 frame_dir = comp ? qn[j] - pn[j] : lin ? qn[j] : F4{};
    complete_step(f, c, s, pn[j], vn[j], leaves, cok[j], frame_dir);
  }
}

// One adaptive Dormand-Prince step (the step length shrinks until the error is within
// tolerance, then grows for the next step); the frame always uses a real companion here (RK4
// with the same dt), whatever the frame mode.
FC_HOST_DEVICE inline void advance_rk45(const FieldView& f, const TraceConfig& c, Particle& s) {
  float speed;
  if (s.done || !begin_step(c, s, speed)) return;
  F4 pn, vn{};
  float dt = 0.f;
  bool leaves = false;
  for (;;) {
    dt = s.sign * s.h / speed;
    float err = 0.f;
    bool last_outside = false;
    const SampleStatus st = dopri5_step(f, s.p, s.v, dt, pn, vn, err, last_outside);
    if (st == SampleStatus::Ok) {
      if (!std::isfinite(err)) return stop(s, StopReason::InvalidField);
      if (err <= c.tolerance || s.h <= c.h_min) {
        const float grow = err > 0.f ? 0.9f * std::pow(c.tolerance / err, 0.2f) : 5.f;
        s.h = glm::clamp(s.h * glm::min(grow, 5.f), c.h_min, c.h_max);
        break;
      }
      s.h = glm::max(s.h * glm::max(0.2f, 0.9f * std::pow(c.tolerance / err, 0.2f)), c.h_min);
    } else if (last_outside) {
      leaves = true;
      break;
    } else if (s.h > c.h_min) {
      s.h = glm::max(0.5f * s.h, c.h_min);
    } else {
      if (!euler_toward_boundary(f, s, speed, pn)) return;
      leaves = finite3(pn) && sample(f, pn, vn) != SampleStatus::Ok;
      break;
    }
  }
  F4 kq, qn{};
  const bool cok = s.out.normals && sample(f, s.q, kq) == SampleStatus::Ok && rk4_step(f, s.q, kq, dt, qn) == SampleStatus::Ok;
  complete_step(f, c, s, pn, vn, leaves, cok, qn - pn);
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

// Writes seed i into the middle of its slot and returns its particles: backward points go to
// the left of mid (nearest first), forward ones to the right, so the slot holds the joined line
// in order. Returns the number of particles (0: seed outside the domain, already recorded).
FC_HOST_DEVICE inline int start_seed(const FieldView& f, const TraceConfig& c, Direction direction, const glm::vec3* seeds,
                      const SlotView& slots, std::int64_t i, Particle out[2]) {
  const F4 p0 = f4(seeds[i]);
  F4 v0;
  slots.first[i] = slots.mid;
  if (!finite3(p0) || sample(f, p0, v0) != SampleStatus::Ok) {
    slots.count[i] = 0;
    slots.ends[i] = LineEnds{StopReason::Boundary, StopReason::Boundary};
    return 0;
  }
  const std::int64_t base = i * slots.capacity + slots.mid;
  glm::vec3* pos = slots.positions + base;
  glm::vec3* nor = slots.normals ? slots.normals + base : nullptr;
  const float speed0 = length3(v0);
  const F4 n0 = speed0 > 0.f && std::isfinite(speed0) ? any_perpendicular(v0 / splat(speed0)) : f4(0, 0, 1);
  pos[0] = seeds[i];
  if (nor) nor[0] = to_vec3(n0);
  slots.count[i] = 1;
  slots.ends[i] = LineEnds{};
  int n = 0;
  if (direction != Direction::Forward) out[n++] = start_direction(f, c, p0, v0, n0, -1.f, LineCursor{pos, nor, -1});
  if (direction != Direction::Backward) out[n++] = start_direction(f, c, p0, v0, n0, +1.f, LineCursor{pos, nor, +1});
  return n;
}

// Records a finished particle of seed i in its slot.
FC_HOST_DEVICE inline void finish_particle(const SlotView& slots, std::int64_t i, const Particle& s) {
  slots.count[i] += s.r.points;
  if (s.sign < 0.f) {
    slots.first[i] -= s.r.points;
    slots.ends[i].start = s.r.reason;
  } else {
    slots.ends[i].end = s.r.reason;
  }
}

// How a launcher runs the element functions: kLanes particles in lockstep per CPU thread (the
// fast CPU path), or one seed at a time, its particles one after the other (the plain form a GPU
// thread runs; on the CPU it checks that both forms give the same lines).
enum class TraceForm : std::uint8_t { Lanes, Plain };

// The plain form for seed i: its line in its slot, as the lockstep lanes leave it.
FC_HOST_DEVICE inline void trace_one_seed(const FieldView& f, const TraceConfig& c, Direction direction, const glm::vec3* seeds, const SlotView& slots,
                           std::int64_t i) {
  Particle parts[2];
  const int n = start_seed(f, c, direction, seeds, slots, i, parts);
  for (int k = 0; k < n; ++k) {
    Particle& s = parts[k];
    while (!s.done) {
      if (c.integrator == Integrator::Rk4) {
        switch (c.frame) {
          case FrameMode::None: advance_rk4<1, FrameMode::None>(f, c, &s); break;
          case FrameMode::Linearized: advance_rk4<1, FrameMode::Linearized>(f, c, &s); break;
          case FrameMode::Companion: advance_rk4<1, FrameMode::Companion>(f, c, &s); break;
        }
      } else {
        advance_rk45(f, c, s);
      }
    }
    finish_particle(slots, i, s);
  }
}

}  // namespace fc
