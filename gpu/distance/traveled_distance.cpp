#include "gpu/distance/traveled_distance.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "gpu/distance/traveled_distance_kernels.h"

namespace fc {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void check_glyph(const Glyph& g) {
  validate(g);
  if (g.points.size() > std::size_t(kMaxTableGlyphVertices)) {
    throw std::invalid_argument("distance table: glyph has " + std::to_string(g.points.size()) + " vertices, the limit is " +
                                std::to_string(kMaxTableGlyphVertices));
  }
}

// Fills one layer (size * size entries) for glyph g on a circle of radius R.
void fill_layer(const Glyph& g, float R, const DistanceTable& t, float* out, const Backend& backend) {
  const glm::vec2* p = g.points.data();
  const int n = int(g.points.size()), size = t.size;
  const float step = 2.f * kPi / float(size);
  parallel_for(backend, std::int64_t(size) * size, 256, [=](std::int64_t e) {
    const int i = int(e % size), j = int(e / size);
    const float a_in = -kPi + (float(i) + 0.5f) * step, a_out = -kPi + (float(j) + 0.5f) * step;
    float scratch[kMaxTableGlyphVertices + 2];
    out[e] = chord_inside_polygon(p, n, R * glm::vec2(std::cos(a_in), std::sin(a_in)),
                                  R * glm::vec2(std::cos(a_out), std::sin(a_out)), scratch);
  });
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
  fill_layer(glyph, t.radius, t, t.distances.data(), backend);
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
  for (int l = 0; l < layers; ++l) fill_layer(shapes[std::size_t(l)], t.radius, t, t.distances.data() + std::size_t(l) * size * size, backend);
  return t;
}

}  // namespace fc
