#include "gpu/implicit/interval_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace fc {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The six tetrahedra of a cell around its diagonal from corner 0 to corner 7 (corner bits: x,
// y, z); every cell split the same way, so faces shared by two cells are split alike.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};

// Calls visit(samples[4]) for every tetrahedron of the grid.
template <class Visit>
void for_each_tetrahedron(const ImplicitVolume& vol, Visit&& visit) {
  const glm::ivec3 d = vol.dims;
  const std::size_t nx = std::size_t(d.x), nxy = nx * std::size_t(d.y);
  for (int k = 0; k + 1 < d.z; ++k)
    for (int j = 0; j + 1 < d.y; ++j)
      for (int i = 0; i + 1 < d.x; ++i) {
        std::size_t corner[8];
        for (int b = 0; b < 8; ++b) corner[b] = std::size_t(i + (b & 1)) + nx * std::size_t(j + (b >> 1 & 1)) + nxy * std::size_t(k + (b >> 2 & 1));
        for (const auto& t : kTets) {
          const std::size_t s[4] = {corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          visit(s);
        }
      }
}

glm::vec3 any_perpendicular(glm::vec3 n) {
  const glm::vec3 a = glm::abs(n);
  const glm::vec3 e = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 c = glm::cross(n, e);
  const float l = glm::length(c);
  return l > 0.f ? c / l : glm::vec3(1, 0, 0);
}

struct Tet {
  glm::vec3 p[4];
  float f[4];
};

// The part of `t` where f >= c, as tetrahedra (f linear in t: the cut is a plane).
void clip_above(const Tet& t, float c, std::vector<Tet>& out) {
  int in[4], ni = 0, outv[4], no = 0;
  for (int k = 0; k < 4; ++k) (t.f[k] >= c ? in[ni++] : outv[no++]) = k;
  if (ni == 0) return;
  if (ni == 4) return out.push_back(t);
  auto cut = [&](int a, int b, glm::vec3& p, float& f) {  // a inside, b outside
    const float s = (t.f[a] - c) / (t.f[a] - t.f[b]);
    p = t.p[a] + s * (t.p[b] - t.p[a]);
    f = c;
  };
  auto tet = [&](glm::vec3 a, float fa, glm::vec3 b, float fb, glm::vec3 cc, float fc, glm::vec3 d, float fd) {
    out.push_back(Tet{{a, b, cc, d}, {fa, fb, fc, fd}});
  };
  // A prism between triangles (a0, a1, a2) and (b0, b1, b2), a_i joined to b_i, as three tetrahedra.
  auto prism = [&](const glm::vec3* a, const float* fa, const glm::vec3* b, const float* fb) {
    tet(a[0], fa[0], a[1], fa[1], a[2], fa[2], b[0], fb[0]);
    tet(a[1], fa[1], a[2], fa[2], b[0], fb[0], b[1], fb[1]);
    tet(a[2], fa[2], b[0], fb[0], b[1], fb[1], b[2], fb[2]);
  };
  if (ni == 1) {
    const int a = in[0];
    glm::vec3 q[3];
    float fq[3];
    for (int k = 0; k < 3; ++k) cut(a, outv[k], q[k], fq[k]);
    return tet(t.p[a], t.f[a], q[0], fq[0], q[1], fq[1], q[2], fq[2]);
  }
  if (ni == 3) {  // the tetrahedron less the corner outside: a prism
    const int o = outv[0];
    glm::vec3 a[3], b[3];
    float fa[3], fb[3];
    for (int k = 0; k < 3; ++k) a[k] = t.p[in[k]], fa[k] = t.f[in[k]], cut(in[k], o, b[k], fb[k]);
    return prism(a, fa, b, fb);
  }
  // Two in (p, q), two out (r, s): the wedge between triangles (p, pr, ps) and (q, qr, qs).
  const int pi = in[0], qi = in[1], r = outv[0], s = outv[1];
  glm::vec3 a[3] = {t.p[pi]}, b[3] = {t.p[qi]};
  float fa[3] = {t.f[pi]}, fb[3] = {t.f[qi]};
  cut(pi, r, a[1], fa[1]);
  cut(pi, s, a[2], fa[2]);
  cut(qi, r, b[1], fb[1]);
  cut(qi, s, b[2], fb[2]);
  prism(a, fa, b, fb);
}

}  // namespace

float contour_coordinate(const ImplicitScalar& phi, float u, float v) {
  if (phi.kind == PhiKind::Disc) {
    const float a = std::atan2(v - phi.centre.y, u - phi.centre.x) / 6.28318530717958647692f;
    return a < 0.f ? a + 1.f : a;
  }
  if (phi.kind == PhiKind::Stripes) return phi.along_v ? u : v;
  if (phi.kind == PhiKind::U) return v;
  if (phi.kind == PhiKind::V) return u;
  return 0.f;
}

std::vector<float> implicit_scalar(const ImplicitVolume& vol, const ImplicitScalar& phi, const InflowTexture* texture) {
  std::vector<float> out(vol.samples(), kNaN);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (vol.flag[i] != std::uint8_t(ImplicitFlag::Terminated)) continue;
    if (phi.kind == PhiKind::Time) {  // time surfaces span every surface
      out[i] = vol.time[i];
      continue;
    }
    if (vol.surface[i] != phi.surface) continue;
    const float u = from_unorm16(vol.u[i]), v = from_unorm16(vol.v[i]);
    switch (phi.kind) {
      case PhiKind::U: out[i] = u; break;
      case PhiKind::V: out[i] = v; break;
      case PhiKind::Time: break;
      case PhiKind::Disc: out[i] = phi.radius - glm::length(glm::vec2(u, v) - phi.centre); break;
      case PhiKind::Stripes: out[i] = 0.5f + 0.5f * std::cos(6.28318530717958647692f * float(phi.stripes) * (phi.along_v ? v : u)); break;
      case PhiKind::Texture:
        if (texture) {
          const glm::vec4 c = sample(*texture, {u, v});
          out[i] = (c.r + c.g + c.b) / 3.f * c.a;
        }
        break;
    }
  }
  return out;
}

Mesh iso_surface(const ImplicitVolume& vol, const std::vector<float>& field, float value, const ImplicitScalar& phi, float time_scale) {
  Mesh m;
  std::vector<float> time, contour;
  std::unordered_map<std::uint64_t, std::uint32_t> on_edge;
  auto vertex = [&](std::size_t a, std::size_t b) {
    float s = (value - field[a]) / (field[b] - field[a]);
    // A sample exactly at the value is one vertex, whichever edge reaches it.
    if (!(s > 0.f)) b = a, s = 0.f;
    else if (!(s < 1.f)) a = b, s = 0.f;
    const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::uint64_t(std::max(a, b));
    if (const auto it = on_edge.find(key); it != on_edge.end()) return it->second;
    const std::uint32_t index = std::uint32_t(m.positions.size());
    m.positions.push_back(vol.position(a) + s * (vol.position(b) - vol.position(a)));
    m.normals.push_back(glm::vec3(0.f));
    time.push_back(vol.time[a] + s * (vol.time[b] - vol.time[a]));
    const float u = from_unorm16(vol.u[a]) + s * (from_unorm16(vol.u[b]) - from_unorm16(vol.u[a]));
    const float v = from_unorm16(vol.v[a]) + s * (from_unorm16(vol.v[b]) - from_unorm16(vol.v[a]));
    contour.push_back(contour_coordinate(phi, u, v));
    on_edge.emplace(key, index);
    return index;
  };
  for_each_tetrahedron(vol, [&](const std::size_t* s) {
    float f[4];
    int inside = 0;
    for (int k = 0; k < 4; ++k) {
      f[k] = field[s[k]];
      if (std::isnan(f[k])) return;
      inside += f[k] > value;
    }
    if (inside == 0 || inside == 4) return;
    glm::vec3 towards{0.f};  // the mean of the corners above the value: normals point there
    for (int k = 0; k < 4; ++k)
      if (f[k] > value) towards += vol.position(s[k]) / float(inside);
    auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (a == b || b == c || a == c) return;  // collapsed onto a sample at the value
      glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
      const glm::vec3 centre = (m.positions[a] + m.positions[b] + m.positions[c]) / 3.f;
      if (glm::dot(n, towards - centre) < 0.f) std::swap(b, c), n = -n;
      m.indices.insert(m.indices.end(), {a, b, c});
      for (std::uint32_t x : {a, b, c}) m.normals[x] += n;  // area-weighted
    };
    int up[4], down[4], nu = 0, nd = 0;
    for (int k = 0; k < 4; ++k) (f[k] > value ? up[nu++] : down[nd++]) = k;
    if (nu == 1 || nu == 3) {  // one corner apart: a triangle across its three edges
      const int lone = nu == 1 ? up[0] : down[0];
      const int* others = nu == 1 ? down : up;
      triangle(vertex(s[lone], s[others[0]]), vertex(s[lone], s[others[1]]), vertex(s[lone], s[others[2]]));
    } else {  // two and two: a quad
      const std::uint32_t a = vertex(s[up[0]], s[down[0]]), b = vertex(s[up[0]], s[down[1]]), c = vertex(s[up[1]], s[down[1]]), d = vertex(s[up[1]], s[down[0]]);
      triangle(a, b, c);
      triangle(a, c, d);
    }
  });
  const std::size_t n = m.positions.size();
  const bool stream_surface = phi.kind != PhiKind::Time;
  for (std::size_t i = 0; i < n; ++i) {
    const float l = glm::length(m.normals[i]);
    m.normals[i] = l > 0.f ? m.normals[i] / l : glm::vec3(0, 0, 1);
    m.ring_of_vertex.push_back(std::uint32_t(i));
    m.ring_line.push_back(0);
    m.ring_center.push_back(m.positions[i]);
    m.ring_normal.push_back(m.normals[i]);
    m.ring_binormal.push_back(any_perpendicular(m.normals[i]));
    m.ring_t.push_back(time_scale > 0.f ? std::clamp(time[i] / time_scale, 0.f, 1.f) : 0.f);
    m.ring_value.push_back(stream_surface ? contour[i] : m.ring_t.back());
    m.ring_color.push_back(m.ring_t.back());  // coloured by the advection time
    m.ring_radius.push_back(0.f);
    m.ring_opacity.push_back(1.f);
    m.ring_ao.push_back(1.f);
    m.ring_arc_length.push_back(contour[i]);
  }
  return m;
}

double Tetrahedra::volume() const {
  double v = 0.0;
  for (std::size_t i = 0; i + 3 < positions.size(); i += 4) {
    const glm::dvec3 a = positions[i], b = positions[i + 1], c = positions[i + 2], d = positions[i + 3];
    v += std::abs(glm::dot(b - a, glm::cross(c - a, d - a))) / 6.0;
  }
  return v;
}

Tetrahedra interval_tetrahedra(const ImplicitVolume& vol, const std::vector<float>& field, float lo, float hi) {
  Tetrahedra out;
  std::vector<Tet> above, between;
  for_each_tetrahedron(vol, [&](const std::size_t* s) {
    Tet t;
    for (int k = 0; k < 4; ++k) {
      t.p[k] = vol.position(s[k]);
      t.f[k] = field[s[k]];
      if (std::isnan(t.f[k])) return;
    }
    above.clear();
    clip_above(t, lo, above);
    for (Tet& a : above) {  // then f <= hi, as -f >= -hi
      for (float& x : a.f) x = -x;
      between.clear();
      clip_above(a, -hi, between);
      for (const Tet& b : between) out.positions.insert(out.positions.end(), {b.p[0], b.p[1], b.p[2], b.p[3]});
    }
  });
  return out;
}

ImplicitSurfaces implicit_surfaces(const ImplicitVolume& vol, const ImplicitParams& p, const InflowTexture* texture) {
  if (!p.interval) throw std::invalid_argument("implicit surfaces: no interval");
  const IntervalSpec& s = *p.interval;
  if (s.phi.kind == PhiKind::Texture && !texture)
    throw std::invalid_argument("implicit surfaces: surface " + std::to_string(s.phi.surface) + " has no inflow texture");
  const std::vector<float> phi = implicit_scalar(vol, s.phi, s.phi.kind == PhiKind::Texture ? texture : nullptr);
  float time_scale = 0.f;
  for (std::size_t i = 0; i < vol.samples(); ++i)
    if (vol.flag[i] == std::uint8_t(ImplicitFlag::Terminated)) time_scale = std::max(time_scale, vol.time[i]);
  ImplicitSurfaces out;
  std::vector<float> values;
  if (s.lo < s.hi) values = {s.lo, s.hi}, out.interval_volume = interval_tetrahedra(vol, phi, s.lo, s.hi).volume();
  values.insert(values.end(), s.iso.begin(), s.iso.end());
  for (float v : values) out.meshes.push_back(iso_surface(vol, phi, v, s.phi, time_scale));
  if (!s.times.empty()) {
    // Time surfaces of the flow Phi follows (from its surface, inside its interval when there
    // is one): across samples from other surfaces the time jumps, and a surface there would
    // follow the jump.
    ImplicitScalar time_phi = s.phi;
    time_phi.kind = PhiKind::Time;
    std::vector<float> t = implicit_scalar(vol, time_phi);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (std::isnan(phi[i]) || (s.lo < s.hi && !(phi[i] >= s.lo && phi[i] <= s.hi))) t[i] = kNaN;
    for (float v : s.times) out.meshes.push_back(iso_surface(vol, t, v, time_phi, time_scale));
  }
  return out;
}

Mesh merged_meshes(const std::vector<Mesh>& meshes) {
  Mesh all;
  for (const Mesh& m : meshes) {
    const std::uint32_t vertex0 = std::uint32_t(all.positions.size()), ring0 = std::uint32_t(all.ring_center.size());
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(all.positions, m.positions);
    append(all.normals, m.normals);
    for (std::uint32_t r : m.ring_of_vertex) all.ring_of_vertex.push_back(ring0 + r);
    for (std::uint32_t i : m.indices) all.indices.push_back(vertex0 + i);
    append(all.ring_line, m.ring_line);
    append(all.ring_center, m.ring_center);
    append(all.ring_normal, m.ring_normal);
    append(all.ring_binormal, m.ring_binormal);
    append(all.ring_t, m.ring_t);
    append(all.ring_value, m.ring_value);
    append(all.ring_color, m.ring_color);
    append(all.ring_radius, m.ring_radius);
    append(all.ring_opacity, m.ring_opacity);
    append(all.ring_ao, m.ring_ao);
    append(all.ring_arc_length, m.ring_arc_length);
  }
  return all;
}

}  // namespace fc
