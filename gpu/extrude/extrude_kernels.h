#pragma once
// Per-line-vertex functions of the extrusion: which rings and caps a vertex owns (count), and
// writing them (emit, count_line_vertex and emit_line_vertex at the end: the bodies both
// backends run). Plain pointers only; a morph is a pair of stops and a fraction.
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

inline constexpr int kMaxExtrudeGlyphVertices = 1024;

// The glyph transfer function flattened: stop s's vertex j is points[s * m + j]. Ring layouts
// (slot of each vertex, see ring_slots) are precomputed for every stop and every morphing pair
// of stops, and so are each stop's vertex normals: a ring of an exact stop is then only a
// change of basis.
struct GlyphTfView {
  const glm::vec2* points = nullptr;
  const unsigned char* flat = nullptr;  // 1 = flat
  const float* values = nullptr;        // stop values, increasing
  int stops = 0, m = 0;
  bool threshold = false;
  // Layouts: index L = stop (u = 0) or stops + pair (u > 0); slots start[L * m + j], end[...].
  const int* slot_start = nullptr;
  const int* slot_end = nullptr;
  const int* layout_size = nullptr;       // ring size of layout L
  const glm::vec2* stop_normals = nullptr;  // stop s, slot k: stop_normals[s * 2m + k]
};

struct Shape {  // stop `lower`, morphed toward lower + 1 by u (u = 0: exactly that stop)
  int lower = 0;
  float u = 0.f;
  bool operator==(const Shape&) const = default;
};

FC_HOST_DEVICE inline Shape shape_at(const GlyphTfView& g, float x) {
  const int last = g.stops - 1;
  if (!(x > g.values[0])) return {0, 0.f};
  if (x >= g.values[last]) return {last, 0.f};
  int i = 0;
  while (i + 1 < last && x >= g.values[i + 1]) ++i;
  if (g.threshold) return {i, 0.f};
  return {i, (x - g.values[i]) / (g.values[i + 1] - g.values[i])};
}

FC_HOST_DEVICE inline glm::vec2 shape_point(const GlyphTfView& g, Shape s, int j) {
  const glm::vec2 a = g.points[s.lower * g.m + j];
  return s.u > 0.f ? a + s.u * (g.points[(s.lower + 1) * g.m + j] - a) : a;
}

FC_HOST_DEVICE inline bool shape_flat(const GlyphTfView& g, Shape s, int j) {
  return g.flat[s.lower * g.m + j] || (s.u > 0.f && g.flat[(s.lower + 1) * g.m + j]);
}

FC_HOST_DEVICE inline int layout_of(const GlyphTfView& g, Shape s) { return s.u > 0.f ? g.stops + s.lower : s.lower; }

FC_HOST_DEVICE inline int ring_size(const GlyphTfView& g, Shape s) { return g.layout_size[layout_of(g, s)]; }

// What line vertex i of a line with n vertices owns. Segment (i, i+1) leaves vertex i with
// out-shape shape(x_i) and arrives at i+1 with the same shape in threshold mode (a hard switch
// at i+1) or shape(x_{i+1}) otherwise. Where the arriving and leaving shapes differ the tube is
// split: two rings, an end cap and a start cap.
struct VertexPlan {
  bool has_in = false, has_out = false, split = false;
  Shape in, out;
  int rings = 0;         // 1 or 2 (split)
  bool start_cap = false, end_cap = false;
};

FC_HOST_DEVICE inline VertexPlan plan_vertex(const GlyphTfView& g, const float* x, int i, int n) {
  VertexPlan p;
  p.has_in = i > 0;
  p.has_out = i + 1 < n;
  if (p.has_out) p.out = shape_at(g, x[i]);
  if (p.has_in) p.in = g.threshold ? shape_at(g, x[i - 1]) : shape_at(g, x[i]);
  p.split = p.has_in && p.has_out && !(p.in == p.out);
  p.rings = p.split ? 2 : 1;
  p.start_cap = !p.has_in || p.split;
  p.end_cap = !p.has_out || p.split;
  return p;
}

struct VertexBudget {
  std::uint32_t vertices = 0, indices = 0, rings = 0;
};

FC_HOST_DEVICE inline VertexBudget count_vertex(const GlyphTfView& g, const VertexPlan& p) {
  VertexBudget b;
  if (p.has_in) b.vertices += std::uint32_t(ring_size(g, p.in));
  if (p.has_out && (p.split || !p.has_in)) b.vertices += std::uint32_t(ring_size(g, p.out));
  b.rings = std::uint32_t(p.rings);
  const std::uint32_t caps = std::uint32_t(p.start_cap) + std::uint32_t(p.end_cap);
  b.vertices += caps * std::uint32_t(g.m);
  b.indices = (p.has_out ? 6u * std::uint32_t(g.m) : 0u) + caps * 3u * std::uint32_t(g.m - 2);
  return b;
}

// Slot of vertex j in a ring: `start` is where edge j begins, `end` where edge j-1 ends (the
// same slot for a smooth vertex, two for a flat one). Precomputed per layout (see GlyphTfView).
FC_HOST_DEVICE inline void ring_slots(const GlyphTfView& g, Shape s, int* start, int* end) {
  int k = 0;
  for (int j = 0; j < g.m; ++j) {
    end[j] = k;
    if (shape_flat(g, s, j)) ++k;
    start[j] = k;
    ++k;
  }
}

// Outward 2D edge normal of a counter-clockwise polygon edge a -> b (radial if degenerate).
FC_HOST_DEVICE inline glm::vec2 edge_normal(glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float l = glm::length(d);
  if (l > 0.f) return glm::vec2(d.y, -d.x) / l;
  const float r = glm::length(a);
  return r > 0.f ? a / r : glm::vec2(1.f, 0.f);
}

struct RingFrame {
  glm::vec3 center, normal, binormal;
  float radius;
};

// Vertex normals of a shape with points `pts`, one per slot (2D, outward).
FC_HOST_DEVICE inline void shape_normals(const GlyphTfView& g, Shape s, const glm::vec2* pts, glm::vec2* out) {
  glm::vec2 en[kMaxExtrudeGlyphVertices];
  const int m = g.m;
  for (int j = 0; j < m; ++j) en[j] = edge_normal(pts[j], pts[j + 1 < m ? j + 1 : 0]);
  int k = 0;
  for (int j = 0; j < m; ++j) {
    const glm::vec2 n_in = en[j > 0 ? j - 1 : m - 1], n_out = en[j];
    if (shape_flat(g, s, j)) {
      out[k++] = n_in;   // end of edge j-1
      out[k++] = n_out;  // start of edge j
    } else {
      const glm::vec2 avg = n_in + n_out;
      const float l = glm::length(avg);
      out[k++] = l > 0.f ? avg / l : n_out;
    }
  }
}

// Writes one ring's vertices (positions, normals); returns the count. An exact stop reads its
// precomputed points and normals; a morph computes them once.
FC_HOST_DEVICE inline int write_ring(const GlyphTfView& g, Shape s, const RingFrame& f, glm::vec3* pos, glm::vec3* nor) {
  glm::vec2 morphed_pts[kMaxExtrudeGlyphVertices], morphed_normals[2 * kMaxExtrudeGlyphVertices];
  const glm::vec2* pts = g.points + std::size_t(s.lower) * g.m;
  const glm::vec2* n2 = g.stop_normals + std::size_t(s.lower) * 2 * g.m;
  if (s.u > 0.f) {
    for (int j = 0; j < g.m; ++j) morphed_pts[j] = shape_point(g, s, j);
    shape_normals(g, s, morphed_pts, morphed_normals);
    pts = morphed_pts;
    n2 = morphed_normals;
  }
  const int* start = g.slot_start + layout_of(g, s) * g.m;
  const int* end = g.slot_end + layout_of(g, s) * g.m;
  const glm::vec3 N = f.radius * f.normal, B = f.radius * f.binormal;
  for (int j = 0; j < g.m; ++j) {
    const glm::vec3 world = f.center + pts[j].x * N + pts[j].y * B;
    for (int k = end[j]; k <= start[j]; ++k) {
      pos[k] = world;
      nor[k] = n2[k].x * f.normal + n2[k].y * f.binormal;
    }
  }
  return g.layout_size[layout_of(g, s)];
}

// Ear clipping of the shape (counter-clockwise, simple, possibly concave; collinear vertices
// allowed) into m - 2 triangles of local indices. `scratch` holds m ints.
FC_HOST_DEVICE inline void triangulate_shape(const GlyphTfView& g, Shape s, int* scratch, std::uint32_t* tri) {
  int n = g.m;
  for (int j = 0; j < n; ++j) scratch[j] = j;
  auto pt = [&](int j) { return shape_point(g, s, scratch[j]); };
  auto cross = [](glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; };
  int written = 0, guard = 0;
  int i = 0;
  while (n > 3 && guard < 4 * g.m * g.m) {
    ++guard;
    const int ip = (i + n - 1) % n, in = (i + 1) % n;
    const glm::vec2 a = pt(ip), b = pt(i), c = pt(in);
    bool ear = cross(b - a, c - b) >= 0.f;
    for (int j = 0; ear && j < n; ++j) {
      if (j == ip || j == i || j == in) continue;
      const glm::vec2 q = pt(j);
      // Strictly inside the ear (points on its border, e.g. collinear ones, do not block it).
      if (cross(b - a, q - a) > 0.f && cross(c - b, q - b) > 0.f && cross(a - c, q - c) > 0.f) ear = false;
    }
    if (ear || guard > 2 * g.m * g.m) {  // after many passes take any ear: degenerate input
      tri[written++] = std::uint32_t(scratch[ip]);
      tri[written++] = std::uint32_t(scratch[i]);
      tri[written++] = std::uint32_t(scratch[in]);
      for (int j = i; j + 1 < n; ++j) scratch[j] = scratch[j + 1];
      --n;
      i = i % n;
    } else {
      i = (i + 1) % n;
    }
  }
  tri[written++] = std::uint32_t(scratch[0]);
  tri[written++] = std::uint32_t(scratch[1]);
  tri[written++] = std::uint32_t(scratch[2]);
}

// What the extrusion reads per line vertex, as flat arrays (gpu/extrude/extrude.cpp fills them).
struct ExtrudeInputs {
  const std::uint32_t* line = nullptr;     // the line of each vertex
  const std::uint32_t* offsets = nullptr;  // line l is [offsets[l], offsets[l + 1])
  const glm::vec3 *positions = nullptr, *tangents = nullptr, *normals = nullptr, *binormals = nullptr;
  const float *value = nullptr, *param = nullptr, *radius = nullptr, *opacity = nullptr;
  const float* color = nullptr;                       // null: the value is the colour
  const std::array<float, 6>* occlusion = nullptr;    // null: no line AO
  const float* arc = nullptr;                         // null: no arc length
};

// Where it writes: a Mesh's arrays, sized by the count and scan (core/mesh.h names them).
struct MeshArrays {
  glm::vec3 *positions = nullptr, *normals = nullptr;
  std::uint32_t *ring_of_vertex = nullptr, *indices = nullptr, *ring_line = nullptr;
  glm::vec3 *ring_center = nullptr, *ring_normal = nullptr, *ring_binormal = nullptr;
  float *ring_t = nullptr, *ring_value = nullptr, *ring_color = nullptr, *ring_radius = nullptr, *ring_opacity = nullptr;
  std::array<float, 6>* ring_occlusion = nullptr;
  float* ring_arc_length = nullptr;
};

// Per line vertex, where its vertices, indices and rings start (the exclusive scans of the counts).
struct ExtrudeOffsets {
  const std::uint32_t *vertices = nullptr, *indices = nullptr, *rings = nullptr;
};

// Count: what line vertex v owns (nothing on a line of one point: it has no extent).
FC_HOST_DEVICE inline VertexBudget count_line_vertex(const GlyphTfView& g, const ExtrudeInputs& in, std::int64_t v) {
  const std::uint32_t l = in.line[v], b = in.offsets[l];
  const int n = int(in.offsets[l + 1] - b);
  if (n < 2) return {};
  return count_vertex(g, plan_vertex(g, in.value + b, int(v - b), n));
}

// Emit: line vertex v's rings, caps and the side quads to the next vertex's arriving ring.
FC_HOST_DEVICE inline void emit_line_vertex(const GlyphTfView& g, const ExtrudeInputs& in, const ExtrudeOffsets& o, const MeshArrays& mesh, std::int64_t v) {
  const std::uint32_t l = in.line[v], b = in.offsets[l];
  const int n = int(in.offsets[l + 1] - b), i = int(v - b);
  if (n < 2) return;
  const float* x = in.value;
  const VertexPlan plan = plan_vertex(g, x + b, i, n);
  const RingFrame f{in.positions[v], in.normals[v], in.binormals[v], in.radius[v]};
  std::uint32_t vert = o.vertices[v], ring = o.rings[v], idx = o.indices[v];
  struct RingAt {
    std::uint32_t first_vertex = 0, ring = 0;
  };
  auto add_ring = [&](Shape s) {
    mesh.ring_line[ring] = l;
    mesh.ring_center[ring] = f.center;
    mesh.ring_normal[ring] = f.normal;
    mesh.ring_binormal[ring] = f.binormal;
    mesh.ring_t[ring] = in.param[v];
    mesh.ring_value[ring] = x[v];
    if (in.color) mesh.ring_color[ring] = in.color[v];
    if (in.occlusion) mesh.ring_occlusion[ring] = in.occlusion[v];
    if (in.arc) mesh.ring_arc_length[ring] = in.arc[v];
    mesh.ring_radius[ring] = f.radius;
    mesh.ring_opacity[ring] = in.opacity[v];
    const RingAt at{vert, ring};
    const int k = write_ring(g, s, f, &mesh.positions[at.first_vertex], &mesh.normals[at.first_vertex]);
    std::uint32_t* owner = mesh.ring_of_vertex + at.first_vertex;
    for (int j = 0; j < k; ++j) owner[j] = at.ring;
    vert = at.first_vertex + std::uint32_t(k);
    ring = at.ring + 1;
    return at;
  };
  RingAt in_ring, out_ring;
  if (plan.has_in) in_ring = add_ring(plan.in);
  out_ring = plan.has_out && (plan.split || !plan.has_in) ? add_ring(plan.out) : in_ring;
  const glm::vec3 tangent = in.tangents[v];
  auto add_cap = [&](Shape s, std::uint32_t ring_id, bool start) {
    int scratch[kMaxExtrudeGlyphVertices];
    std::uint32_t tri[3 * (kMaxExtrudeGlyphVertices - 2)];
    const std::uint32_t base = vert;
    const glm::vec3 N = f.radius * f.normal, B = f.radius * f.binormal;  // as write_ring: identical positions
    const glm::vec3 normal = start ? -tangent : tangent;
    for (int j = 0; j < g.m; ++j) {
      const glm::vec2 q = shape_point(g, s, j);
      mesh.positions[base + std::uint32_t(j)] = f.center + q.x * N + q.y * B;
      mesh.normals[base + std::uint32_t(j)] = normal;
      mesh.ring_of_vertex[base + std::uint32_t(j)] = ring_id;
    }
    vert = base + std::uint32_t(g.m);
    triangulate_shape(g, s, scratch, tri);
    std::uint32_t* out = mesh.indices + idx;
    for (int t = 0; t < g.m - 2; ++t, out += 3) {
      // Counter-clockwise seen from +tangent: the end cap keeps it, the start cap flips it.
      out[0] = base + tri[3 * t];
      out[1] = base + tri[3 * t + (start ? 2 : 1)];
      out[2] = base + tri[3 * t + (start ? 1 : 2)];
    }
    idx += 3u * std::uint32_t(g.m - 2);
  };
  if (plan.end_cap) add_cap(plan.in, in_ring.ring, false);
  if (plan.start_cap) add_cap(plan.out, out_ring.ring, true);
  if (plan.has_out) {
    // Side quads to the arriving ring of vertex i + 1, which is the first ring it writes.
    const VertexPlan next = plan_vertex(g, x + b, i + 1, n);
    const int* a_start = g.slot_start + layout_of(g, plan.out) * g.m;
    const int* a_end = g.slot_end + layout_of(g, plan.out) * g.m;
    const int* b_start = g.slot_start + layout_of(g, next.in) * g.m;
    const int* b_end = g.slot_end + layout_of(g, next.in) * g.m;
    const std::uint32_t A = out_ring.first_vertex, B = o.vertices[v + 1];
    std::uint32_t* quad = mesh.indices + idx;  // a local cursor: stores through it cannot move it
    for (int j = 0; j < g.m; ++j, quad += 6) {
      const int jn = (j + 1) % g.m;
      const std::uint32_t a0 = A + std::uint32_t(a_start[j]), a1 = A + std::uint32_t(a_end[jn]);
      const std::uint32_t b0 = B + std::uint32_t(b_start[j]), b1 = B + std::uint32_t(b_end[jn]);
      quad[0] = a0;
      quad[1] = a1;
      quad[2] = b1;
      quad[3] = a0;
      quad[4] = b1;
      quad[5] = b0;
    }
  }
}

}  // namespace fc
