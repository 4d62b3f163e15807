#pragma once
// Per-voxel functions of line AO's step 5 (gpu/ao/line_ao.h), over plain arrays: the stencil
// merged from the six hemispheres, a neighbour's log(1 - a), and, once a voxel's neighbours are
// summed per set of ray bins, the bins' occlusion per hemisphere with each line's own passes
// taken out. The CPU pool and the CUDA kernel run these bodies; each sums the neighbours its
// own way (the CPU along occupied row bits, the GPU one thread per stencil entry).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

// The attenuation w(d, r) of eq. 6.
FC_HOST_DEVICE inline float ao_weight(float d, float r) {
  if (!(d >= 0.f) || d > r) return 0.f;
  const float t = 1.f - d / r;
  return t * t * t * t * (4.f * d / r + 1.f);
}

// exp(-700) is below what 1 - exp(x) shows next to 1; clamping there keeps 2^k in range.
inline constexpr double kLowestLog = -700.0;

// An occlusion below this (as -log(1 - o)) is 0: far below what a float stores next to 1, and
// above the rounding left when a line's own passes are taken out of a bin only it occupies.
inline constexpr double kNegligibleLog = 1e-12;

// 1 - exp(x) for kLowestLog <= x <= 0, to about 2e-13 absolute: a polynomial the compiler
// vectorizes, where libm's expm1 was an eighth of the whole run (a call per bin and voxel).
FC_HOST_DEVICE inline double one_minus_exp(double x) {
  // x = k ln 2 + r with |r| <= ln 2 / 2; exp(r) by its Taylor series, 2^k by exponent bits.
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 0.693147180369123816490, kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer in the low bits
  const double shifted = x * kLog2e + kShift;
  const double k = shifted - kShift;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Horner's scheme over 1/n!, n = 10 .. 0 (the next term is below 3e-13; two more cost 3%).
  const double poly =
      1.0 + r * (1.0 + r * (1.0 / 2 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720 + r * (1.0 / 5040 + r * (1.0 / 40320 +
      r * (1.0 / 362880 + r * (1.0 / 3628800))))))))));
  std::int64_t bits, shift_bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  std::memcpy(&shift_bits, &kShift, sizeof shift_bits);
  const std::int64_t exponent = (bits - shift_bits + 1023) << 52;
  double scale;
  std::memcpy(&scale, &exponent, sizeof scale);
  return 1.0 - poly * scale;
}

// log(1 - a) of a neighbour holding n lines at squared distance q: a = n / max_count * w(d, r)
// (tabled, [n * squares + q], when `table` is not null). The approximation on a k times
// coarser grid reads a coarse voxel as the k^3 fine ones it covers, each with the mean fine
// density (`layers` = k^3; `inverse_max`: 1 / (k^2 x the fine grid's max count)).
struct OpenLogView {
  float inverse_max = 0.f, r = 1.f;
  double layers = 1.0;
  std::uint64_t squares = 0;
  const double* table = nullptr;
  FC_HOST_DEVICE double direct(std::uint32_t n, std::uint32_t q) const {
    const double a = double(float(n) * inverse_max * ao_weight(std::sqrt(float(q)), r));
    return layers * log1p(-(a < 1.0 - 1e-7 ? a : 1.0 - 1e-7));
  }
  FC_HOST_DEVICE double operator()(std::uint32_t n, std::uint32_t q) const { return table ? table[std::uint64_t(n) * squares + q] : direct(n, q); }
};

// The six hemispheres' ray bins merged into one ball of offsets within r (gpu/ao/line_ao.cpp
// MergedStencil builds it), as arrays: entries row by row, x fastest.
struct AoStencilView {
  int reach = 0;
  const int* row_reach = nullptr;            // per (dz, dy) row: the largest |dx| within r, or -1
  const std::uint32_t* row_base = nullptr;   // per row: the entry of dx = -row_reach
  const std::uint16_t* squared = nullptr;    // per entry: |offset|^2
  const std::uint16_t* bin_set = nullptr;    // per entry: its set of bins
  const std::uint32_t* set_first = nullptr;  // per set: where its bins start in set_bins
  const std::uint16_t* set_bins = nullptr;
  const std::uint32_t* bin_first = nullptr;  // per bin: where its sets start in bin_sets
  const std::uint16_t* bin_sets = nullptr;
  const std::uint8_t* hemisphere_of = nullptr;  // per bin
  int bin_base[7] = {};                      // hemisphere h owns bins bin_base[h] .. bin_base[h + 1]
  std::uint32_t set_count = 0, bin_count = 0, entry_count = 0;

  FC_HOST_DEVICE std::uint64_t row(int dz, int dy) const { return std::uint64_t(dz + reach) * std::uint64_t(2 * reach + 1) + std::uint64_t(dy + reach); }
  FC_HOST_DEVICE std::int32_t entry(glm::ivec3 o) const {
    if (o.y < -reach || o.y > reach || o.z < -reach || o.z > reach) return -1;
    const std::uint64_t r = row(o.z, o.y);
    return o.x >= -row_reach[r] && o.x <= row_reach[r] ? std::int32_t(row_base[r] + std::uint32_t(o.x + row_reach[r])) : -1;
  }
};

// What step 5 reads of the grid and the lines: (voxel, line) pairs that hold a vertex, grouped
// by voxel, and each line's voxels in order as step 1 counts them.
struct AoLinesView {
  const glm::i16vec3* voxel_of_pair = nullptr;  // per pair
  const std::uint32_t* line_of_pair = nullptr;  // per pair
  const std::uint32_t* path_first = nullptr;    // per line: where its voxels start in `path`
  const glm::i16vec3* path = nullptr;
  const std::uint32_t* counts = nullptr;        // lines passing each voxel, x fastest
  int size = 0;                                 // voxels along each axis
};

// The GPU's way to sum voxel c's neighbours, one stencil entry at a time: entry e's neighbour,
// when it lies in the grid and holds lines, gives log(1 - a) for the entry's set (false: none).
FC_HOST_DEVICE inline bool entry_log(const AoStencilView& st, const glm::i16vec3* offsets, const OpenLogView& log, const AoLinesView& lines, glm::ivec3 c,
                                     std::uint32_t e, double& value) {
  const glm::ivec3 v = c + glm::ivec3(offsets[e]);
  const int size = lines.size;
  if (v.x < 0 || v.y < 0 || v.z < 0 || v.x >= size || v.y >= size || v.z >= size) return false;
  const std::uint32_t n = lines.counts[(std::uint64_t(v.z) * std::uint64_t(size) + std::uint64_t(v.y)) * std::uint64_t(size) + std::uint64_t(v.x)];
  if (!n) return false;
  value = log(n, st.squared[e]);
  return true;
}

// One voxel's working arrays (set_delta, bin_delta, own_passes, set_changed and bin_changed
// zero at the start, and left so).
struct AoScratch {
  double *bin_log = nullptr, *bin_open = nullptr;   // per bin
  double *set_delta = nullptr, *bin_delta = nullptr;  // per set, per bin
  std::uint32_t* own_passes = nullptr;              // per entry
  std::uint32_t *touched_entry = nullptr, *touched_all = nullptr;  // per entry touched: it, and the lines in its voxel
  std::uint16_t *changed_sets = nullptr, *changed_bins = nullptr;
  std::uint8_t *set_changed = nullptr, *bin_changed = nullptr;
};

// Step 5's end for voxel c, whose pairs are [g0, g1): its bins from the sums per set
// (set_log), then for each pair's line the bins its own passes fall in recomputed without them,
// and the mean of each hemisphere's bins into out[pair][h].
FC_HOST_DEVICE inline void occlusion_of_voxel(const AoStencilView& st, const OpenLogView& open_log, const AoLinesView& lines, glm::ivec3 c,
                                              std::uint32_t g0, std::uint32_t g1, const double* set_log, const AoScratch& s, std::array<float, 6>* out) {
  for (std::uint32_t b = 0; b < st.bin_count; ++b) {
    double sum = 0.0;
    for (std::uint32_t k = st.bin_first[b]; k < st.bin_first[b + 1]; ++k) sum += set_log[st.bin_sets[k]];
    s.bin_log[b] = sum;
    s.bin_open[b] = sum > kLowestLog ? sum : kLowestLog;
  }
  for (std::uint32_t b = 0; b < st.bin_count; ++b) s.bin_open[b] = one_minus_exp(s.bin_open[b]);  // 1 - prod(1 - a)
  // Per hemisphere: the sum of its bins and how many are not open; a line changes a few.
  double hemisphere_sum[6] = {};
  int hemisphere_closed[6] = {};
  for (int h = 0; h < 6; ++h)
    for (int b = st.bin_base[h]; b < st.bin_base[h + 1]; ++b) {
      hemisphere_sum[h] += s.bin_open[b];
      hemisphere_closed[h] += s.bin_log[b] < 0.0;
    }
  const std::uint64_t size = std::uint64_t(lines.size);
  for (std::uint32_t i = g0; i < g1; ++i) {
    const std::uint32_t l = lines.line_of_pair[i];
    std::uint32_t touched = 0, changed_sets = 0, changed_bins = 0;
    for (std::uint32_t q = lines.path_first[l]; q < lines.path_first[l + 1]; ++q) {
      const glm::ivec3 v(lines.path[q]), o = v - c;
      // A path moves at most one voxel along each axis per step, so the next `beyond - 1`
      // steps are out of reach too.
      const int ax = o.x < 0 ? -o.x : o.x, ay = o.y < 0 ? -o.y : o.y, az = o.z < 0 ? -o.z : o.z;
      const int beyond = (ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az)) - st.reach;
      if (beyond > 0) {
        q += std::uint32_t(beyond - 1);
        continue;
      }
      const std::int32_t e = st.entry(o);
      if (e >= 0 && s.own_passes[e]++ == 0) {
        s.touched_entry[touched] = std::uint32_t(e);
        s.touched_all[touched++] = lines.counts[(std::uint64_t(v.z) * size + std::uint64_t(v.y)) * size + std::uint64_t(v.x)];
      }
    }
    for (std::uint32_t t = 0; t < touched; ++t) {
      const std::uint32_t e = s.touched_entry[t], all = s.touched_all[t], own = s.own_passes[e];
      const std::uint32_t rest = all - (all < own ? all : own);
      const std::uint16_t set = st.bin_set[e];
      if (!s.set_changed[set]) s.set_changed[set] = 1, s.changed_sets[changed_sets++] = set;
      s.set_delta[set] += (rest ? open_log(rest, st.squared[e]) : 0.0) - open_log(all, st.squared[e]);
      s.own_passes[e] = 0;
    }
    for (std::uint32_t k = 0; k < changed_sets; ++k) {
      const std::uint16_t set = s.changed_sets[k];
      for (std::uint32_t j = st.set_first[set]; j < st.set_first[set + 1]; ++j) {
        const std::uint16_t b = st.set_bins[j];
        if (!s.bin_changed[b]) s.bin_changed[b] = 1, s.changed_bins[changed_bins++] = b;
        s.bin_delta[b] += s.set_delta[set];
      }
      s.set_delta[set] = 0.0, s.set_changed[set] = 0u;
    }
    // The changed bins replace their share of the hemisphere's sum. When they were all its
    // closed bins, the rest is exactly 0 (no subtraction left to round).
    double removed[6] = {}, added[6] = {};
    int reopened[6] = {};
    for (std::uint32_t k = 0; k < changed_bins; ++k) {
      const std::uint16_t b = s.changed_bins[k];
      const int h = st.hemisphere_of[b];
      removed[h] += s.bin_open[b];
      reopened[h] += s.bin_log[b] < 0.0;
      // What the line's own passes leave. Where nothing else is in the bin this is 0 up to
      // rounding, and the bin is exactly open: below kNegligibleLog it counts as 0.
      const double left = s.bin_log[b] + s.bin_delta[b];
      if (left < -kNegligibleLog) added[h] += one_minus_exp(left > kLowestLog ? left : kLowestLog);
    }
    for (int h = 0; h < 6; ++h) {
      const double rest = reopened[h] == hemisphere_closed[h] ? 0.0 : hemisphere_sum[h] - removed[h];
      const int bins = st.bin_base[h + 1] - st.bin_base[h];
      out[i][h] = bins ? float((rest + added[h]) / double(bins)) : 0.f;
    }
    for (std::uint32_t k = 0; k < changed_bins; ++k) s.bin_delta[s.changed_bins[k]] = 0.0, s.bin_changed[s.changed_bins[k]] = 0u;
  }
}

}  // namespace fc
