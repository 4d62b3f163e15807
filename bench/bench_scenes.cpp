#include "bench/bench_scenes.h"

#include <algorithm>
#include <cmath>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"
#include "gpu/seed/seeding.h"
#include "gpu/trace/trace.h"

namespace fc {

LineSet traced_lines(const VectorField& field, int seeds, int max_steps, Direction direction, const Backend& backend) {
  TraceParams tp;
  tp.max_steps = max_steps;
  tp.direction = direction;
  TraceResult r = trace_lines(field, seed_stratified(bounds(field), std::size_t(seeds), 1), tp, backend);
  compute_curve_attributes(r.lines, backend);
  compute_field_attributes(r.lines, field, backend);
  return std::move(r.lines);
}

std::vector<ExtrudeCase> paper_extrude_cases(int n) {
  return {{"extrude_tornado_circle", 353, 90, {{{0.f, make_circle(n)}}, MorphMode::Continuous, 0.f}},
          {"extrude_dense_circle_to_ribbon", 3000, 240, {{{0.f, make_circle(n)}, {1.f, make_ribbon(n)}}, MorphMode::Continuous, 0.f}}};
}

Surface tube_surface(const LineSet& lines, float radius, const Backend& backend) {
  ExtrudeParams p;
  p.radius = radius;
  Surface s;
  s.mesh = extrude_lines(lines, p, backend);
  s.distance_table = build_distance_table(p.glyphs.stops[0].glyph, 256, backend);
  s.material.transparent = true;
  s.material.sigma = 150.f;
  return s;
}

std::pair<double, double> image_error(const Image& image, const Image& reference) {
  double sum = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = double(image.pixels[i][c]) - double(reference.pixels[i][c]);
      sum += d * d;
      worst = std::max(worst, std::abs(d));
    }
  return {std::sqrt(sum / double(3 * std::max<std::size_t>(image.pixels.size(), 1))), worst};
}

}  // namespace fc
