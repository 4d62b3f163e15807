#pragma once
// Lines as the illuminated-lines renderer draws them (core/illuminated_lines.h LineGeometry):
// the positions as they are, the colour and the opacity attribute normalized to [0, 1] by their
// ranges (non-finite values read 0; a line attribute such as length is taken by all its
// vertices), the arc length, and the six line-AO values where the
// lines carry them (ao_px ... ao_nz).
#include <string>

#include "core/illuminated_lines.h"
#include "core/line_set.h"
#include "gpu/backend/backend.h"

namespace fc {

// Throws std::invalid_argument naming an attribute the lines do not have.
LineGeometry line_geometry(const LineSet& lines, const std::string& color_attribute, const std::string& opacity_attribute, const Backend& backend);

}  // namespace fc
