#pragma once
// What the render benchmarks share: the tornado's traced lines, its tube surface as bench render
// draws it, and an image's error against a reference.
#include <utility>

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
// RMSE and largest difference over the colour channels.
std::pair<double, double> image_error(const Image& image, const Image& reference);

}  // namespace fc
