#include "gpu/distance/traveled_distance.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gpu/distance/traveled_distance_kernels.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/distance_cuda.h"
#endif

namespace fc {

namespace {

void check_glyph(const Glyph& g) {
  validate(g);
  if (g.points.size() > std::size_t(kMaxTableGlyphVertices)) {
    throw std::invalid_argument("distance table: glyph has " + std::to_string(g.points.size()) + " vertices, the limit is " +
                                std::to_string(kMaxTableGlyphVertices));
  }
}

// Fills every layer (size * size entries each): shapes[l] (all of n vertices) on the circle of
// the table's radius.
void fill_layers(const std::vector<Glyph>& shapes, DistanceTable& t, const Backend& backend) {
  const int n = int(shapes[0].points.size()), size = t.size;
  std::vector<glm::vec2> points;
  for (const Glyph& g : shapes) points.insert(points.end(), g.points.begin(), g.points.end());
  const std::int64_t entries = std::int64_t(size) * size;
  auto on_cpu = [&] {
    for (std::size_t l = 0; l < shapes.size(); ++l) {
      const glm::vec2* p = points.data() + l * std::size_t(n);
      float* out = t.distances.data() + l * std::size_t(entries);
      const float R = t.radius;
      parallel_for(backend, entries, 256, [=](std::int64_t e) {
        float scratch[kMaxTableGlyphVertices + 2];
        out[e] = distance_entry(p, n, R, size, e, scratch);
      });
    }
  };
#if FLOWCAVE_HAS_CUDA
  run_stage(
      backend, "traveled-distance tables",
      [&](CudaContext& cuda) { fill_distance_layers_cuda(cuda, points.data(), n, int(shapes.size()), t.radius, size, t.distances.data()); }, on_cpu);
#else
  on_cpu();
#endif
}

DistanceTable empty_table(int size, int layers) {
  if (size < 2 || size > 8192) throw std::invalid_argument("distance table: size " + std::to_string(size) + " is not in [2, 8192]");
  DistanceTable t;
  t.size = size;
  t.layers = layers;
  t.distances.resize(std::size_t(layers) * std::size_t(size) * std::size_t(size));
  return t;
}

}  // namespace


float chord_inside(const Glyph& g, glm::vec2 a, glm::vec2 b) {
  std::vector<float> scratch(g.points.size() + 2);
  return chord_inside_polygon(g.points.data(), int(g.points.size()), a, b, scratch.data());
}

DistanceTable build_distance_table(const Glyph& glyph, int size, const Backend& backend) {
  check_glyph(glyph);
  DistanceTable t = empty_table(size, 1);
  t.radius = bounding_radius(glyph);
  t.layer_values = {0.f};
  fill_layers({glyph}, t, backend);
  return t;
}

DistanceTable build_distance_table(const GlyphTransferFunction& tf, int size, int intermediates, const Backend& backend) {
  validate(tf);
  if (intermediates < 2) throw std::invalid_argument("distance table: need at least 2 shapes per pair of stops");
  const int pairs = int(tf.stops.size()) - 1;
  const int layers = pairs == 0 ? 1 : pairs * (intermediates - 1) + 1;
  std::vector<Glyph> shapes;
  std::vector<float> values;
  for (int s = 0; s < pairs; ++s) {
    const GlyphStop &a = tf.stops[std::size_t(s)], &b = tf.stops[std::size_t(s) + 1];
    for (int k = 0; k < intermediates - 1; ++k) {
      const float u = float(k) / float(intermediates - 1);
      shapes.push_back(morph(a.glyph, b.glyph, u));
      values.push_back(a.value + u * (b.value - a.value));
    }
  }
  shapes.push_back(tf.stops.back().glyph);
  values.push_back(tf.stops.back().value);
  DistanceTable t = empty_table(size, layers);
  for (const Glyph& g : shapes) {
    check_glyph(g);  // intermediate shapes of valid glyphs can still cross themselves
    t.radius = std::max(t.radius, bounding_radius(g));
  }
  t.layer_values = values;
  fill_layers(shapes, t, backend);
  return t;
}

}  // namespace fc
