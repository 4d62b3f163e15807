#pragma once
// The CPU backend's paths in flight in AVX2 registers: x, y and z each across eight lanes, so
// one instruction does a stage's arithmetic, a trilinear lerp or a step-size update for all of
// them, and kGroups such groups of eight interleaved, so that each group's chain of dependent
// field samples runs while the others wait on theirs. The operations and their order are those
// of begin_attempt, dopri5_lanes<8, true>, interpolate_at and finish_attempt, element by element
// (no FMA contraction), so the results are the same bits (a test compares them on each way an
// attempt ends); the launcher picks this form where the CPU has AVX2 (Backend::avx2). The rare
// outcomes (a path that ends, leaves the box or meets another surface) stay with the shared
// per-lane functions: a change there needs no change here, and a change to the common outcomes
// must be made in both (the test fails until it is).
//
// A path's state stays across the lanes between attempts (LaneBlock); it goes to and from an
// ImplicitLane only where a path starts, or where the per-lane functions take an attempt's
// outcome. Corners are loaded 16 bytes at a time (x, y, z and the next sample's x, dropped) for
// two lanes into one register and transposed with shuffles: on the machines measured, AVX2
// gathers were slower than the plain per-lane form. Lanes enter and leave the registers by
// shuffles as well: a vector load over eight scalar stores cannot be store-forwarded, and that
// stall, on every attempt, cost more than the whole gain.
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

// Each group's cells (c[g]: a lane's first corner) at its offsets in them.
template <bool Wide, int G>
FC_LANES void interpolate(const FieldView& f, const float* const (*c)[8], const F8* tx, const F8* ty, const F8* tz, Lanes3* out) {
  const std::int64_t sy = f.stride_y, sz = f.stride_z;
  for (int g = 0; g < G; ++g) {
    const Lanes3 c0 = lerp(x_edge<Wide>(c[g], 0, tx[g]), x_edge<Wide>(c[g], sy, tx[g]), ty[g]);
    const Lanes3 c1 = lerp(x_edge<Wide>(c[g], sz, tx[g]), x_edge<Wide>(c[g], sz + sy, tx[g]), ty[g]);
    out[g] = lerp(c0, c1, tz[g]);
  }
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

// sample_nearest_inside for G groups of eight lanes.
template <int G>
FC_LANES void sample_nearest_inside(const FieldView& f, const Lanes3* p, Lanes3* out) {
  F8 tx[G], ty[G], tz[G];
  const float* c[G][8];
  bool wide = true;
  for (int g = 0; g < G; ++g) {
    I8 ix, iy, iz;
    grid_axis(f, p[g].x, 0, tx[g], ix);
    grid_axis(f, p[g].y, 1, ty[g], iy);
    grid_axis(f, p[g].z, 2, tz[g], iz);
    const I8 index = ix + f.nx * iy + f.nxy * iz;
    for (int j = 0; j < 8; ++j) c[g][j] = f.data + 3 * std::int64_t(index[j]);
    wide &= _mm256_movemask_ps(__m256(index < f.wide_limit)) == 0xFF;
  }
  if (wide) return interpolate<true, G>(f, c, tx, ty, tz, out);
  for (int g = 0; g < G; ++g) interpolate<false, 1>(f, &c[g], &tx[g], &ty[g], &tz[g], &out[g]);
}

// scalar_at for G groups of eight lanes: each lane's eight corners loaded one by one (two
// samples of a step's mean against the seven of its vectors; AVX2 gathers were slower).
template <int G>
FC_LANES void scalar_at(const FieldView& f, const float* s, const Lanes3* p, F8* out) {
  const std::int64_t nx = f.nx, nxy = f.nxy;
  for (int g = 0; g < G; ++g) {
    F8 tx, ty, tz;
    I8 ix, iy, iz;
    grid_axis(f, p[g].x, 0, tx, ix);
    grid_axis(f, p[g].y, 1, ty, iy);
    grid_axis(f, p[g].z, 2, tz, iz);
    const I8 index = ix + f.nx * iy + f.nxy * iz;
    float e[4][2][8];  // the x edges (y, z: 00, 10, 01, 11) of each lane, their two ends
    for (int j = 0; j < 8; ++j) {
      const float* c = s + index[j];
      const std::int64_t at[4] = {0, nx, nxy, nxy + nx};
      for (int k = 0; k < 4; ++k) e[k][0][j] = c[at[k]], e[k][1][j] = c[at[k] + 1];
    }
    F8 x_edge[4];
    for (int k = 0; k < 4; ++k) {
      const F8 a = F8(_mm256_loadu_ps(e[k][0])), b = F8(_mm256_loadu_ps(e[k][1]));
      x_edge[k] = a + tx * (b - a);
    }
    const F8 c0 = x_edge[0] + ty * (x_edge[1] - x_edge[0]), c1 = x_edge[2] + ty * (x_edge[3] - x_edge[2]);
    out[g] = c0 + tz * (c1 - c0);
  }
}

// dopri5_lanes<8, /*Extend=*/true> in registers for G groups: every stage samples the field
// continued outward, so every attempt completes. Lanes with dt = 0 compute nothing that is used.
template <int G>
FC_LANES void dopri5(const FieldView& f, const Lanes3* p, const Lanes3* k1, const F8* dt, Lanes3* out, Lanes3* k7, F8* err) {
  Lanes3 q[G], k2[G], k3[G], k4[G], k5[G], k6[G];
  for (int g = 0; g < G; ++g) q[g] = p[g] + dt[g] * (0.2f * k1[g]);
  sample_nearest_inside<G>(f, q, k2);
  for (int g = 0; g < G; ++g) q[g] = p[g] + dt[g] * ((3.f / 40.f) * k1[g] + (9.f / 40.f) * k2[g]);
  sample_nearest_inside<G>(f, q, k3);
  for (int g = 0; g < G; ++g) q[g] = p[g] + dt[g] * ((44.f / 45.f) * k1[g] - (56.f / 15.f) * k2[g] + (32.f / 9.f) * k3[g]);
  sample_nearest_inside<G>(f, q, k4);
  for (int g = 0; g < G; ++g)
    q[g] = p[g] + dt[g] * ((19372.f / 6561.f) * k1[g] - (25360.f / 2187.f) * k2[g] + (64448.f / 6561.f) * k3[g] - (212.f / 729.f) * k4[g]);
  sample_nearest_inside<G>(f, q, k5);
  for (int g = 0; g < G; ++g)
    q[g] = p[g] + dt[g] * ((9017.f / 3168.f) * k1[g] - (355.f / 33.f) * k2[g] + (46732.f / 5247.f) * k3[g] + (49.f / 176.f) * k4[g] -
                           (5103.f / 18656.f) * k5[g]);
  sample_nearest_inside<G>(f, q, k6);
  for (int g = 0; g < G; ++g)
    out[g] = p[g] + dt[g] * ((35.f / 384.f) * k1[g] + (500.f / 1113.f) * k3[g] + (125.f / 192.f) * k4[g] - (2187.f / 6784.f) * k5[g] +
                             (11.f / 84.f) * k6[g]);
  sample_nearest_inside<G>(f, out, k7);
  for (int g = 0; g < G; ++g) {
    const Lanes3 e = dt[g] * ((71.f / 57600.f) * k1[g] - (71.f / 16695.f) * k3[g] + (71.f / 1920.f) * k4[g] - (17253.f / 339200.f) * k5[g] +
                              (22.f / 525.f) * k6[g] - (1.f / 40.f) * k7[g]);
    err[g] = F8(_mm256_sqrt_ps(__m256(e.x * e.x + e.y * e.y + e.z * e.z)));  // length3: (x + y) + z
  }
}

FC_LANES F8 splat8(float x) { return F8{} + x; }
FC_LANES F8 select(I8 m, F8 a, F8 b) { return m ? a : b; }
FC_LANES Lanes3 select(I8 m, const Lanes3& a, const Lanes3& b) { return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)}; }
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

// Eight paths' state across the lanes, kept there between attempts (the ImplicitLane fields the
// common outcomes change; a lane of no path has busy 0).
struct LaneBlock {
  Lanes3 p, v;
  F8 t, h, max_speed;
  F8 scalar, scalar_integral;  // the mean's (ImplicitLane's): untouched without one
  I8 step, busy;
};

inline ImplicitLane lane_of(const LaneBlock& b, int j) {
  ImplicitLane s;
  s.p = F4{b.p.x[j], b.p.y[j], b.p.z[j], 0.f};
  s.v = F4{b.v.x[j], b.v.y[j], b.v.z[j], 0.f};
  s.t = b.t[j], s.h = b.h[j], s.max_speed = b.max_speed[j];
  s.scalar = b.scalar[j], s.scalar_integral = b.scalar_integral[j];
  s.step = b.step[j];
  return s;
}

inline void set_lane(LaneBlock& b, int j, const ImplicitLane& s) {
  b.p.x[j] = s.p[0], b.p.y[j] = s.p[1], b.p.z[j] = s.p[2];
  b.v.x[j] = s.v[0], b.v.y[j] = s.v[1], b.v.z[j] = s.v[2];
  b.t[j] = s.t, b.h[j] = s.h, b.max_speed[j] = s.max_speed;
  b.scalar[j] = s.scalar, b.scalar_integral[j] = s.scalar_integral;
  b.step[j] = s.step;
  b.busy[j] = -1;
}

// One attempt's outcome for the lanes the per-lane functions take: those begin_attempt ends
// (mask `ends`), and those whose outcome is not a common one (`rare`), with what finish_attempt
// needs of them.
struct RareLanes {
  int ends = 0, rare = 0;
  Lanes3 pn, vn;
  F8 speed, err;
};

// One attempt for each busy lane of G blocks: begin_attempt, the attempt and finish_attempt's
// common outcomes (a rejected step; an accepted one whose path stays in the box, with no surface
// but faces, within the time limit and not stalled) across the lanes. The lanes of any other
// outcome keep the state they had (with their new maximum speed) for the per-lane functions.
template <int G>
inline void attempt(const FieldView& f, const ImplicitConfig& c, LaneBlock* b, RareLanes* rare) {
  Lanes3 p[G], v[G], pn[G], vn[G];
  F8 dt[G], err[G], speed[G];
  I8 live[G];
  for (int g = 0; g < G; ++g) {
    p[g] = b[g].p, v[g] = b[g].v;
    speed[g] = length3(v[g]);
    // begin_attempt: the lanes it would end go through it.
    const I8 ends = b[g].busy & ((b[g].step >= c.max_steps) | ~(speed[g] <= 3.40282347e38f) | ~(speed[g] > c.min_speed));
    live[g] = b[g].busy & ~ends;
    b[g].max_speed = select(live[g] & (speed[g] > b[g].max_speed), speed[g], b[g].max_speed);
    dt[g] = select(live[g], -b[g].h / speed[g], F8{});
    rare[g].ends = _mm256_movemask_ps(__m256(ends));
  }
  dopri5<G>(f, p, v, dt, pn, vn, err);
  // integrate_scalar over a whole step: the scalar at the middle of its Hermite path (hermite_at
  // at s = 1/2, whose weights are exact) and at its end, for every lane; the moving ones keep it.
  F8 mid[G], end[G];
  if (c.mean_of) {
    Lanes3 q[G];
    for (int g = 0; g < G; ++g) q[g] = 0.5f * p[g] + 0.125f * (dt[g] * v[g]) + 0.5f * pn[g] + (-0.125f) * (dt[g] * vn[g]);
    scalar_at<G>(f, c.mean_of, q, mid);
    scalar_at<G>(f, c.mean_of, pn, end);
  }
  for (int g = 0; g < G; ++g) {
    LaneBlock& s = b[g];
    const F8 factor = step_factor(c.tolerance, err[g]);
    const I8 rejected = (err[g] > c.tolerance) & (s.h > c.h_min);
    const Lanes3 ta = dt[g] * v[g], tb = dt[g] * vn[g];
    const I8 stays = inside(f, p[g] + (1.f / 3.f) * ta) & inside(f, pn[g] - (1.f / 3.f) * tb) & inside(f, pn[g]);
    const F8 t_next = s.t - dt[g];
    const I8 stalled = length3(pn[g] - p[g]) < 0.1f * s.h;
    const I8 moves = ~rejected & stays & (c.other_surfaces ? I8{} : ~I8{}) & ~(t_next > c.max_time) & ~stalled;
    const I8 common = live[g] & (err[g] <= 3.40282347e38f) & finite3(pn[g]) & (rejected | moves);
    rare[g].rare = _mm256_movemask_ps(__m256(live[g] & ~common));
    if (rare[g].rare) rare[g].pn = pn[g], rare[g].vn = vn[g], rare[g].speed = speed[g], rare[g].err = err[g];
    const F8 h_next = select(rejected, max_glm(s.h * factor, splat8(c.h_min)), clamp_glm(s.h * factor, c.h_min, c.h_max));
    const I8 moved = common & ~rejected;
    s.h = select(common, h_next, s.h);
    s.step -= moved;  // a mask is -1
    s.t = select(moved, t_next, s.t);
    s.p = select(moved, pn[g], s.p);
    s.v = select(moved, vn[g], s.v);
    if (c.mean_of) {
      const F8 integral = s.scalar_integral + (s.scalar + 4.f * mid[g] + end[g]) * (1.f / 6.f) * 1.f * -dt[g];
      s.scalar_integral = select(moved, integral, s.scalar_integral);
      s.scalar = select(moved, end[g], s.scalar);
    }
  }
}

inline constexpr int kGroups = 2;  // two groups of eight hid most of one group's latency; three gained little more

// The CPU backend's advection of samples [begin, end) of `grid`: kGroups * 8 paths in flight,
// each lane refilled from the range as its path ends.
inline void advect_range(const FieldView& f, const ImplicitConfig& c, const TerminationSurface* surfaces, int n, const SampleGrid& grid,
                         const ImplicitArrays& out, std::int64_t begin, std::int64_t end) {
  LaneBlock b[kGroups];
  std::int64_t index[kGroups][8];
  std::int64_t next = begin;
  auto refill = [&](int g, int j) {
    ImplicitLane s;
    index[g][j] = next_path(f, c, surfaces, n, grid, out, next, end, s);
    if (index[g][j] >= 0) set_lane(b[g], j, s);
    else b[g].busy[j] = 0;
  };
  for (int g = 0; g < kGroups; ++g) {
    b[g] = LaneBlock{};
    for (int j = 0; j < 8; ++j) refill(g, j);
  }
  for (;;) {
    int busy = 0;
    for (int g = 0; g < kGroups; ++g) busy |= _mm256_movemask_ps(__m256(b[g].busy));
    if (!busy) return;
    RareLanes rare[kGroups];
    attempt<kGroups>(f, c, b, rare);
    for (int g = 0; g < kGroups; ++g)
      for (int m = rare[g].ends | rare[g].rare; m; m &= m - 1) {
        const int j = __builtin_ctz(m);
        ImplicitLane s = lane_of(b[g], j);
        if (rare[g].ends >> j & 1) {
          float speed;
          begin_attempt(c, s, speed);
        } else {
          const Lanes3& pn = rare[g].pn;
          const Lanes3& vn = rare[g].vn;
          finish_attempt(f, c, surfaces, n, s, rare[g].speed[j], F4{pn.x[j], pn.y[j], pn.z[j], 0.f}, F4{vn.x[j], vn.y[j], vn.z[j], 0.f},
                         rare[g].err[j]);
        }
        if (!s.done) {
          set_lane(b[g], j, s);
          continue;
        }
        store_sample(out, index[g][j], s.result);
        refill(g, j);
      }
  }
}

}  // namespace fc::avx2

#pragma GCC pop_options

#endif
