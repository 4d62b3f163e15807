#pragma once
// What the render benchmarks share: the tornado's traced lines, its tube surface as bench render
// draws it, and an image's error against a reference.
#include <utility>
#include <vector>

#include "core/glyph.h"
#include "core/image.h"
#include "core/line_set.h"
#include "core/scene.h"
#include "core/vector_field.h"
#include "core/trace_params.h"
#include "gpu/backend/backend.h"

namespace fc {

// Stratified seeds in the field traced with RK4, with their curve and field attributes.
LineSet traced_lines(const VectorField& field, int seeds, int max_steps, Direction direction, const Backend& backend);
// The lines extruded as circles of `radius`, transparent with volumetric opacity (sigma 150)
// and their distance table: bench render's tube surface.
Surface tube_surface(const LineSet& lines, float radius, const Backend& backend);
// bench extrude's cases, the paper's Table 1 sizes: the tornado's 353 lines (~21.7k vertices)
// as circles, and ~3,000 dense lines (~300k) morphing from circles to ribbons, with glyphs of
// `glyph_vertices` (even).
struct ExtrudeCase {
  const char* name;
  int seeds, max_steps;
  GlyphTransferFunction glyphs;
};
std::vector<ExtrudeCase> paper_extrude_cases(int glyph_vertices);
// RMSE and largest difference over the colour channels.
std::pair<double, double> image_error(const Image& image, const Image& reference);

}  // namespace fc
