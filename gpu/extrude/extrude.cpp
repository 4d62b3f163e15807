#include "gpu/extrude/extrude.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpu/ao/line_ao.h"
#include "gpu/extrude/extrude_kernels.h"
#include "gpu/mesh/mesh_chunks.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/extrude_cuda.h"
#endif

#include <glm/geometric.hpp>

namespace fc {

namespace {

// The glyph transfer function as flat arrays, every stop counter-clockwise, with the ring
// layouts and the stops' normals precomputed.
struct FlatGlyphs {
  std::vector<glm::vec2> points;
  std::vector<unsigned char> flat;
  std::vector<float> values;
  std::vector<int> slot_start, slot_end, layout_size;
  std::vector<glm::vec2> stop_normals;
  bool threshold = false;
  GlyphTfView view() const {
    return {points.data(), flat.data(), values.data(), int(values.size()), int(points.size() / values.size()), threshold,
            slot_start.data(), slot_end.data(), layout_size.data(), stop_normals.data()};
  }
};

void precompute_layouts(FlatGlyphs& f) {
  const int stops = int(f.values.size()), m = int(f.points.size()) / stops;
  const int layouts = 2 * stops - 1;  // each stop, then each pair
  f.slot_start.assign(std::size_t(layouts) * m, 0);
  f.slot_end.assign(std::size_t(layouts) * m, 0);
  f.layout_size.assign(std::size_t(layouts), 0);
  f.stop_normals.assign(std::size_t(stops) * 2 * m, glm::vec2(0.f));
  GlyphTfView g = f.view();
  for (int L = 0; L < layouts; ++L) {
    const Shape s = L < stops ? Shape{L, 0.f} : Shape{L - stops, 0.5f};
    ring_slots(g, s, f.slot_start.data() + std::size_t(L) * m, f.slot_end.data() + std::size_t(L) * m);
    f.layout_size[std::size_t(L)] = f.slot_start[std::size_t(L) * m + std::size_t(m) - 1] + 1;
    if (L < stops) shape_normals(g, s, f.points.data() + std::size_t(L) * m, f.stop_normals.data() + std::size_t(L) * 2 * m);
  }
}

FlatGlyphs flatten(const GlyphTransferFunction& tf) {
  validate(tf);
  const std::size_t m = tf.stops[0].glyph.points.size();
  if (m > std::size_t(kMaxExtrudeGlyphVertices)) {
    throw std::invalid_argument("extrude: glyphs have " + std::to_string(m) + " vertices, the limit is " + std::to_string(kMaxExtrudeGlyphVertices));
  }
  const bool ccw = signed_area2(tf.stops[0].glyph) > 0.f;
  FlatGlyphs f;
  for (std::size_t s = 0; s < tf.stops.size(); ++s) {
    const Glyph& g = tf.stops[s].glyph;
    if ((signed_area2(g) > 0.f) != ccw) {
      throw std::invalid_argument("extrude: glyph stop " + std::to_string(s) + " winds the other way from stop 0; morphing needs one orientation");
    }
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = ccw ? j : (m - j) % m;  // clockwise stops reversed, vertex 0 kept
      f.points.push_back(g.points[k]);
      f.flat.push_back(g.kinds[k] == VertexKind::Flat);
    }
    f.values.push_back(tf.stops[s].value);
  }
  f.threshold = tf.mode == MorphMode::Threshold;
  precompute_layouts(f);
  return f;
}

const Attribute& require_attribute(const LineSet& lines, const std::string& name, const char* role) {
  const Attribute* a = lines.find_vertex_attribute(name);
  if (!a) {
    std::string known;
    for (const Attribute& b : lines.vertex_attributes) known += (known.empty() ? "" : ", ") + b.name;
    throw std::invalid_argument(std::string("extrude: ") + role + " attribute '" + name + "' is not on the lines (have: " +
                                (known.empty() ? "none" : known) + ")");
  }
  return *a;
}

float sample_table(const std::vector<float>& table, float x) {
  const float c = (x < 0.f ? 0.f : (x > 1.f ? 1.f : x)) * float(table.size() - 1);
  const std::size_t i = std::min(std::size_t(c), table.size() - 2);
  return table[i] + (c - float(i)) * (table[i + 1] - table[i]);
}

// Per line vertex: glyph value, kernel parameter, radius and opacity, all in [0,1] or world.
struct VertexInputs {
  std::vector<float> value, param, radius, opacity, color;  // color: empty when it is the value
  std::vector<std::array<float, 6>> occlusion;               // empty without line AO
  std::vector<float> arc;                                     // arc length; empty without it
};

VertexInputs vertex_inputs(const LineSet& lines, const ExtrudeParams& p, const Backend& backend) {
  if (!(p.radius > 0.f)) throw std::invalid_argument("extrude: radius must be positive");
  const Attribute& glyph_attr = require_attribute(lines, p.glyph_attribute, "glyph");
  const Attribute& kernel_attr = require_attribute(lines, p.kernel_attribute, "kernel");
  const Attribute* radius_attr = p.radius_attribute.empty() ? nullptr : &require_attribute(lines, p.radius_attribute, "radius");
  const std::vector<float> rk = sample_kernel(p.radius_kernel), ok = sample_kernel(p.opacity_kernel);
  const Attribute* color_attr =
      p.color_attribute.empty() || p.color_attribute == p.glyph_attribute ? nullptr : &require_attribute(lines, p.color_attribute, "colour");
  const std::size_t nv = lines.vertex_count();
  VertexInputs in{std::vector<float>(nv), std::vector<float>(nv), std::vector<float>(nv), std::vector<float>(nv),
                  std::vector<float>(color_attr ? nv : 0), {}, {}};
  // Line AO travels with the geometry when the lines carry all six directions.
  const std::optional<std::array<const Attribute*, 6>> ao = find_line_ao_attributes(lines);
  const bool has_ao = ao.has_value();
  if (const Attribute* arc = lines.find_vertex_attribute("arc_length")) in.arc = arc->values;
  if (has_ao) {
    in.occlusion.resize(nv);
    for (std::size_t v = 0; v < nv; ++v)
      for (int h = 0; h < 6; ++h) in.occlusion[v][std::size_t(h)] = (*ao)[std::size_t(h)]->values[v];
  }
  parallel_for(backend, std::int64_t(nv), 4096, [&](std::int64_t i) {
    const float x = glyph_attr.normalized(std::size_t(i)), k = kernel_attr.normalized(std::size_t(i));
    float scale = 1.f;
    if (radius_attr) scale = p.radius_min_scale + radius_attr->normalized(std::size_t(i)) * (p.radius_max_scale - p.radius_min_scale);
    in.value[i] = std::isfinite(x) ? x : 0.f;
    in.param[i] = std::isfinite(k) ? k : 0.f;
    in.radius[i] = p.radius * sample_table(rk, in.param[i]) * (std::isfinite(scale) ? scale : 1.f);
    in.opacity[i] = sample_table(ok, in.param[i]);
    if (color_attr) {
      const float c = color_attr->normalized(std::size_t(i));
      in.color[i] = std::isfinite(c) ? c : 0.f;
    }
  });
  return in;
}

// Temporaries written in full before they are read: no zero-fill.
template <class T>
std::unique_ptr<T[]> scratch_array(std::size_t n) {
  return std::make_unique_for_overwrite<T[]>(n);
}

void resize(Mesh& m, std::size_t vertices, std::size_t indices, std::size_t rings, bool color, bool occlusion, bool arc) {
  m.positions.resize(vertices);
  m.normals.resize(vertices);
  m.ring_of_vertex.resize(vertices);
  m.indices.resize(indices);
  m.ring_line.resize(rings);
  m.ring_center.resize(rings);
  m.ring_normal.resize(rings);
  m.ring_binormal.resize(rings);
  m.ring_t.resize(rings);
  m.ring_value.resize(rings);
  m.ring_color.resize(color ? rings : 0);
  m.ring_occlusion.resize(occlusion ? rings : 0);
  m.ring_arc_length.resize(arc ? rings : 0);
  m.ring_radius.resize(rings);
  m.ring_opacity.resize(rings);
  m.ring_ao.assign(rings, 1.f);
}

MeshArrays mesh_arrays(Mesh& m) {
  auto or_null = [](auto& v) { return v.empty() ? nullptr : v.data(); };  // optional arrays
  return {m.positions.data(),  m.normals.data(),       m.ring_of_vertex.data(), m.indices.data(),     m.ring_line.data(),
          m.ring_center.data(), m.ring_normal.data(),  m.ring_binormal.data(),  m.ring_t.data(),      m.ring_value.data(),
          or_null(m.ring_color), m.ring_radius.data(), m.ring_opacity.data(),   or_null(m.ring_occlusion), or_null(m.ring_arc_length)};
}

// Segments far shorter than the tube is wide (a boundary hit just past the last step) have a
// tangent of rounding noise: their rings tilt against their neighbours' and the side quads
// between them fold. Such vertices are merged into the one before (at a line's end, the one
// before gives way, so the line still ends where it ended).
constexpr float kMinSegmentShareOfRadius = 0.1f;

std::optional<LineSet> merge_short_segments(const LineSet& lines, float min_length) {
  std::vector<std::uint8_t> keep(lines.vertex_count(), 1);
  bool dropped = false;
  const float min2 = min_length * min_length;
  for (std::size_t l = 0; l < lines.line_count(); ++l) {
    const std::uint32_t b = lines.offsets[l], e = lines.offsets[l + 1];
    if (e - b < 3) continue;  // a line of one segment keeps both ends
    std::uint32_t last = b;   // the last vertex kept
    for (std::uint32_t v = b + 1; v + 1 < e; ++v) {
      const glm::vec3 d = lines.positions[v] - lines.positions[last];
      if (glm::dot(d, d) < min2) keep[v] = 0, dropped = true;
      else last = v;
    }
    const glm::vec3 d = lines.positions[e - 1] - lines.positions[last];
    if (glm::dot(d, d) < min2 && last != b) keep[last] = 0, dropped = true;
  }
  if (!dropped) return std::nullopt;
  return keep_vertices(lines, keep);
}

// The count, scan and emit, on CUDA where the backend has it.
void extrude_tubes(const LineSet& original, const ExtrudeParams& p, const Backend& backend, Mesh& mesh) {
  validate(original);
  const std::optional<LineSet> merged = merge_short_segments(original, kMinSegmentShareOfRadius * p.radius);
  const LineSet& lines = merged ? *merged : original;
  const FlatGlyphs glyphs = flatten(p.glyphs);
  const GlyphTfView g = glyphs.view();
  VertexInputs in = vertex_inputs(lines, p, backend);
  if (p.glyphs.mode == MorphMode::Instant) std::fill(in.value.begin(), in.value.end(), p.glyphs.instant);
  const std::vector<std::uint32_t> line = lines.line_of_vertex();
  const std::size_t nv = lines.vertex_count();
  ExtrudeInputs inputs;
  inputs.line = line.data();
  inputs.offsets = lines.offsets.data();
  inputs.positions = lines.positions.data();
  inputs.value = in.value.data();
  inputs.param = in.param.data();
  inputs.radius = in.radius.data();
  inputs.opacity = in.opacity.data();
  inputs.color = in.color.empty() ? nullptr : in.color.data();
  inputs.occlusion = in.occlusion.empty() ? nullptr : in.occlusion.data();
  inputs.arc = in.arc.empty() ? nullptr : in.arc.data();
  auto size_mesh = [&](std::uint64_t vertices, std::uint64_t indices, std::uint64_t rings) {
    resize(mesh, vertices, indices, rings, !in.color.empty(), !in.occlusion.empty(), !in.arc.empty());
  };
#if FLOWCAVE_HAS_CUDA
  // The frames, count, scan and emit on the device; what comes back overwrites all of `mesh`,
  // so a CUDA failure midway leaves nothing the CPU's run below does not write again.
  const bool on_cuda = run_stage(
      backend, "extrusion",
      [&](CudaContext& cuda) {
        check_frame_source(lines, p.frames);
        const CountedExtrusion counted =
            count_extrusion_cuda(cuda, g, inputs, p.frames == FrameSource::Traced ? lines.normals.data() : nullptr, nv, lines.line_count());
        size_mesh(counted.totals.vertices, counted.totals.indices, counted.totals.rings);
        emit_extrusion_cuda(cuda, counted, mesh_arrays(mesh));
        return true;
      },
      [] { return false; });
  if (on_cuda) return;
#endif
  const LineFrames frames = compute_frames(lines, p.frames, backend);
  inputs.tangents = frames.tangents.data();
  inputs.normals = frames.normals.data();
  inputs.binormals = frames.binormals.data();

  // Count.
  auto cv = scratch_array<std::uint32_t>(nv), ci = scratch_array<std::uint32_t>(nv), cr = scratch_array<std::uint32_t>(nv);
  parallel_for(backend, std::int64_t(nv), 4096, [&](std::int64_t v) {
    const VertexBudget c = count_line_vertex(g, inputs, v);
    cv[v] = c.vertices;
    ci[v] = c.indices;
    cr[v] = c.rings;
  });
  // Scan.
  struct {
    std::unique_ptr<std::uint32_t[]> vertices, indices, rings;
  } o{scratch_array<std::uint32_t>(nv + 1), scratch_array<std::uint32_t>(nv + 1), scratch_array<std::uint32_t>(nv + 1)};
  size_mesh(exclusive_scan(cv.get(), nv, o.vertices.get()), exclusive_scan(ci.get(), nv, o.indices.get()), exclusive_scan(cr.get(), nv, o.rings.get()));
  // Emit.
  const ExtrudeOffsets offsets{o.vertices.get(), o.indices.get(), o.rings.get()};
  const MeshArrays out = mesh_arrays(mesh);
  parallel_for(backend, std::int64_t(nv), 1024, [&](std::int64_t v) { emit_line_vertex(g, inputs, offsets, out, v); });
}

}  // namespace

Mesh extrude_lines(const LineSet& lines, const ExtrudeParams& p, const Backend& backend) {
  Mesh mesh;
  extrude_lines(lines, p, backend, mesh);
  return mesh;
}

void extrude_lines(const LineSet& lines, const ExtrudeParams& p, const Backend& backend, Mesh& mesh) {
  extrude_tubes(lines, p, backend, mesh);
  mesh.closed = true;  // closed glyphs, capped segments
  chunk_mesh(mesh, backend);
}

Mesh extrude_ribbons(const LineSet& lines, const ExtrudeParams& p, const Backend& backend) {
  validate(lines);
  const VertexInputs in = vertex_inputs(lines, p, backend);
  const LineFrames frames = compute_frames(lines, p.frames, backend);
  const auto line = lines.line_of_vertex();
  const std::size_t nv = lines.vertex_count();
  std::size_t segments = 0;
  for (std::size_t l = 0; l < lines.line_count(); ++l) segments += lines.line_size(l) > 1 ? lines.line_size(l) - 1 : 0;
  Mesh mesh;
  resize(mesh, 2 * nv, 6 * segments, nv, !in.color.empty(), !in.occlusion.empty(), !in.arc.empty());
  // Segment s of line l starts at vertex offsets[l] + k; its triangles follow those of the
  // lines before (each line of n vertices has n - 1 segments).
  std::vector<std::uint32_t> first_segment(lines.line_count());
  for (std::size_t l = 0, s = 0; l < lines.line_count(); ++l) {
    first_segment[l] = std::uint32_t(s);
    s += lines.line_size(l) > 1 ? lines.line_size(l) - 1 : 0;
  }
  parallel_for(backend, std::int64_t(nv), 4096, [&](std::int64_t v) {
    const std::uint32_t l = line[v], i = std::uint32_t(v) - lines.offsets[l];
    const glm::vec3 c = lines.positions[v], side = in.radius[v] * frames.normals[v];
    mesh.positions[2 * v] = c - side;
    mesh.positions[2 * v + 1] = c + side;
    mesh.normals[2 * v] = mesh.normals[2 * v + 1] = frames.binormals[v];
    mesh.ring_of_vertex[2 * v] = mesh.ring_of_vertex[2 * v + 1] = std::uint32_t(v);
    mesh.ring_line[v] = l;
    mesh.ring_center[v] = c;
    mesh.ring_normal[v] = frames.normals[v];
    mesh.ring_binormal[v] = frames.binormals[v];
    mesh.ring_t[v] = in.param[v];
    mesh.ring_value[v] = in.value[v];
    if (!in.color.empty()) mesh.ring_color[v] = in.color[v];
    if (!in.occlusion.empty()) mesh.ring_occlusion[v] = in.occlusion[v];
    if (!in.arc.empty()) mesh.ring_arc_length[v] = in.arc[v];
    mesh.ring_radius[v] = in.radius[v];
    mesh.ring_opacity[v] = in.opacity[v];
    if (i + 1 < lines.line_size(l)) {
      std::uint32_t* t = &mesh.indices[6 * (first_segment[l] + i)];
      const std::uint32_t a0 = std::uint32_t(2 * v), a1 = a0 + 1, b0 = a0 + 2, b1 = a0 + 3;
      t[0] = a0, t[1] = b0, t[2] = b1, t[3] = a0, t[4] = b1, t[5] = a1;
    }
  });
  chunk_mesh(mesh, backend);  // open strips, seen from both sides: not closed
  return mesh;
}

}  // namespace fc
