#pragma once
// The CPU backend's eight paths in flight (advance_lanes<8>, implicit_kernels.h) in AVX2
// registers: x, y and z each across the eight lanes, so one instruction does a stage's
// arithmetic, a trilinear lerp or a step-size update for all of them. The operations and their
// order are those of begin_attempt, dopri5_lanes<8, true>, interpolate_at and finish_attempt,
// element by element (no FMA contraction), so the results are the same bits (a test compares
// them on each way an attempt ends); the launcher picks this form where the CPU has AVX2
// (Backend::avx2). The rare outcomes (a path that ends, leaves the box or meets another
// surface) stay with the shared per-lane functions: a change there needs no change here, and a
// change to the common outcomes must be made in both (the test fails until it is).
//
// Corners are loaded 16 bytes at a time (x, y, z and the next sample's x, dropped) for two
// lanes into one register and transposed with shuffles: on the machines measured, AVX2 gathers
// were slower than the plain per-lane form. Lanes enter and leave the registers by shuffles as
// well: a vector load over eight scalar stores cannot be store-forwarded, and that stall cost
// more than the whole gain.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define FLOWCAVE_HAS_AVX2_LANES 1

#include <immintrin.h>

#include <cstdint>

#include "gpu/implicit/implicit_kernels.h"

#pragma GCC push_options
#pragma GCC target("avx2")

namespace fc::avx2 {

typedef float F8 __attribute__((vector_size(32)));
typedef int I8 __attribute__((vector_size(32)));

// Eight lanes' x, y and z.
struct Lanes3 {
  F8 x, y, z;
};

#define FC_LANES __attribute__((always_inline)) inline
FC_LANES Lanes3 operator+(const Lanes3& a, const Lanes3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
FC_LANES Lanes3 operator-(const Lanes3& a, const Lanes3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
FC_LANES Lanes3 operator*(float s, const Lanes3& a) { return {s * a.x, s * a.y, s * a.z}; }
FC_LANES Lanes3 operator*(F8 s, const Lanes3& a) { return {s * a.x, s * a.y, s * a.z}; }

// Four registers holding lanes (j, j + 4), j = 0..3, each x y z w, as x, y, z across the lanes.
FC_LANES Lanes3 transpose_in(__m256 r0, __m256 r1, __m256 r2, __m256 r3) {
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  return {F8(_mm256_shuffle_ps(t0, t2, 0x44)), F8(_mm256_shuffle_ps(t0, t2, 0xEE)), F8(_mm256_shuffle_ps(t1, t3, 0x44))};
}

FC_LANES __m256 two(__m128 low, __m128 high) { return _mm256_insertf128_ps(_mm256_castps128_ps256(low), high, 1); }

FC_LANES Lanes3 to_lanes(const F4* v) {
  return transpose_in(two(__m128(v[0]), __m128(v[4])), two(__m128(v[1]), __m128(v[5])), two(__m128(v[2]), __m128(v[6])), two(__m128(v[3]), __m128(v[7])));
}

FC_LANES void from_lanes(const Lanes3& a, F4* v) {
  const __m256 w = _mm256_setzero_ps();
  const __m256 t0 = _mm256_unpacklo_ps(__m256(a.x), __m256(a.y)), t1 = _mm256_unpackhi_ps(__m256(a.x), __m256(a.y));
  const __m256 t2 = _mm256_unpacklo_ps(__m256(a.z), w), t3 = _mm256_unpackhi_ps(__m256(a.z), w);
  const __m256 r[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xEE), _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xEE)};
  for (int j = 0; j < 4; ++j) {
    v[j] = F4(_mm256_castps256_ps128(r[j]));
    v[j + 4] = F4(_mm256_extractf128_ps(r[j], 1));
  }
}

// One corner: 16 bytes (Wide: the sample after it exists) or its three floats.
template <bool Wide>
FC_LANES __m128 corner_of(const float* c) {
  if constexpr (Wide) return _mm_loadu_ps(c);
  else return _mm_setr_ps(c[0], c[1], c[2], 0.f);
}

// The corner `o` floats past each lane's cell start, across the lanes.
template <bool Wide>
FC_LANES Lanes3 corner(const float* const* c, std::int64_t o) {
  return transpose_in(two(corner_of<Wide>(c[0] + o), corner_of<Wide>(c[4] + o)), two(corner_of<Wide>(c[1] + o), corner_of<Wide>(c[5] + o)),
                      two(corner_of<Wide>(c[2] + o), corner_of<Wide>(c[6] + o)), two(corner_of<Wide>(c[3] + o), corner_of<Wide>(c[7] + o)));
}

// interpolate_at's lerps, component by component, in its order: each edge along x as soon as
// its two corners are in (c00 = c000 + tx (c100 - c000), ...), then y, then z, so that few
// values are live at once (eight corners of three components would not fit the 16 registers).
FC_LANES Lanes3 lerp(const Lanes3& a, const Lanes3& b, F8 t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)}; }

// The cell edge along x from corner o (lambdas would not inherit always_inline).
template <bool Wide>
FC_LANES Lanes3 x_edge(const float* const* c, std::int64_t o, F8 tx) { return lerp(corner<Wide>(c, o), corner<Wide>(c, o + 3), tx); }

template <bool Wide>
FC_LANES Lanes3 interpolate(const FieldView& f, const float* const* c, F8 tx, F8 ty, F8 tz) {
  const std::int64_t sy = f.stride_y, sz = f.stride_z;
  const Lanes3 c0 = lerp(x_edge<Wide>(c, 0, tx), x_edge<Wide>(c, sy, tx), ty);
  const Lanes3 c1 = lerp(x_edge<Wide>(c, sz, tx), x_edge<Wide>(c, sz + sy, tx), ty);
  return lerp(c0, c1, tz);
}

// One axis of sample_nearest_inside's grid position: clamped into [0, dims - 1], then the cell
// (the last one on the upper face) and the offset in it.
FC_LANES void grid_axis(const FieldView& f, F8 q, int a, F8& t, I8& cell) {
  F8 g = (q - f.origin4[a]) * f.inv_spacing4[a];
  // MAXPS and MINPS select as max4 and min4 do (a > b ? a : b, a < b ? a : b; a NaN g takes 0).
  g = F8(_mm256_min_ps(_mm256_max_ps(__m256(g), _mm256_setzero_ps()), _mm256_set1_ps(f.grid_max4[a])));
  cell = __builtin_convertvector(F8(_mm256_min_ps(__m256(g), _mm256_set1_ps(f.cell_max4[a]))), I8);
  t = g - __builtin_convertvector(cell, F8);
}

// sample_nearest_inside for the eight lanes.
FC_LANES Lanes3 sample_nearest_inside(const FieldView& f, const Lanes3& p) {
  F8 tx, ty, tz;
  I8 ix, iy, iz;
  grid_axis(f, p.x, 0, tx, ix);
  grid_axis(f, p.y, 1, ty, iy);
  grid_axis(f, p.z, 2, tz, iz);
  const I8 index = ix + f.nx * iy + f.nxy * iz;
  const float* c[8];
  for (int j = 0; j < 8; ++j) c[j] = f.data + 3 * std::int64_t(index[j]);
  const bool wide = _mm256_movemask_ps(__m256(index < f.wide_limit)) == 0xFF;
  return wide ? interpolate<true>(f, c, tx, ty, tz) : interpolate<false>(f, c, tx, ty, tz);
}

// dopri5_lanes<8, /*Extend=*/true> in registers: every stage samples the field continued
// outward, so every attempt completes. Lanes with dt = 0 compute nothing that is used.
FC_LANES void dopri5(const FieldView& f, const Lanes3& p, const Lanes3& k1, F8 dt, Lanes3& out, Lanes3& k7, F8& err) {
  const Lanes3 k2 = sample_nearest_inside(f, p + dt * (0.2f * k1));
  const Lanes3 k3 = sample_nearest_inside(f, p + dt * ((3.f / 40.f) * k1 + (9.f / 40.f) * k2));
  const Lanes3 k4 = sample_nearest_inside(f, p + dt * ((44.f / 45.f) * k1 - (56.f / 15.f) * k2 + (32.f / 9.f) * k3));
  const Lanes3 k5 = sample_nearest_inside(
      f, p + dt * ((19372.f / 6561.f) * k1 - (25360.f / 2187.f) * k2 + (64448.f / 6561.f) * k3 - (212.f / 729.f) * k4));
  const Lanes3 k6 = sample_nearest_inside(
      f, p + dt * ((9017.f / 3168.f) * k1 - (355.f / 33.f) * k2 + (46732.f / 5247.f) * k3 + (49.f / 176.f) * k4 - (5103.f / 18656.f) * k5));
  out = p + dt * ((35.f / 384.f) * k1 + (500.f / 1113.f) * k3 + (125.f / 192.f) * k4 - (2187.f / 6784.f) * k5 + (11.f / 84.f) * k6);
  k7 = sample_nearest_inside(f, out);
  const Lanes3 e = dt * ((71.f / 57600.f) * k1 - (71.f / 16695.f) * k3 + (71.f / 1920.f) * k4 - (17253.f / 339200.f) * k5 +
                         (22.f / 525.f) * k6 - (1.f / 40.f) * k7);
  err = F8(_mm256_sqrt_ps(__m256(e.x * e.x + e.y * e.y + e.z * e.z)));  // length3: (x + y) + z
}

FC_LANES F8 splat8(float x) { return F8{} + x; }
FC_LANES F8 select(I8 m, F8 a, F8 b) { return m ? a : b; }
// glm's max and min (x < y ? y : x, y < x ? y : x), as the per-lane code uses them.
FC_LANES F8 max_glm(F8 x, F8 y) { return x < y ? y : x; }
FC_LANES F8 min_glm(F8 x, F8 y) { return y < x ? y : x; }
FC_LANES F8 clamp_glm(F8 x, float lo, float hi) { return min_glm(max_glm(x, splat8(lo)), splat8(hi)); }
FC_LANES F8 length3(const Lanes3& a) { return F8(_mm256_sqrt_ps(__m256(a.x * a.x + a.y * a.y + a.z * a.z))); }
FC_LANES I8 inside(const FieldView& f, const Lanes3& q) {
  return (q.x >= f.origin.x) & (q.y >= f.origin.y) & (q.z >= f.origin.z) & (q.x <= f.upper.x) & (q.y <= f.upper.y) & (q.z <= f.upper.z);
}
FC_LANES I8 finite3(const Lanes3& a) { return ((a.x - a.x) == 0.f) & ((a.y - a.y) == 0.f) & ((a.z - a.z) == 0.f); }

// fifth_root, lane by lane: the bits' fifth (unsigned, by the multiply-high of 0xCCCCCCCD, exact
// for every 32-bit value), then the same three Newton steps.
FC_LANES F8 fifth_root(F8 x) {
  const __m256i bits = __m256i(x), m = _mm256_set1_epi32(int(0xCCCCCCCDu));
  const __m256i even = _mm256_srli_epi64(_mm256_mul_epu32(bits, m), 34);
  const __m256i odd = _mm256_srli_epi64(_mm256_mul_epu32(_mm256_srli_epi64(bits, 32), m), 34);
  const __m256i fifth = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
  F8 y = F8(_mm256_add_epi32(fifth, _mm256_set1_epi32(0x32CCCCCD)));
  for (int k = 0; k < 3; ++k) {
    const F8 y2 = y * y;
    y = 0.2f * (4.f * y + x / (y2 * y2));
  }
  return y;
}

FC_LANES F8 step_factor(float tolerance, F8 err) {
  const F8 factor = clamp_glm(kStepSafety * fifth_root(clamp_glm(tolerance / err, 5e-4f, 6e3f)), 0.2f, 5.f);
  return select(err > 0.f, factor, splat8(5.f));
}
#undef FC_LANES

template <class T, class Get>
inline T gather_lanes(Get get) {
  return T{get(0), get(1), get(2), get(3), get(4), get(5), get(6), get(7)};
}

// advance_lanes<8>, each lane's outcome the same bits: begin_attempt, the attempt and
// finish_attempt's common outcomes (a rejected step; an accepted one whose path stays in the box,
// with no surface but faces, within the time limit and not stalled) across the lanes; a lane
// with any other outcome goes through the per-lane begin_attempt or finish_attempt, which end
// it or cut its step, from the state it had.
inline void advance_lanes(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane* lanes) {
  F4 p4[8], v4[8];
  for (int j = 0; j < 8; ++j) p4[j] = lanes[j].p, v4[j] = lanes[j].v;
  const Lanes3 p = to_lanes(p4), v = to_lanes(v4);
  const F8 h = gather_lanes<F8>([&](int j) { return lanes[j].h; });
  const F8 t = gather_lanes<F8>([&](int j) { return lanes[j].t; });
  const F8 max_speed = gather_lanes<F8>([&](int j) { return lanes[j].max_speed; });
  const I8 step = gather_lanes<I8>([&](int j) { return lanes[j].step; });
  const I8 done = gather_lanes<I8>([&](int j) { return lanes[j].done ? -1 : 0; });

  // begin_attempt: the lanes it would end go through it.
  const F8 speed = length3(v);
  const I8 ends = ~done & ((step >= c.max_steps) | ~(speed <= 3.40282347e38f) | ~(speed > c.min_speed));
  const I8 live = ~done & ~ends;
  const F8 new_max_speed = speed > max_speed ? speed : max_speed;
  float speeds[8];
  for (int j = 0; j < 8; ++j) {
    speeds[j] = speed[j];
    if (ends[j]) begin_attempt(c, lanes[j], speeds[j]);
    else if (live[j]) lanes[j].max_speed = new_max_speed[j];
  }
  const F8 dt = select(live, -h / speed, F8{});

  Lanes3 pn, vn;
  F8 err;
  dopri5(f, p, v, dt, pn, vn, err);

  // finish_attempt's common outcomes.
  const F8 factor = step_factor(c.tolerance, err);
  const I8 rejected = (err > c.tolerance) & (h > c.h_min);
  const Lanes3 ta = dt * v, tb = dt * vn;
  const I8 stays = inside(f, p + (1.f / 3.f) * ta) & inside(f, pn - (1.f / 3.f) * tb) & inside(f, pn);
  const F8 t_next = t - dt;
  const I8 stalled = length3(pn - p) < 0.1f * h;
  const I8 moves = ~rejected & stays & (c.other_surfaces ? I8{} : ~I8{}) & ~(t_next > c.max_time) & ~stalled;
  const I8 simple = live & (err <= 3.40282347e38f) & finite3(pn) & (rejected | moves);
  const F8 h_next = select(rejected, max_glm(h * factor, splat8(c.h_min)), clamp_glm(h * factor, c.h_min, c.h_max));

  F4 pn4[8], vn4[8];
  from_lanes(pn, pn4);
  from_lanes(vn, vn4);
  for (int j = 0; j < 8; ++j) {
    if (!live[j]) continue;
    ImplicitLane& s = lanes[j];
    if (!simple[j]) {
      finish_attempt(f, c, surfaces, n, s, speeds[j], pn4[j], vn4[j], err[j]);
      continue;
    }
    s.h = h_next[j];
    if (rejected[j]) continue;
    ++s.step;
    s.t = t_next[j];
    s.p = pn4[j];
    s.v = vn4[j];
  }
}

}  // namespace fc::avx2

#pragma GCC pop_options

#endif
