#pragma once
// The CPU backend's eight paths in flight (advance_lanes<8>, implicit_kernels.h), with the
// Dormand-Prince attempt in AVX2 registers: x, y and z each across the eight lanes, so one
// instruction does a stage's arithmetic or a trilinear lerp for all of them. The operations and
// their order are those of dopri5_lanes<8, true> and interpolate_at, element by element (no
// FMA contraction), so the results are the same bits (a test compares them); the launcher
// picks this form where the CPU has AVX2 (Backend::avx2). The begin and finish of each attempt
// stay the shared per-lane functions.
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

// The corner `o` floats past each lane's cell start, 16 bytes per lane (Wide: the sample after
// it exists) or its three floats.
template <bool Wide>
FC_LANES __m128 corner_of(const float* c) {
  if constexpr (Wide) return _mm_loadu_ps(c);
  else return _mm_setr_ps(c[0], c[1], c[2], 0.f);
}

template <bool Wide>
FC_LANES Lanes3 corner(const float* const* c, std::int64_t o) {
  return transpose_in(two(corner_of<Wide>(c[0] + o), corner_of<Wide>(c[4] + o)), two(corner_of<Wide>(c[1] + o), corner_of<Wide>(c[5] + o)),
                      two(corner_of<Wide>(c[2] + o), corner_of<Wide>(c[6] + o)), two(corner_of<Wide>(c[3] + o), corner_of<Wide>(c[7] + o)));
}

// interpolate_at's lerps, component by component, in its order: each edge along x as soon as
// its two corners are in (c00 = c000 + tx (c100 - c000), ...), then y, then z, so that few
// values are live at once (eight corners of three components would not fit the 16 registers).
FC_LANES Lanes3 lerp(const Lanes3& a, const Lanes3& b, F8 t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)}; }

template <bool Wide>
FC_LANES Lanes3 interpolate(const FieldView& f, const float* const* c, F8 tx, F8 ty, F8 tz) {
  const std::int64_t sx = 3, sy = f.stride_y, sz = f.stride_z;
  auto x_edge = [&](std::int64_t o) { return lerp(corner<Wide>(c, o), corner<Wide>(c, o + sx), tx); };
  const Lanes3 c0 = lerp(x_edge(0), x_edge(sy), ty);
  const Lanes3 c1 = lerp(x_edge(sz), x_edge(sz + sy), ty);
  return lerp(c0, c1, tz);
}

// One axis of sample_nearest_inside's grid position: clamped into [0, dims - 1], then the cell
// (the last one on the upper face) and the offset in it.
FC_LANES void grid_axis(const FieldView& f, F8 q, int a, F8& t, I8& cell) {
  F8 g = (q - f.origin4[a]) * f.inv_spacing4[a];
  const F8 zero{}, top = zero + f.grid_max4[a], last = zero + f.cell_max4[a];
  g = g > zero ? g : zero;  // max4 (NaN takes the lower bound)
  g = g < top ? g : top;    // min4
  cell = __builtin_convertvector(g < last ? g : last, I8);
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
  bool wide = true;
  for (int j = 0; j < 8; ++j) {
    c[j] = f.data + 3 * std::int64_t(index[j]);
    wide &= index[j] < f.wide_limit;
  }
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
#undef FC_LANES

// advance_lanes<8> with the attempt above.
inline void advance_lanes(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, ImplicitLane* lanes) {
  F4 p[8], v[8], pn[8], vn[8];
  float speed[8], dt[8];
  bool live[8];
  for (int j = 0; j < 8; ++j) {
    live[j] = !lanes[j].done && begin_attempt(c, lanes[j], speed[j]);
    p[j] = lanes[j].p, v[j] = lanes[j].v;
    dt[j] = live[j] ? -lanes[j].h / speed[j] : 0.f;
  }
  Lanes3 out, k7;
  F8 err;
  dopri5(f, to_lanes(p), to_lanes(v), F8(_mm256_setr_ps(dt[0], dt[1], dt[2], dt[3], dt[4], dt[5], dt[6], dt[7])), out, k7, err);
  from_lanes(out, pn);
  from_lanes(k7, vn);
  alignas(32) float errs[8];
  _mm256_store_ps(errs, __m256(err));
  for (int j = 0; j < 8; ++j)
    if (live[j]) finish_attempt(f, c, surfaces, n, lanes[j], speed[j], pn[j], vn[j], errs[j]);
}

}  // namespace fc::avx2

#pragma GCC pop_options

#endif
