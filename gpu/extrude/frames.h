#pragma once
// A frame (tangent, normal, binormal = tangent x normal) at every line vertex, for placing
// cross-sections. Rotation-minimizing by default (double reflection, Wang et al. 2008), so
// tubes do not twist; for ribbons, the normal traced with the line (two-particle frame
// tracking, LineSet::normals) so the ribbon shows the flow's rotation.
#include <vector>

#include <glm/vec3.hpp>

#include "core/extrude_params.h"
#include "core/line_set.h"
#include "gpu/backend/backend.h"

namespace fc {

struct LineFrames {
  std::vector<glm::vec3> tangents, normals, binormals;  // one per vertex, unit, orthogonal
};

// Repeated points, zero-length segments and 180-degree turns give finite, continuous frames.
// Throws std::invalid_argument for FrameSource::Traced on lines without normals.
LineFrames compute_frames(const LineSet& lines, FrameSource source, const Backend& backend);

// That check alone (for a backend that makes the frames itself).
void check_frame_source(const LineSet& lines, FrameSource source);

}  // namespace fc
