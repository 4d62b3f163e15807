#include "gpu/ao/line_ao.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace fc {

float ao_weight(float d, float r) {
  if (!(d >= 0.f) || d > r) return 0.f;
  const float t = 1.f - d / r;
  return t * t * t * t * (4.f * d / r + 1.f);
}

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
  if (e - b == 1) once(g.voxel_of(lines.positions[b]));
  for (std::uint32_t i = b; i + 1 < e; ++i) bresenham(g.voxel_of(lines.positions[i]), g.voxel_of(lines.positions[i + 1]), once);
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

void set_line_ao_attributes(LineSet& lines, const LineAo& ao) {
  const char* names[6] = {"ao_px", "ao_nx", "ao_py", "ao_ny", "ao_pz", "ao_nz"};
  for (std::size_t h = 0; h < 6; ++h) {
    std::vector<float> values(ao.per_vertex.size());
    for (std::size_t v = 0; v < values.size(); ++v) values[v] = ao.per_vertex[v][h];
    lines.set_vertex_attribute(names[h], std::move(values));
  }
}

LineAo compute_line_ao(const LineSet& lines, const LineAoParams& p, const Backend& backend, const ProgressFn& progress) {
  const LineDensity g = rasterize_lines(lines, p.voxels, backend);
  std::array<std::vector<RayBin>, 6> stencils;
  for (int h = 0; h < 6; ++h) stencils[std::size_t(h)] = hemisphere_stencil(kAoDirections[std::size_t(h)], p.max_distance, p.subdivisions);
  // Only (voxel, line) pairs that hold a vertex, each once.
  std::unordered_map<std::uint64_t, std::uint32_t> slot;
  std::vector<std::pair<glm::ivec3, std::uint32_t>> occupied;
  std::vector<std::uint32_t> slot_of_vertex(lines.vertex_count());
  for (std::size_t l = 0; l < lines.line_count(); ++l)
    for (std::uint32_t v = lines.offsets[l]; v < lines.offsets[l + 1]; ++v) {
      const glm::ivec3 c = g.voxel_of(lines.positions[v]);
      const std::uint64_t voxel = (std::uint64_t(c.z) * std::uint64_t(g.size) + std::uint64_t(c.y)) * std::uint64_t(g.size) + std::uint64_t(c.x);
      auto [it, added] = slot.emplace(voxel * std::uint64_t(lines.line_count()) + l, std::uint32_t(occupied.size()));
      if (added) occupied.push_back({c, std::uint32_t(l)});
      slot_of_vertex[v] = it->second;
    }
  // Front-to-back blending of occlusion values a_k is o' = o + (1 - o) a_k, so a bin's
  // occlusion is 1 - prod(1 - a_k): the distance order fixes nothing but the order of a product.
  // So every neighbour within r is read once, and its log(1 - a) added to each (hemisphere,
  // bin) it belongs to: the six stencils merged into one sphere.
  const int reach = int(std::floor(p.max_distance)), side = 2 * reach + 1;
  std::vector<std::int32_t> sphere_of(std::size_t(side) * std::size_t(side) * std::size_t(side), -1);  // cube offset -> sphere entry
  std::vector<glm::ivec3> offsets;
  std::vector<float> weights;
  std::vector<std::vector<std::uint16_t>> slots_of;
  std::array<int, 7> bin_base{};
  for (std::size_t h = 0; h < 6; ++h) {
    bin_base[h + 1] = bin_base[h] + int(stencils[h].size());
    for (std::size_t b = 0; b < stencils[h].size(); ++b) {
      const RayBin& bin = stencils[h][b];
      for (std::size_t k = 0; k < bin.offsets.size(); ++k) {
        const glm::ivec3 o = bin.offsets[k] + reach;
        std::int32_t& e = sphere_of[(std::size_t(o.z) * std::size_t(side) + std::size_t(o.y)) * std::size_t(side) + std::size_t(o.x)];
        if (e < 0) {
          e = std::int32_t(offsets.size());
          offsets.push_back(bin.offsets[k]);
          weights.push_back(bin.weights[k]);
          slots_of.emplace_back();
        }
        slots_of[std::size_t(e)].push_back(std::uint16_t(bin_base[h] + int(b)));
      }
    }
  }
  std::vector<std::uint32_t> first(offsets.size() + 1, 0);
  std::vector<std::uint16_t> slots;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    first[k] = std::uint32_t(slots.size());
    slots.insert(slots.end(), slots_of[k].begin(), slots_of[k].end());
  }
  first[offsets.size()] = std::uint32_t(slots.size());
  const float inverse_max = g.max_count ? 1.f / float(g.max_count) : 0.f;
  auto count_at = [&](const glm::ivec3& q) -> std::uint32_t {
    if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= g.size || q.y >= g.size || q.z >= g.size) return 0;
    return g.counts[(std::size_t(q.z) * std::size_t(g.size) + std::size_t(q.y)) * std::size_t(g.size) + std::size_t(q.x)];
  };
  std::vector<std::array<float, 6>> per_voxel(occupied.size());
  parallel_for(backend, std::int64_t(occupied.size()), 8, [&](std::int64_t i) {
    const glm::ivec3 c = occupied[std::size_t(i)].first;
    thread_local std::vector<double> log_open;
    thread_local std::vector<std::uint32_t> own_passes;  // per sphere entry: passes of this line (step 5 leaves them out)
    thread_local std::vector<std::int32_t> touched;
    log_open.assign(std::size_t(bin_base[6]), 0.0);
    own_passes.resize(offsets.size(), 0u);
    touched.clear();
    walk_line(lines, g, occupied[std::size_t(i)].second, [&](const glm::ivec3& v) {
      const glm::ivec3 o = v - c + reach;
      if (o.x < 0 || o.y < 0 || o.z < 0 || o.x >= side || o.y >= side || o.z >= side) return;
      const std::int32_t e = sphere_of[(std::size_t(o.z) * std::size_t(side) + std::size_t(o.y)) * std::size_t(side) + std::size_t(o.x)];
      if (e < 0) return;
      if (own_passes[std::size_t(e)]++ == 0) touched.push_back(e);
    });
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const std::uint32_t all = count_at(c + offsets[k]), mine = own_passes[k];
      const std::uint32_t n = all - std::min(all, mine);
      if (!n) continue;
      const double t = std::log1p(-double(float(n) * inverse_max * weights[k]));
      for (std::uint32_t s = first[k]; s < first[k + 1]; ++s) log_open[slots[s]] += t;
    }
    for (std::int32_t e : touched) own_passes[std::size_t(e)] = 0;
    for (std::size_t h = 0; h < 6; ++h) {
      double sum = 0.0;
      for (int b = bin_base[h]; b < bin_base[h + 1]; ++b) sum += -std::expm1(log_open[std::size_t(b)]);  // 1 - prod(1 - a)
      const int bins = bin_base[h + 1] - bin_base[h];
      per_voxel[std::size_t(i)][h] = bins ? float(sum / double(bins)) : 0.f;
    }
  }, progress);
  // Step 6.
  LineAo out;
  out.voxels_computed = occupied.size();
  out.per_vertex.resize(lines.vertex_count());
  for (std::size_t v = 0; v < lines.vertex_count(); ++v) out.per_vertex[v] = per_voxel[slot_of_vertex[v]];
  return out;
}

}  // namespace fc
