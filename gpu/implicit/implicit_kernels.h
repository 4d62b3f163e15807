#pragma once
// Per-element functions of the implicit flow (implicit-flow-volumes paper §3, Fig. 3): one
// sample's backward advection (Dormand-Prince RK45, as tracing) until its path first crosses a
// termination surface, and the crossing tests with each surface's (u, v). No allocation, no
// exceptions, no std containers: the same bodies serve the CPU backend and a CUDA kernel.
#include <cmath>
#include <cstdint>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/field_view.h"
#include "core/host_device.h"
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
  bool other_surfaces = false;  // a surface that is not a box face: steps are tested against it
  // A scalar on the field's grid (x fastest) whose time-weighted mean along each path is stored;
  // null for none (the CUDA launcher passes the kernel its device copy).
  const float* mean_of = nullptr;
};

struct ImplicitSample {
  std::uint8_t surface = kNoSurface;
  ImplicitFlag flag = ImplicitFlag::Terminated;
  float u = 0.f, v = 0.f, time = 0.f, max_speed = 0.f;
  float mean = 0.f;  // of ImplicitConfig::mean_of along the path
};

// The grid the samples are on (x fastest, then y, then z), and sample i's place on it.
struct SampleGrid {
  glm::ivec3 dims{0};
  glm::vec3 origin{0.f}, spacing{1.f};
  FC_HOST_DEVICE glm::vec3 position(std::int64_t i) const {
    const std::int64_t nx = dims.x, nxy = nx * dims.y;
    return origin + spacing * glm::vec3(float(i % nx), float(i / nx % dims.y), float(i / nxy));
  }
};

// Where the samples' results go: an ImplicitVolume's arrays, or their copies on a device.
struct ImplicitArrays {
  std::uint8_t *surface = nullptr, *flag = nullptr;
  std::uint16_t *u = nullptr, *v = nullptr;
  float *time = nullptr, *max_speed = nullptr;  // max_speed null: not asked for
  float* mean = nullptr;                         // null: not asked for
};

FC_HOST_DEVICE inline void store_sample(const ImplicitArrays& a, std::int64_t i, const ImplicitSample& s) {
  const bool terminated = s.flag == ImplicitFlag::Terminated;
  a.surface[i] = terminated ? s.surface : kNoSurface;
  a.flag[i] = std::uint8_t(s.flag);
  a.u[i] = unorm16(s.u);
  a.v[i] = unorm16(s.v);
  a.time[i] = terminated ? s.time : 0.f;
  if (a.max_speed) a.max_speed[i] = s.max_speed;
  if (a.mean) a.mean[i] = s.mean;
}

FC_HOST_DEVICE inline float lerp1(float a, float b, float w) { return a + w * (b - a); }

// The scalar `s` on the field's grid at p, trilinear (p clamped into the box).
FC_HOST_DEVICE inline float scalar_at(const FieldView& f, const float* s, F4 p) {
  const F4 g = min4(max4((p - f.origin4) * f.inv_spacing4, F4{}), f.grid_max4);
  const I4 i = truncate_to_int(min4(g, f.cell_max4));
  const F4 t = g - to_float(i);
  const std::int64_t nx = f.nx, nxy = f.nxy;
  const float* c = s + (i[0] + nx * i[1] + nxy * i[2]);
  const float c00 = lerp1(c[0], c[1], t[0]), c10 = lerp1(c[nx], c[nx + 1], t[0]);
  const float c01 = lerp1(c[nxy], c[nxy + 1], t[0]), c11 = lerp1(c[nxy + nx], c[nxy + nx + 1], t[0]);
  return lerp1(lerp1(c00, c10, t[1]), lerp1(c01, c11, t[1]), t[2]);
}

// A path that reached the box's boundary at q (t: its time there): terminated when the face it
// is on is a termination surface.
FC_HOST_DEVICE inline ImplicitSample at_boundary(const FieldView& f, const TerminationSurface* surfaces, int n, glm::vec3 q, float t, float max_speed) {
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

FC_HOST_DEVICE inline ImplicitSample not_terminated(ImplicitFlag flag, float max_speed) {
  ImplicitSample out;
  out.flag = flag;
  out.max_speed = max_speed;
  return out;
}

// The first crossing of segment a -> b (taking `dt` of flow time from time t) with the
// surfaces that are not faces.
FC_HOST_DEVICE inline bool first_crossing(const TerminationSurface* surfaces, int n, glm::vec3 a, glm::vec3 b, float t, float dt, float max_speed,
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

// The step's path at s in [0, 1] of its time: the Hermite of its ends p, pn and their tangents
// ta, tb (the velocities times the step's time).
FC_HOST_DEVICE inline F4 hermite_at(F4 p, F4 ta, F4 pn, F4 tb, float s) {
  const float s2 = s * s, s3 = s2 * s;
  return (2.f * s3 - 3.f * s2 + 1.f) * p + (s3 - 2.f * s2 + s) * ta + (-2.f * s3 + 3.f * s2) * pn + (s3 - s2) * tb;
}

// Whether the whole path stays in the box: its Bezier control points do, so the curve does.
FC_HOST_DEVICE inline bool path_stays_inside(const FieldView& f, F4 p, F4 ta, F4 pn, F4 tb) {
  return inside(f, p + (1.f / 3.f) * ta) && inside(f, pn - (1.f / 3.f) * tb) && inside(f, pn);
}

// Where the step's path first leaves the box: on chord `chord` (1..kStepChords; 0: it does not
// leave), at q on the face, `share` of the way along that chord.
struct BoxExit {
  int chord = 0;
  float share = 0.f;
  F4 q{};
  FC_HOST_DEVICE float step_share() const { return (float(chord - 1) + share) / float(kStepChords); }  // of the step's time
};

FC_HOST_DEVICE inline BoxExit box_exit_along_step(const FieldView& f, F4 p, F4 ta, F4 pn, F4 tb) {
  F4 from = p;
  for (int k = 1; k <= kStepChords; ++k) {
    const F4 to = k == kStepChords ? pn : hermite_at(p, ta, pn, tb, float(k) / float(kStepChords));
    if (!inside(f, to)) {
      BoxExit e;
      e.chord = k;
      e.q = clip_to_boundary(f, from, to);
      const float full = length3(to - from);
      e.share = full > 0.f ? length3(e.q - from) / full : 0.f;
      return e;
    }
    from = to;
  }
  return {};
}

// Where the path of the step from p (inside the box) to pn, taking dt (negative: backward) from
// flow time t and leaving the box at `exit`, ends the sample: its first crossing of a surface
// that is not a face, or the face it leaves through (terminated there when that face is a
// termination surface).
FC_HOST_DEVICE inline bool ends_on_step(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, F4 p, F4 ta, F4 pn, F4 tb,
                                        const BoxExit& exit, float dt, float t, float max_speed, ImplicitSample& out) {
  if (!exit.chord && !c.other_surfaces) return false;
  const float chord_time = -dt / float(kStepChords);
  F4 from = p;
  for (int k = 1; k <= kStepChords; ++k) {
    const float at = t + float(k - 1) * chord_time;
    if (k == exit.chord) {
      if (!first_crossing(surfaces, n, to_vec3(from), to_vec3(exit.q), at, exit.share * chord_time, max_speed, out))
        out = at_boundary(f, surfaces, n, to_vec3(exit.q), at + exit.share * chord_time, max_speed);
      return true;
    }
    const F4 to = k == kStepChords ? pn : hermite_at(p, ta, pn, tb, float(k) / float(kStepChords));
    if (first_crossing(surfaces, n, to_vec3(from), to_vec3(to), at, chord_time, max_speed, out)) return true;
    from = to;
  }
  return false;
}

// x^(1/5) for 5e-4 <= x <= 6e3 (all the step factor needs; powf took a tenth of the advection):
// the exponent's fifth from the bits, then Newton on y^5 = x, to within 1e-7 relative.
FC_HOST_DEVICE inline float fifth_root(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 5u + 0x32CCCCCDu;  // 4/5 of the bits of 1.0f
  float y;
  std::memcpy(&y, &bits, sizeof y);
  for (int k = 0; k < 3; ++k) {
    const float y2 = y * y;
    y = 0.2f * (4.f * y + x / (y2 * y2));
  }
  return y;
}

// The step controller's safety factor. Measured on the tornado at 128^3 and 1e-3 cells, against
// a 1e-6 reference: 0.9 (the textbook value) took 141 attempts a sample with a 90th-percentile
// (u, v) error of 0.23 cells; 0.8 takes 137 with 0.13 (fewer rejected attempts, a little
// shorter steps); 0.7 takes 155.
inline constexpr float kStepSafety = 0.8f;

// The next step over this one for an error err against the tolerance (the classic controller of
// a 5th-order pair: kStepSafety (tolerance / err)^(1/5), between 0.2 and 5).
FC_HOST_DEVICE inline float step_factor(float tolerance, float err) {
  if (!(err > 0.f)) return 5.f;
  return glm::clamp(kStepSafety * fifth_root(glm::clamp(tolerance / err, 5e-4f, 6e3f)), 0.2f, 5.f);
}

// One sample's backward path in flight: what a launcher keeps between attempts, so that it can
// advance several samples in lockstep (the CPU backend interleaves lanes to hide the latency of
// each path's dependent chain of field samples).
struct ImplicitLane {
  F4 p{}, v{};
  float t = 0.f, h = 0.f, max_speed = 0.f;
  float scalar = 0.f, scalar_integral = 0.f;  // the mean's scalar at p, and its integral over the path's time so far
  int step = 0;
  bool done = false;
  ImplicitSample result;
};

// The path's end: its result, with the mean of the scalar over its time (scalar_integral covers
// it: up to the surface for a terminated path, else up to t; a path of no time: the scalar where
// it starts).
FC_HOST_DEVICE inline void finish_lane(ImplicitLane& s, const ImplicitSample& result) {
  s.result = result;
  const float time = result.flag == ImplicitFlag::Terminated ? result.time : s.t;
  s.result.mean = time > 0.f ? s.scalar_integral / time : s.scalar;
  s.done = true;
}

// Adds the scalar's integral over the first `share` of an accepted step (taking step_time of flow
// time) to the lane's, by Simpson's rule along the step's Hermite path, and moves its scalar to
// that point.
FC_HOST_DEVICE inline void integrate_scalar(const FieldView& f, const float* scalar, ImplicitLane& s, F4 ta, F4 pn, F4 tb, float step_time,
                                            float share) {
  const float mid = scalar_at(f, scalar, hermite_at(s.p, ta, pn, tb, 0.5f * share));
  const float end = scalar_at(f, scalar, share >= 1.f ? pn : hermite_at(s.p, ta, pn, tb, share));
  s.scalar_integral += (s.scalar + 4.f * mid + end) * (1.f / 6.f) * share * step_time;
  s.scalar = end;
}

// One sample: backward along the flow from p0 until a termination surface (§3). Samples on a
// face that is one, where the flow comes in through it, are terminated there at time 0.
FC_HOST_DEVICE inline ImplicitLane start_sample(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, glm::vec3 p0) {
  ImplicitLane s;
  s.p = f4(p0);
  s.h = c.h;
  if (!finite3(s.p) || sample(f, s.p, s.v) != SampleStatus::Ok) {
    finish_lane(s, not_terminated(ImplicitFlag::Outside, 0.f));
    return s;
  }
  s.max_speed = length3(s.v);
  if (c.mean_of) s.scalar = scalar_at(f, c.mean_of, s.p);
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

// A launcher's next path from samples [next, end) of `grid`: the first whose path does not end
// where it starts (those that do are stored as they come), its index and its lane; -1 when the
// range is done.
FC_HOST_DEVICE inline std::int64_t next_path(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, const SampleGrid& grid,
                                             const ImplicitArrays& out, std::int64_t& next, std::int64_t end, ImplicitLane& lane) {
  while (next < end) {
    const std::int64_t i = next++;
    lane = start_sample(f, c, surfaces, n, grid.position(i));
    if (!lane.done) return i;
    store_sample(out, i, lane.result);
  }
  return -1;
}

// Before an attempt: false (and the lane done) at the step limit, a stall or a NaN.
FC_HOST_DEVICE inline bool begin_attempt(const ImplicitConfig& c, ImplicitLane& s, float& speed) {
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

// After an attempt of the step dt = -h / speed (the Dormand-Prince outcome, its stages outside
// the box on the field continued outward): an accepted step moves the lane on, or ends it where
// its path meets a surface or leaves the box, or at a limit; a rejected one shrinks h for the
// next attempt.
FC_HOST_DEVICE inline void finish_attempt(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane& s, float speed,
                           F4 pn, F4 vn, float err) {
  if (!std::isfinite(err) || !finite3(pn)) return finish_lane(s, not_terminated(ImplicitFlag::InvalidField, s.max_speed));
  if (err > c.tolerance && s.h > c.h_min) {
    s.h = glm::max(s.h * step_factor(c.tolerance, err), c.h_min);
    return;
  }
  const float dt = -s.h / speed, moved = s.h;  // the step's time (negative) and length
  const F4 ta = dt * s.v, tb = dt * vn;
  const BoxExit exit = path_stays_inside(f, s.p, ta, pn, tb) ? BoxExit{} : box_exit_along_step(f, s.p, ta, pn, tb);
  // The stages past the boundary sampled the field continued outward, which bends the part of
  // the path inside as well: a step that leaves early is taken again, cut to end just past where
  // it left, so that only a sliver of it lies outside.
  if (exit.chord && exit.step_share() < 0.9f && s.h > c.h_min) {
    s.h = glm::max(s.h * exit.step_share() * 1.02f, c.h_min);
    return;
  }
  s.h = glm::clamp(s.h * step_factor(c.tolerance, err), c.h_min, c.h_max);
  ++s.step;
  ImplicitSample out;
  if (ends_on_step(f, c, surfaces, n, s.p, ta, pn, tb, exit, dt, s.t, s.max_speed, out)) {
    if (out.flag == ImplicitFlag::Terminated && out.time > c.max_time) return finish_lane(s, not_terminated(ImplicitFlag::TimeLimit, s.max_speed));
    if (c.mean_of && out.flag == ImplicitFlag::Terminated) integrate_scalar(f, c.mean_of, s, ta, pn, tb, -dt, glm::clamp((out.time - s.t) / -dt, 0.f, 1.f));
    return finish_lane(s, out);
  }
  s.t -= dt;
  if (c.mean_of) integrate_scalar(f, c.mean_of, s, ta, pn, tb, -dt, 1.f);
  if (s.t > c.max_time) return finish_lane(s, not_terminated(ImplicitFlag::TimeLimit, s.max_speed));
  // A step that moves far less than asked has met a critical point (as tracing says).
  if (length3(pn - s.p) < 0.1f * moved) return finish_lane(s, not_terminated(ImplicitFlag::CriticalPoint, s.max_speed));
  s.p = pn;
  s.v = vn;
}

// One attempt for each of K lanes, the field samples interleaved across them (K = 1: the plain
// per-sample form of a GPU thread).
template <int K>
FC_HOST_DEVICE inline void advance_lanes(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane* lanes) {
  F4 p[K], v[K], pn[K], vn[K];
  float speed[K], dt[K], err[K];
  bool live[K], last_outside[K];  // never set: stages outside the box sample its nearest point
  SampleStatus st[K];
  for (int j = 0; j < K; ++j) {
    live[j] = !lanes[j].done && begin_attempt(c, lanes[j], speed[j]);
    p[j] = lanes[j].p, v[j] = lanes[j].v;
    dt[j] = live[j] ? -lanes[j].h / speed[j] : 0.f;
    err[j] = 0.f;
  }
  dopri5_lanes<K, /*Extend=*/true>(f, p, v, dt, live, pn, vn, err, st, last_outside);
  for (int j = 0; j < K; ++j)
    if (live[j]) finish_attempt(f, c, surfaces, n, lanes[j], speed[j], pn[j], vn[j], err[j]);
}

FC_HOST_DEVICE inline ImplicitSample advect_sample(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, glm::vec3 p0) {
  ImplicitLane s = start_sample(f, c, surfaces, n, p0);
  while (!s.done) advance_lanes<1>(f, c, surfaces, n, &s);
  return s.result;
}

}  // namespace fc
