#include "gpu/ao/line_ao.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <map>
#include <utility>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/type_precision.hpp>

#include "gpu/ao/line_ao_kernels.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/line_ao_cuda.h"
#endif

namespace fc {

glm::ivec3 LineDensity::voxel_of(const glm::vec3& p) const {
  const glm::ivec3 v(glm::floor((p - origin) / voxel));
  return glm::clamp(v, glm::ivec3(0), glm::ivec3(size - 1));
}

float LineDensity::at(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= size || y >= size || z >= size) return 0.f;
  return density[(std::size_t(z) * std::size_t(size) + std::size_t(y)) * std::size_t(size) + std::size_t(x)];
}

namespace {

// 3D Bresenham from a to b: every voxel the segment passes, a and b included, in order.
template <class Visit>
void bresenham(glm::ivec3 a, const glm::ivec3& b, Visit&& visit) {
  const glm::ivec3 d = glm::abs(b - a), s(b.x > a.x ? 1 : -1, b.y > a.y ? 1 : -1, b.z > a.z ? 1 : -1);
  const int axis = d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  int eu = 2 * d[u] - d[axis], ev = 2 * d[v] - d[axis];
  for (int i = 0; i <= d[axis]; ++i) {
    visit(a);
    if (eu > 0) a[u] += s[u], eu -= 2 * d[axis];
    if (ev > 0) a[v] += s[v], ev -= 2 * d[axis];
    eu += 2 * d[u];
    ev += 2 * d[v];
    a[axis] += s[axis];
  }
}

// A spherical triangle of directions (a, b, c), counter-clockwise seen from outside.
struct Cone {
  glm::dvec3 a, b, c;
  bool contains(const glm::dvec3& d) const {
    constexpr double eps = 1e-9;  // voxels exactly on a boundary go into both bins
    return glm::dot(d, glm::cross(a, b)) >= -eps && glm::dot(d, glm::cross(b, c)) >= -eps && glm::dot(d, glm::cross(c, a)) >= -eps;
  }
};

// Every voxel line l passes, once per pass (as step 1 counts it), handed to `count`.
template <class Count>
void walk_line(const LineSet& lines, const LineDensity& g, std::size_t l, Count&& count) {
  const std::uint32_t b = lines.offsets[l], e = lines.offsets[l + 1];
  glm::ivec3 last(-1);  // one count per line and voxel it passes, not per segment endpoint
  auto once = [&](const glm::ivec3& v) {
    if (v == last) return;
    last = v;
    count(v);
  };
  const auto& at = g.vertex_voxel;
  if (e - b == 1) once(glm::ivec3(at[b]));
  for (std::uint32_t i = b; i + 1 < e; ++i) bresenham(glm::ivec3(at[i]), glm::ivec3(at[i + 1]), once);
}

}  // namespace

LineDensity rasterize_lines(const LineSet& lines, int voxels, const Backend& backend) {
  if (voxels < 2 || voxels > 1024) throw std::invalid_argument("line AO: voxels must be in 2..1024");
  LineDensity g;
  g.size = voxels;
  glm::vec3 lo(0.f), hi(1.f);
  if (!lines.positions.empty()) {
    lo = hi = lines.positions[0];
    for (const glm::vec3& p : lines.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-12f});
  g.voxel = extent * 1.0001f / float(voxels);  // the lines fit the cube, the far faces inside
  g.origin = lo;
  const std::size_t n = std::size_t(voxels) * std::size_t(voxels) * std::size_t(voxels);
  std::vector<std::uint32_t> counts(n, 0);
  const std::size_t size = std::size_t(voxels);
  g.vertex_voxel.resize(lines.vertex_count());
  parallel_for(backend, std::int64_t(lines.line_count()), 16, [&](std::int64_t l) {
    for (std::uint32_t v = lines.offsets[std::size_t(l)]; v < lines.offsets[std::size_t(l) + 1]; ++v) g.vertex_voxel[v] = glm::i16vec3(g.voxel_of(lines.positions[v]));
  });
  parallel_for(backend, std::int64_t(lines.line_count()), 16, [&](std::int64_t l) {
    walk_line(lines, g, std::size_t(l), [&](const glm::ivec3& v) {
      std::atomic_ref<std::uint32_t>(counts[(std::size_t(v.z) * size + std::size_t(v.y)) * size + std::size_t(v.x)]).fetch_add(1, std::memory_order_relaxed);
    });
  });
  const std::uint32_t most = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
  g.density.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.density[i] = most ? float(counts[i]) / float(most) : 0.f;
  g.counts = std::move(counts);
  g.max_count = most;
  return g;
}

std::vector<RayBin> hemisphere_stencil(const glm::ivec3& axis, float r, int subdivisions) {
  if (subdivisions < 0 || subdivisions > 5) throw std::invalid_argument("line AO: subdivisions must be in 0..5");
  if (!(r >= 1.f) || r > 128.f) throw std::invalid_argument("line AO: max distance must be in 1..128 voxels");
  // Step 2: the pyramid over the hemisphere: four tetrahedra from the centre through the pole
  // and two neighbouring equator points, then 1 -> 4 splits at the edges' midpoints.
  const glm::dvec3 pole(axis);
  const int k = axis.x ? 0 : (axis.y ? 1 : 2);
  glm::dvec3 e1(0.0), e2(0.0);
  e1[(k + 1) % 3] = 1.0;
  e2[(k + 2) % 3] = 1.0;
  if (glm::dot(glm::cross(e1, e2), pole) < 0.0) std::swap(e1, e2);  // counter-clockwise about the pole
  const glm::dvec3 equator[4] = {e1, e2, -e1, -e2};
  std::vector<Cone> cones;
  for (int i = 0; i < 4; ++i) cones.push_back({pole, equator[i], equator[(i + 1) % 4]});
  for (int s = 0; s < subdivisions; ++s) {
    std::vector<Cone> next;
    for (const Cone& c : cones) {
      const glm::dvec3 ab = glm::normalize(c.a + c.b), bc = glm::normalize(c.b + c.c), ca = glm::normalize(c.c + c.a);
      next.push_back({c.a, ab, ca});
      next.push_back({ab, c.b, bc});
      next.push_back({ca, bc, c.c});
      next.push_back({ab, bc, ca});
    }
    cones = std::move(next);
  }
  // Step 3: every voxel offset within r in the hemisphere, into every bin whose cone holds it.
  std::vector<RayBin> bins(cones.size());
  const int reach = int(std::floor(r));
  for (int z = -reach; z <= reach; ++z)
    for (int y = -reach; y <= reach; ++y)
      for (int x = -reach; x <= reach; ++x) {
        const glm::ivec3 o(x, y, z);
        const double d = std::sqrt(double(x * x + y * y + z * z));
        if (d == 0.0 || d > r || glm::dot(glm::dvec3(o), pole) < 0.0) continue;
        const glm::dvec3 dir = glm::dvec3(o) / d;
        for (std::size_t b = 0; b < cones.size(); ++b)
          if (cones[b].contains(dir)) bins[b].offsets.push_back(o);
      }
  // Step 4: each bin's voxels by distance, nearest first.
  for (RayBin& bin : bins) {
    std::stable_sort(bin.offsets.begin(), bin.offsets.end(), [](const glm::ivec3& a, const glm::ivec3& b) {
      return a.x * a.x + a.y * a.y + a.z * a.z < b.x * b.x + b.y * b.y + b.z * b.z;
    });
    for (const glm::ivec3& o : bin.offsets) bin.weights.push_back(ao_weight(glm::length(glm::vec3(o)), r));
  }
  return bins;
}

std::optional<std::array<const Attribute*, 6>> find_line_ao_attributes(const LineSet& lines) {
  std::array<const Attribute*, 6> found{};
  for (std::size_t h = 0; h < 6; ++h)
    if (!(found[h] = lines.find_vertex_attribute(kLineAoAttributes[h]))) return std::nullopt;
  return found;
}

void set_line_ao_attributes(LineSet& lines, const LineAo& ao) {
  const auto& names = kLineAoAttributes;
  for (std::size_t h = 0; h < 6; ++h) {
    std::vector<float> values(ao.per_vertex.size());
    for (std::size_t v = 0; v < values.size(); ++v) values[v] = ao.per_vertex[v][h];
    lines.set_vertex_attribute(names[h], std::move(values));
  }
}

namespace {

// Runs of up to this many centre voxels along x share their neighbourhood's rows (8 was 6%
// faster than 4, 16 slower).
constexpr int kLongestRun = 8;
constexpr std::size_t kRunPad = kLongestRun - 1;

// The six hemispheres' ray bins merged into one ball of offsets within r. Front-to-back
// blending of occlusion values a_k is o' = o + (1 - o) a_k, so a bin's occlusion is
// 1 - prod(1 - a_k): the distance order fixes nothing but the order of a product. So every
// neighbour within r is read once and its log(1 - a) added to each (hemisphere, bin) it is in.
// Entries are stored row by row, x fastest, so a row of neighbours is a run of entries.
struct MergedStencil {
  int reach = 0;                        // floor(r)
  std::vector<int> row_reach;           // per (dz, dy) row: the largest |dx| within r, or -1
  std::vector<std::uint32_t> row_base;  // per row: the entry of dx = -row_reach
  std::vector<int> column_reach;        // per dz: the largest |dy| of a row with entries
  std::vector<std::uint16_t> squared;   // per entry: |offset|^2, which fixes its weight
  // Few entries differ in the set of bins they belong to (291 sets for 33,401 entries at
  // r = 20, 2 subdivisions), so neighbours are summed per set, then the sets into bins.
  std::vector<std::uint16_t> bin_set;   // per entry
  // Step 5's loop reads the entries as one word each, bin_set | squared << 16, with kRunPad
  // entries of an unused set (set_count) before and after each row: a run of centres then
  // reads past a row's ends without bounds.
  std::vector<std::uint32_t> packed;
  std::vector<std::uint32_t> packed_base;  // per row: where dx = -row_reach is in `packed`
  std::vector<std::uint32_t> set_first; // per set: where its bins start in `set_bins`
  std::vector<std::uint16_t> set_bins;
  std::vector<std::uint32_t> bin_first;  // per bin: where its sets start in `bin_sets` (ascending)
  std::vector<std::uint16_t> bin_sets;
  std::array<int, 7> bin_base{};        // hemisphere h owns bins bin_base[h] .. bin_base[h + 1]
  std::vector<std::uint8_t> hemisphere_of;  // per bin

  std::size_t row(int dz, int dy) const { return std::size_t(dz + reach) * std::size_t(2 * reach + 1) + std::size_t(dy + reach); }
  // Per entry: its offset from the centre (the order the entries are stored in).
  std::vector<glm::i16vec3> entry_offsets() const {
    std::vector<glm::i16vec3> out;
    out.reserve(squared.size());
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -row_reach[row(dz, dy)]; dx <= row_reach[row(dz, dy)]; ++dx) out.push_back(glm::i16vec3(dx, dy, dz));
    return out;
  }
  AoStencilView view() const {
    AoStencilView v{reach,           row_reach.data(), row_base.data(), squared.data(),  bin_set.data(),       set_first.data(),
                    set_bins.data(), bin_first.data(), bin_sets.data(), hemisphere_of.data(), {},         std::uint32_t(set_first.size() - 1),
                    std::uint32_t(bin_base[6]), std::uint32_t(squared.size())};
    for (int h = 0; h < 7; ++h) v.bin_base[h] = bin_base[std::size_t(h)];
    return v;
  }
};

MergedStencil merge_hemispheres(float max_distance, int subdivisions) {
  MergedStencil m;
  m.reach = int(std::floor(max_distance));
  const int side = 2 * m.reach + 1;
  auto cube = [&](const glm::ivec3& o) { return (std::size_t(o.z + m.reach) * std::size_t(side) + std::size_t(o.y + m.reach)) * std::size_t(side) + std::size_t(o.x + m.reach); };
  std::vector<std::vector<std::uint16_t>> bins_of(std::size_t(side) * std::size_t(side) * std::size_t(side));
  for (std::size_t h = 0; h < 6; ++h) {
    const std::vector<RayBin> stencil = hemisphere_stencil(kAoDirections[h], max_distance, subdivisions);
    m.bin_base[h + 1] = m.bin_base[h] + int(stencil.size());
    m.hemisphere_of.resize(std::size_t(m.bin_base[h + 1]), std::uint8_t(h));
    for (std::size_t b = 0; b < stencil.size(); ++b)
      for (const glm::ivec3& o : stencil[b].offsets) bins_of[cube(o)].push_back(std::uint16_t(m.bin_base[h] + int(b)));
  }
  // Every offset within r lies in at least three hemispheres, so each row is one run; the
  // centre is an entry in no bin.
  std::map<std::vector<std::uint16_t>, std::uint16_t> sets;
  m.row_reach.assign(std::size_t(side) * std::size_t(side), -1);
  m.row_base.assign(m.row_reach.size(), 0u);
  m.column_reach.assign(std::size_t(side), -1);
  for (int dz = -m.reach; dz <= m.reach; ++dz)
    for (int dy = -m.reach; dy <= m.reach; ++dy) {
      int rx = -1;
      for (int dx = 0; dx <= m.reach; ++dx)
        if (!bins_of[cube({dx, dy, dz})].empty() || (dx == 0 && dy == 0 && dz == 0)) rx = dx;
      const std::size_t r = m.row(dz, dy);
      m.row_reach[r] = rx;
      if (rx >= 0 && dy >= 0) m.column_reach[std::size_t(dz + m.reach)] = dy;
      m.row_base[r] = std::uint32_t(m.squared.size());
      for (int dx = -rx; dx <= rx; ++dx) {
        const std::vector<std::uint16_t>& in = bins_of[cube({dx, dy, dz})];
        m.squared.push_back(std::uint16_t(dx * dx + dy * dy + dz * dz));
        auto [it, added] = sets.emplace(in, std::uint16_t(sets.size()));
        if (added) {
          m.set_first.push_back(std::uint32_t(m.set_bins.size()));
          m.set_bins.insert(m.set_bins.end(), in.begin(), in.end());
        }
        m.bin_set.push_back(it->second);
      }
    }
  if (sets.size() > 65534) throw std::invalid_argument("line AO: too many distinct ray-bin sets");
  m.set_first.push_back(std::uint32_t(m.set_bins.size()));
  const std::uint32_t unused_set = std::uint32_t(sets.size());
  m.packed_base.assign(m.row_reach.size(), 0u);
  for (std::size_t r = 0; r < m.row_reach.size(); ++r) {
    if (m.row_reach[r] < 0) continue;
    m.packed.insert(m.packed.end(), kRunPad, unused_set);
    m.packed_base[r] = std::uint32_t(m.packed.size());
    for (int k = 0; k <= 2 * m.row_reach[r]; ++k) {
      const std::size_t e = m.row_base[r] + std::size_t(k);
      m.packed.push_back(std::uint32_t(m.bin_set[e]) | std::uint32_t(m.squared[e]) << 16);
    }
    m.packed.insert(m.packed.end(), kRunPad, unused_set);
  }
  std::vector<std::vector<std::uint16_t>> sets_of(std::size_t(m.bin_base[6]));
  for (std::size_t set = 0; set + 1 < m.set_first.size(); ++set)
    for (std::uint32_t k = m.set_first[set]; k < m.set_first[set + 1]; ++k) sets_of[m.set_bins[k]].push_back(std::uint16_t(set));
  for (const std::vector<std::uint16_t>& of : sets_of) {
    m.bin_first.push_back(std::uint32_t(m.bin_sets.size()));
    m.bin_sets.insert(m.bin_sets.end(), of.begin(), of.end());
  }
  m.bin_first.push_back(std::uint32_t(m.bin_sets.size()));
  return m;
}

// log(1 - a) of a neighbour holding n lines at squared distance q: a = n / max_count * w(d, r).
// n and q are small integers, so the logarithms are tabled when the table is small.
// The approximation on a k times coarser grid reads a coarse voxel as the k^3 fine ones it
// covers (a bin blends every voxel in its cone, `layers`), each with the mean fine density: a
// line crossing it passes about k of them, so n / k^2 lines per fine voxel, over the fine
// grid's max count (`scale`).
struct OpenLog {
  OpenLogView log;
  std::uint32_t max_count = 0;
  std::vector<double> table;  // [n * squares + q]: a neighbour's logs by distance are adjacent
  OpenLog(std::uint32_t most, float max_distance, float scale, double layers_per_voxel) : max_count(most) {
    log.inverse_max = scale;
    log.r = max_distance;
    log.layers = layers_per_voxel;
    log.squares = std::size_t(std::floor(max_distance * max_distance)) + 1;  // every offset within r
    if (log.squares * (std::size_t(most) + 1) > (std::size_t(1) << 22)) return;
    table.resize(log.squares * (std::size_t(most) + 1));
    for (std::uint32_t n = 0; n <= most; ++n)
      for (std::size_t q = 0; q < log.squares; ++q) table[column(n) + q] = log.direct(n, std::uint32_t(q));
    log.table = table.data();
  }
  OpenLog(const OpenLog&) = delete;  // `log` points into `table`
  std::size_t column(std::uint32_t n) const { return std::size_t(n) * log.squares; }
  double operator()(std::uint32_t n, std::uint16_t q) const { return log(n, q); }
};

// What step 5 reads around a voxel: the stencil and the grid's occupied voxels, row by row.
struct Neighbourhood {
  const MergedStencil* stencil;
  const std::uint64_t* occupancy;  // per (z, y) row: `words` 64-bit masks of occupied x, the last one 0
  std::size_t words;
  int size;
};

// Step 5's sums for a run of N centre voxels c, c + (1, 0, 0), ...: per centre j, set_log[j][s]
// += value(row, x)(squared distance) over the occupied neighbours within r whose entry is in
// bin set s.
// The neighbourhood is read row by row, each row's occupied voxels once for the whole run
// (centre j sees x at entry e - j). N is a constant and the rows are padded, so the loop over
// the run is unrolled and has no branch: mispredicted bounds had cost more than the padding's
// extra adds.
template <int N, class Value>
void sum_neighbourhoods(const Neighbourhood& nb, const glm::ivec3& c, double* const* set_log, const Value& value) {
  const MergedStencil& st = *nb.stencil;
  const int reach = st.reach;
  std::array<double*, N> acc;
  for (int j = 0; j < N; ++j) acc[std::size_t(j)] = set_log[j];
  const std::uint32_t* packed = st.packed.data();
  const bool one_window = 2 * reach + N <= 64;  // every row's span fits one word's width
  for (int dz = std::max(-reach, -c.z); dz <= std::min(reach, nb.size - 1 - c.z); ++dz) {
    const int z = c.z + dz, ry = st.column_reach[std::size_t(dz + reach)];
    for (int dy = std::max(-ry, -c.y); dy <= std::min(ry, nb.size - 1 - c.y); ++dy) {
      const int y = c.y + dy;
      const std::size_t srow = st.row(dz, dy);
      const int rx = st.row_reach[srow];
      const std::uint32_t base = st.packed_base[srow] + std::uint32_t(rx - c.x);  // + neighbour x: its entry from c
      const std::size_t row = std::size_t(z) * std::size_t(nb.size) + std::size_t(y);
      const int lo = std::max(0, c.x - rx), hi = std::min(nb.size - 1, c.x + N - 1 + rx);
      const std::uint64_t* words = nb.occupancy + row * nb.words;
      auto visit = [&](std::uint64_t bits, int x0) {
        for (; bits; bits &= bits - 1) {
          const int x = x0 + std::countr_zero(bits);
          const std::uint32_t e = base + std::uint32_t(x);
          const auto log_at = value(row, x);  // log(1 - a) of this neighbour by squared distance
          for (int j = 0; j < N; ++j) {  // out of centre j's reach, entry e - j is padding
            const std::uint32_t entry = packed[e - std::uint32_t(j)];
            acc[std::size_t(j)][entry & 0xffffu] += log_at(entry >> 16);
          }
        }
      };
      if (one_window) {  // the row's span, read as one 64-bit window from bit lo
        const int w = lo / 64, shift = lo % 64, span = hi - lo + 1;
        const std::uint64_t bits = (words[w] >> shift) | ((words[w + 1] << 1) << (63 - shift));
        visit(span == 64 ? bits : bits & ((std::uint64_t(1) << span) - 1), lo);
      } else {
        for (int w = lo / 64; w <= hi / 64; ++w) {
          std::uint64_t bits = words[w];
          if (w == lo / 64) bits &= ~std::uint64_t(0) << (lo % 64);
          if (w == hi / 64) bits &= ~std::uint64_t(0) >> (63 - hi % 64);
          visit(bits, w * 64);
        }
      }
    }
  }
}

// Calls f.template operator()<N>() with N = run, for runs of 1 to kLongestRun.
template <class F>
void dispatch_run(int run, F&& f) {
  [&]<int... N>(std::integer_sequence<int, N...>) { ((run == N + 1 ? (f.template operator()<N + 1>(), 0) : 0), ...); }(std::make_integer_sequence<int, kLongestRun>{});
}

// A CPU thread's working arrays for occlusion_of_voxel, sized for the stencil (grown, never
// cleared: occlusion_of_voxel leaves the ones it needs zero as they were).
struct VoxelScratch {
  std::vector<double> bin_log, bin_open, set_delta, bin_delta;
  std::vector<std::uint32_t> own_passes, touched_entry, touched_all;
  std::vector<std::uint16_t> changed_sets, changed_bins;
  std::vector<std::uint8_t> set_changed, bin_changed;
  AoScratch for_stencil(const AoStencilView& st) {
    const std::size_t sets = st.set_count, bins = st.bin_count, entries = st.entry_count;
    for (auto* v : {&bin_log, &bin_open, &bin_delta}) v->resize(std::max(v->size(), bins), 0.0);
    set_delta.resize(std::max(set_delta.size(), sets), 0.0);
    for (auto* v : {&own_passes, &touched_entry, &touched_all}) v->resize(std::max(v->size(), entries), 0u);
    changed_sets.resize(std::max(changed_sets.size(), sets));
    changed_bins.resize(std::max(changed_bins.size(), bins));
    set_changed.resize(std::max(set_changed.size(), sets), 0u);
    bin_changed.resize(std::max(bin_changed.size(), bins), 0u);
    return {bin_log.data(),     bin_open.data(),     set_delta.data(),    bin_delta.data(),   own_passes.data(), touched_entry.data(),
            touched_all.data(), changed_sets.data(), changed_bins.data(), set_changed.data(), bin_changed.data()};
  }
};

void occlude_on_cpu(const LineDensity& g, const MergedStencil& stencil, const AoStencilView& stencil_view, const AoLinesView& lines_view,
                    const OpenLog& open_log, const std::vector<std::pair<glm::ivec3, std::uint32_t>>& occupied,
                    const std::vector<std::uint32_t>& group_first, std::vector<std::array<float, 6>>& per_voxel, const Backend& backend,
                    const ProgressFn& progress);

// Step 5 as a GPU block runs it (gpu/cuda/line_ao_cuda.cu), one voxel per task: every stencil
// entry's neighbour into the voxel's sets (entry_log), then occlusion_of_voxel.
void occlude_by_entries(const MergedStencil& stencil, const AoStencilView& st, const AoLinesView& lines, const OpenLogView& log,
                        const std::vector<std::uint32_t>& group_first, std::vector<std::array<float, 6>>& per_voxel, const Backend& backend,
                        const ProgressFn& progress) {
  const std::vector<glm::i16vec3> offsets = stencil.entry_offsets();
  parallel_for(
      backend, std::int64_t(group_first.size() - 1), 4,
      [&](std::int64_t k) {
        thread_local VoxelScratch scratch;
        thread_local std::vector<double> set_log;
        set_log.assign(st.set_count, 0.0);
        const std::uint32_t g0 = group_first[std::size_t(k)], g1 = group_first[std::size_t(k) + 1];
        const glm::ivec3 c(lines.voxel_of_pair[g0]);
        for (std::uint32_t e = 0; e < st.entry_count; ++e) {
          double value;
          if (entry_log(st, offsets.data(), log, lines, c, e, value)) set_log[st.bin_set[e]] += value;
        }
        occlusion_of_voxel(st, log, lines, c, g0, g1, set_log.data(), scratch.for_stencil(st), per_voxel.data());
      },
      progress);
}

// Steps 2-6 on the density g.
LineAo occlude(const LineSet& lines, const LineDensity& g, const LineAoParams& p, const OpenLog& open_log, const Backend& backend,
               const ProgressFn& progress, LineAoForm form) {
  MergedStencil stencil = merge_hemispheres(p.max_distance, p.subdivisions);
  const std::size_t size = std::size_t(g.size);
  auto voxel_index = [&](const glm::ivec3& c) { return (std::size_t(c.z) * size + std::size_t(c.y)) * size + std::size_t(c.x); };
  // Each line's voxels in order, as step 1 counts them: the line's own passes near a voxel.
  std::vector<std::uint32_t> path_first(lines.line_count() + 1, 0);
  std::vector<glm::i16vec3> path;
  for (std::size_t l = 0; l < lines.line_count(); ++l) {
    path_first[l] = std::uint32_t(path.size());
    walk_line(lines, g, l, [&](const glm::ivec3& v) { path.push_back(glm::i16vec3(v)); });
  }
  path_first[lines.line_count()] = std::uint32_t(path.size());
  // Only (voxel, line) pairs that hold a vertex, each once, ordered by voxel and then line: the
  // vertices sorted by voxel (counting sort, stable, so each voxel's vertices stay in line order).
  std::vector<std::uint32_t> voxel_first(g.counts.size() + 1, 0), by_voxel(lines.vertex_count());
  for (const glm::i16vec3& c : g.vertex_voxel) ++voxel_first[voxel_index(glm::ivec3(c)) + 1];
  for (std::size_t i = 1; i < voxel_first.size(); ++i) voxel_first[i] += voxel_first[i - 1];
  {
    std::vector<std::uint32_t> next(voxel_first.begin(), voxel_first.end() - 1);
    for (std::uint32_t v = 0; v < lines.vertex_count(); ++v) by_voxel[next[voxel_index(glm::ivec3(g.vertex_voxel[v]))]++] = v;
  }
  const std::vector<std::uint32_t> line_of_vertex = lines.line_of_vertex();
  std::vector<std::pair<glm::ivec3, std::uint32_t>> occupied;
  std::vector<std::uint32_t> slot_of_vertex(lines.vertex_count());
  std::vector<std::uint32_t> group_first;  // occupied[group_first[k]] starts the k-th voxel's lines
  for (std::size_t k = 0; k < by_voxel.size(); ++k) {
    const std::uint32_t v = by_voxel[k], l = line_of_vertex[v];
    const bool new_voxel = k == 0 || g.vertex_voxel[by_voxel[k - 1]] != g.vertex_voxel[v];
    if (new_voxel) group_first.push_back(std::uint32_t(occupied.size()));
    if (new_voxel || line_of_vertex[by_voxel[k - 1]] != l) occupied.push_back({glm::ivec3(g.vertex_voxel[v]), l});
    slot_of_vertex[v] = std::uint32_t(occupied.size() - 1);
  }
  group_first.push_back(std::uint32_t(occupied.size()));
  std::vector<std::array<float, 6>> per_voxel(occupied.size());
  const AoStencilView stencil_view = stencil.view();
  std::vector<std::uint32_t> line_of_pair(occupied.size());
  std::vector<glm::i16vec3> voxel_of_pair(occupied.size());
  for (std::size_t i = 0; i < occupied.size(); ++i) line_of_pair[i] = occupied[i].second, voxel_of_pair[i] = glm::i16vec3(occupied[i].first);
  const AoLinesView lines_view{voxel_of_pair.data(), line_of_pair.data(), path_first.data(), path.data(), g.counts.data(), g.size};
  auto on_cpu = [&] {
    if (form == LineAoForm::Rows) return occlude_on_cpu(g, stencil, stencil_view, lines_view, open_log, occupied, group_first, per_voxel, backend, progress);
    occlude_by_entries(stencil, stencil_view, lines_view, open_log.log, group_first, per_voxel, backend, progress);
  };
#if FLOWCAVE_HAS_CUDA
  run_stage(
      backend, "line AO",
      [&](CudaContext& cuda) {
        if (progress) progress(0, std::int64_t(group_first.size() - 1));
        const std::vector<glm::i16vec3> offsets = stencil.entry_offsets();
        occlude_cuda(cuda, stencil_view, offsets.data(), open_log.log, open_log.table.size(), lines_view, occupied.size(), lines.line_count(),
                     group_first.data(), group_first.size() - 1, per_voxel.data());
        if (progress) progress(std::int64_t(group_first.size() - 1), std::int64_t(group_first.size() - 1));
      },
      on_cpu);
#else
  on_cpu();
#endif
  // Step 6.
  LineAo out;
  out.voxels_computed = occupied.size();
  out.per_vertex.resize(lines.vertex_count());
  for (std::size_t v = 0; v < lines.vertex_count(); ++v) out.per_vertex[v] = per_voxel[slot_of_vertex[v]];
  return out;
}

// Step 5 on the CPU pool: per run of centre voxels along x, the neighbours summed per set along
// the occupied row bits (sum_neighbourhoods), then occlusion_of_voxel for each centre.
void occlude_on_cpu(const LineDensity& g, const MergedStencil& stencil, const AoStencilView& stencil_view, const AoLinesView& lines_view,
                    const OpenLog& open_log, const std::vector<std::pair<glm::ivec3, std::uint32_t>>& occupied,
                    const std::vector<std::uint32_t>& group_first, std::vector<std::array<float, 6>>& per_voxel, const Backend& backend,
                    const ProgressFn& progress) {
  const std::size_t size = std::size_t(g.size);
  // The density is sparse (most voxels hold no line), so each x row has a bit mask of its
  // occupied voxels and a neighbourhood is read row by row, skipping the empty space.
  const std::size_t words = (size + 63) / 64 + 1;  // + a word of 0, so a 64-bit window can start anywhere
  std::vector<std::uint64_t> occupancy(size * size * words, 0);
  for (std::size_t i = 0; i < g.counts.size(); ++i)
    if (g.counts[i]) occupancy[(i / size) * words + (i % size) / 64] |= std::uint64_t(1) << ((i % size) % 64);
  // Step 5, per voxel: the bins' sums with all lines counted, once; then each line with
  // vertices there takes its own passes back out of the few bins they fall in.
  const std::size_t set_count = stencil.set_first.size() - 1;
  const double* table = open_log.table.empty() ? nullptr : open_log.table.data();
  std::vector<std::uint8_t> byte_counts;
  if (table && open_log.max_count <= 255) byte_counts.assign(g.counts.begin(), g.counts.end());
  const std::uint8_t* small_counts = byte_counts.empty() ? nullptr : byte_counts.data();
  // Centre voxels next to each other along x share their neighbourhood's rows: a run of up to
  // kLongestRun of them reads each row's occupied voxels once for all.
  std::vector<std::pair<std::uint32_t, int>> items;  // (first group, how many at x, x + 1, ...)
  for (std::uint32_t k = 0; k + 1 < group_first.size();) {
    const glm::ivec3 c = occupied[group_first[k]].first;
    int n = 1;
    while (n < kLongestRun && k + std::uint32_t(n) + 1 < group_first.size() && occupied[group_first[k + std::uint32_t(n)]].first == c + glm::ivec3(n, 0, 0)) ++n;
    items.push_back({k, n});
    k += std::uint32_t(n);
  }
  const Neighbourhood neighbourhood{&stencil, occupancy.data(), words, g.size};
  parallel_for(backend, std::int64_t(items.size()), 4, [&](std::int64_t item) {
    const std::uint32_t first = items[std::size_t(item)].first;
    const int run = items[std::size_t(item)].second;
    const glm::ivec3 c = occupied[group_first[first]].first;
    // Per centre of the run, per bin-set: the sum of log(1 - a); then the shared end of step 5.
    thread_local std::array<std::vector<double>, kLongestRun> run_log;
    thread_local VoxelScratch scratch;
    for (int j = 0; j < run; ++j) run_log[std::size_t(j)].assign(set_count + 1, 0.0);  // + the padding's set
    std::array<double*, kLongestRun> set_logs{};
    for (int j = 0; j < run; ++j) set_logs[std::size_t(j)] = run_log[std::size_t(j)].data();
    if (small_counts) {  // the common case: tabled logarithms, byte counts (a quarter of the cache)
      auto value = [&](std::size_t row, int x) {
        const double* column = table + open_log.column(small_counts[row * size + std::size_t(x)]);
        return [column](std::uint32_t q) { return column[q]; };
      };
      dispatch_run(run, [&]<int N>() { sum_neighbourhoods<N>(neighbourhood, c, set_logs.data(), value); });
    } else {
      auto value = [&](std::size_t row, int x) {
        const std::uint32_t n = g.counts[row * size + std::size_t(x)];
        return [&open_log, n](std::uint32_t q) { return open_log(n, std::uint16_t(q)); };
      };
      dispatch_run(run, [&]<int N>() { sum_neighbourhoods<N>(neighbourhood, c, set_logs.data(), value); });
    }
    const AoScratch voxel_scratch = scratch.for_stencil(stencil_view);
    for (int j = 0; j < run; ++j) {
      const std::uint32_t group = first + std::uint32_t(j);
      occlusion_of_voxel(stencil_view, open_log.log, lines_view, c + glm::ivec3(j, 0, 0), group_first[group], group_first[group + 1],
                         run_log[std::size_t(j)].data(), voxel_scratch, per_voxel.data());
    }
  }, progress);
}

}  // namespace

LineAo compute_line_ao(const LineSet& lines, const LineAoParams& p, const Backend& backend, const ProgressFn& progress, LineAoForm form) {
  if (p.coarsen < 1 || p.coarsen > 16) throw std::invalid_argument("line AO: coarsen must be in 1..16");
  if (p.coarsen == 1) {
    const LineDensity g = rasterize_lines(lines, p.voxels, backend);
    return occlude(lines, g, p, OpenLog(g.max_count, p.max_distance, g.max_count ? 1.f / float(g.max_count) : 0.f, 1.0), backend, progress, form);
  }
  const std::uint32_t fine_max = rasterize_lines(lines, p.voxels, backend).max_count;
  LineAoParams coarse = p;
  coarse.voxels = std::max(2, p.voxels / p.coarsen);
  const float k = float(p.voxels) / float(coarse.voxels);
  coarse.max_distance = std::max(1.f, p.max_distance / k);
  const LineDensity g = rasterize_lines(lines, coarse.voxels, backend);
  const float scale = fine_max ? 1.f / (k * k * float(fine_max)) : 0.f;
  return occlude(lines, g, coarse, OpenLog(g.max_count, coarse.max_distance, scale, double(k) * double(k) * double(k)), backend, progress, form);
}

}  // namespace fc
