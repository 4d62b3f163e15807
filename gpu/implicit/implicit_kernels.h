#pragma once
// Per-element functions of the implicit flow (implicit-flow-volumes paper §3, Fig. 3): one
// sample's backward advection (Dormand-Prince RK45, as tracing) until its path first crosses a
// termination surface, and the crossing tests with each surface's (u, v). No allocation, no
// exceptions, no std containers: the same bodies serve the CPU backend and a CUDA kernel.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/field_view.h"
#include "core/implicit_params.h"
#include "core/implicit_volume.h"
#include "core/surface_hit.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

// ImplicitParams with lengths resolved to world units.
struct ImplicitConfig {
  float h = 0.f, h_min = 0.f, h_max = 0.f, tolerance = 0.f;
  float max_time = 0.f, min_speed = 0.f;
  int max_steps = 0;
};

struct ImplicitSample {
  std::uint8_t surface = kNoSurface;
  ImplicitFlag flag = ImplicitFlag::Terminated;
  float u = 0.f, v = 0.f, time = 0.f, max_speed = 0.f;
};

// A path that reached the box's boundary at q (t: its time there): terminated when the face it
// is on is a termination surface.
inline ImplicitSample at_boundary(const FieldView& f, const TerminationSurface* surfaces, int n, glm::vec3 q, float t, float max_speed) {
  ImplicitSample out;
  out.time = t;
  out.max_speed = max_speed;
  const int face = face_of(q, f.origin, f.upper);
  for (int k = 0; k < n; ++k) {
    if (surfaces[k].kind != SurfaceKind::Face || surfaces[k].face != face) continue;
    out.surface = surfaces[k].id;
    face_uv(face, q, f.origin, f.upper, out.u, out.v);
    return out;
  }
  out.flag = ImplicitFlag::LeftDomain;
  out.time = 0.f;
  return out;
}

inline ImplicitSample not_terminated(ImplicitFlag flag, float max_speed) {
  ImplicitSample out;
  out.flag = flag;
  out.max_speed = max_speed;
  return out;
}

// The first crossing of segment a -> b (taking `dt` of flow time from time t) with the
// surfaces that are not faces.
inline bool first_crossing(const TerminationSurface* surfaces, int n, glm::vec3 a, glm::vec3 b, float t, float dt, float max_speed,
                           ImplicitSample& out) {
  SurfaceHit best;
  int which = -1;
  for (int k = 0; k < n; ++k) {
    if (surfaces[k].kind == SurfaceKind::Face) continue;
    const SurfaceHit h = hit_surface(surfaces[k], a, b);
    if (h.s < best.s) best = h, which = k;
  }
  if (which < 0) return false;
  out = ImplicitSample{surfaces[which].id, ImplicitFlag::Terminated, best.u, best.v, t + best.s * dt, max_speed};
  return true;
}

// A step is long (up to max_step cells) and curved: its path between p and pn is the cubic
// Hermite of the two ends and their velocities (dense output), tested as this many chords, so
// a crossing lies on the curve, not on the one chord that cuts it (a step of half a radian
// round a vortex: its chord misses the arc by 3 % of the radius at the middle).
inline constexpr int kStepChords = 8;

inline bool first_crossing_on_step(const TerminationSurface* surfaces, int n, F4 p, F4 v, F4 pn, F4 vn, float dt, float t, float max_speed,
                                   ImplicitSample& out) {
  bool any = false;
  for (int k = 0; k < n; ++k) any |= surfaces[k].kind != SurfaceKind::Face;
  if (!any) return false;
  const glm::vec3 a = to_vec3(p), b = to_vec3(pn), ta = dt * to_vec3(v), tb = dt * to_vec3(vn);
  glm::vec3 from = a;
  for (int c = 1; c <= kStepChords; ++c) {
    const float s = float(c) / float(kStepChords), s2 = s * s, s3 = s2 * s;
    const glm::vec3 to = c == kStepChords ? b : (2.f * s3 - 3.f * s2 + 1.f) * a + (s3 - 2.f * s2 + s) * ta + (-2.f * s3 + 3.f * s2) * b + (s3 - s2) * tb;
    const float chord_dt = -dt / float(kStepChords);
    if (first_crossing(surfaces, n, from, to, t + float(c - 1) * chord_dt, chord_dt, max_speed, out)) return true;
    from = to;
  }
  return false;
}

// One sample's backward path in flight: what a launcher keeps between attempts, so that it can
// advance several samples in lockstep (the CPU backend interleaves lanes to hide the latency of
// each path's dependent chain of field samples).
struct ImplicitLane {
  F4 p{}, v{};
  float t = 0.f, h = 0.f, max_speed = 0.f;
  int step = 0;
  bool done = false;
  ImplicitSample result;
};

inline void finish_lane(ImplicitLane& s, const ImplicitSample& result) {
  s.result = result;
  s.done = true;
}

// One sample: backward along the flow from p0 until a termination surface (§3). Samples on a
// face that is one, where the flow comes in through it, are terminated there at time 0.
inline ImplicitLane start_sample(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, glm::vec3 p0) {
  ImplicitLane s;
  s.p = f4(p0);
  s.h = c.h;
  if (!finite3(s.p) || sample(f, s.p, s.v) != SampleStatus::Ok) {
    finish_lane(s, not_terminated(ImplicitFlag::Outside, 0.f));
    return s;
  }
  s.max_speed = length3(s.v);
  for (int k = 0; k < n; ++k) {
    if (surfaces[k].kind != SurfaceKind::Face) continue;
    const int axis = surfaces[k].face / 2;
    const bool upper = surfaces[k].face % 2;
    const float bound = upper ? f.upper[axis] : f.origin[axis];
    // Where the flow comes in through the face, the path starts on it (an outflow or a
    // tangential face is advected from, like any sample).
    if (p0[axis] == bound && (upper ? s.v[axis] < 0.f : s.v[axis] > 0.f)) {
      ImplicitSample out;
      out.surface = surfaces[k].id;
      out.max_speed = s.max_speed;
      face_uv(surfaces[k].face, p0, f.origin, f.upper, out.u, out.v);
      finish_lane(s, out);
      return s;
    }
  }
  return s;
}

// Before an attempt: false (and the lane done) at the step limit, a stall or a NaN.
inline bool begin_attempt(const ImplicitConfig& c, ImplicitLane& s, float& speed) {
  if (s.step >= c.max_steps) {
    finish_lane(s, not_terminated(ImplicitFlag::TimeLimit, s.max_speed));
    return false;
  }
  speed = length3(s.v);
  if (!std::isfinite(speed)) finish_lane(s, not_terminated(ImplicitFlag::InvalidField, s.max_speed));
  else if (!(speed > c.min_speed)) finish_lane(s, not_terminated(ImplicitFlag::CriticalPoint, s.max_speed));
  else s.max_speed = speed > s.max_speed ? speed : s.max_speed;
  return !s.done;
}

// After an attempt of the step dt = -h / speed (the Dormand-Prince outcome): an accepted step
// moves the lane on (or ends it on a surface, the boundary or a limit); a rejected one shrinks
// h for the next attempt.
inline void finish_attempt(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane& s, float speed,
                           SampleStatus st, F4 pn, F4 vn, float err, bool last_outside) {
  float dt = -s.h / speed, moved = s.h;  // the step's time (negative) and length
  bool leaves = false;
  if (st == SampleStatus::Ok) {
    if (!std::isfinite(err)) return finish_lane(s, not_terminated(ImplicitFlag::InvalidField, s.max_speed));
    if (err > c.tolerance && s.h > c.h_min) {
      s.h = glm::max(s.h * glm::max(0.2f, 0.9f * std::pow(c.tolerance / err, 0.2f)), c.h_min);
      return;
    }
    const float grow = err > 0.f ? 0.9f * std::pow(c.tolerance / err, 0.2f) : 5.f;
    s.h = glm::clamp(s.h * glm::min(grow, 5.f), c.h_min, c.h_max);
  } else if (last_outside) {
    leaves = true;
  } else if (s.h > c.h_min) {
    s.h = glm::max(0.5f * s.h, c.h_min);
    return;
  } else {  // at the smallest step a stage still leaves: straight on to the boundary
    const F4 d = (-1.f / speed) * s.v;
    const float dist = distance_to_boundary(f, s.p, d);
    moved = dist < s.h ? dist : s.h;
    pn = s.p + moved * d;
    dt = -moved / speed;
    leaves = dist <= s.h || sample(f, pn, vn) != SampleStatus::Ok;
  }
  if (!finite3(pn)) return finish_lane(s, not_terminated(ImplicitFlag::InvalidField, s.max_speed));
  ++s.step;
  const float step_time = -dt;
  ImplicitSample out;
  if (leaves) {
    const F4 q = clip_to_boundary(f, s.p, pn);
    const float full = length3(pn - s.p), part = length3(q - s.p);
    const glm::vec3 a = to_vec3(s.p), b = to_vec3(q);
    const float frac = full > 0.f ? part / full : 0.f;
    if (!first_crossing(surfaces, n, a, b, s.t, frac * step_time, s.max_speed, out)) out = at_boundary(f, surfaces, n, b, s.t + frac * step_time, s.max_speed);
    return finish_lane(s, out.flag == ImplicitFlag::Terminated && out.time > c.max_time ? not_terminated(ImplicitFlag::TimeLimit, s.max_speed) : out);
  }
  if (first_crossing_on_step(surfaces, n, s.p, s.v, pn, vn, dt, s.t, s.max_speed, out))
    return finish_lane(s, out.time > c.max_time ? not_terminated(ImplicitFlag::TimeLimit, s.max_speed) : out);
  s.t += step_time;
  if (s.t > c.max_time) return finish_lane(s, not_terminated(ImplicitFlag::TimeLimit, s.max_speed));
  // A step that moves far less than asked has met a critical point (as tracing says).
  if (length3(pn - s.p) < 0.1f * moved) return finish_lane(s, not_terminated(ImplicitFlag::CriticalPoint, s.max_speed));
  s.p = pn;
  s.v = vn;
}

// One attempt for each of K lanes, the field samples interleaved across them (K = 1: the plain
// per-sample form of a GPU thread).
template <int K>
inline void advance_lanes(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane* lanes) {
  F4 p[K], v[K], pn[K], vn[K];
  float speed[K], dt[K], err[K];
  bool live[K], last_outside[K];
  SampleStatus st[K];
  for (int j = 0; j < K; ++j) {
    live[j] = !lanes[j].done && begin_attempt(c, lanes[j], speed[j]);
    p[j] = lanes[j].p, v[j] = lanes[j].v;
    dt[j] = live[j] ? -lanes[j].h / speed[j] : 0.f;
    err[j] = 0.f;
  }
  dopri5_lanes<K>(f, p, v, dt, live, pn, vn, err, st, last_outside);
  for (int j = 0; j < K; ++j)
    if (live[j]) finish_attempt(f, c, surfaces, n, lanes[j], speed[j], st[j], pn[j], vn[j], err[j], last_outside[j]);
}

inline ImplicitSample advect_sample(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, glm::vec3 p0) {
  ImplicitLane s = start_sample(f, c, surfaces, n, p0);
  while (!s.done) advance_lanes<1>(f, c, surfaces, n, &s);
  return s.result;
}

}  // namespace fc
