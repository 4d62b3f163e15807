#pragma once
// Glyph extrusion (geometric-flow paper §3.2-3.5): cross-sectional glyphs, morphed by the glyph
// transfer function, placed along each line on its frame and scaled by the longitudinal kernel,
// joined by side quads, with caps closing every extruded segment. Count pass (exact vertex,
// triangle and ring budget per line vertex), exclusive scan, emit pass: every stage is one
// element per line vertex, so the output order does not depend on the backend.
#include <string>

#include "core/glyph.h"
#include "core/line_set.h"
#include "core/mesh.h"
#include "gpu/backend/backend.h"
#include "gpu/extrude/frames.h"
#include "gpu/extrude/longitudinal_kernel.h"

namespace fc {

struct ExtrudeParams {
  GlyphTransferFunction glyphs{{{0.f, make_circle(16)}}, MorphMode::Continuous, 0.f};
  std::string glyph_attribute = "velocity_magnitude";  // normalized by its range; "t" works too
  std::string color_attribute;                         // colour transfer function input; empty: glyph_attribute
  float radius = 0.01f;                                // world units at kernel value 1
  LongitudinalKernel radius_kernel;                    // shape along the line
  std::string kernel_attribute = "t";                  // what the kernels are sampled by
  LongitudinalKernel opacity_kernel;                   // spatially varying opacity
  std::string radius_attribute;                        // optional: radius also mapped from this
  float radius_min_scale = 0.25f, radius_max_scale = 1.f;  // radius_attribute 0 -> 1 maps to these
  FrameSource frames = FrameSource::RotationMinimizing;
};

// Throws std::invalid_argument naming the problem: invalid glyphs or kernels, attributes the
// line set does not have, stops of different orientation, a non-positive radius.
Mesh extrude_lines(const LineSet& lines, const ExtrudeParams& params, const Backend& backend);
// The same into `mesh`, reusing its storage: the master re-extrudes as parameters change, and
// writing into memory that is already mapped avoids a page fault every 4 KiB of output.
void extrude_lines(const LineSet& lines, const ExtrudeParams& params, const Backend& backend, Mesh& mesh);

// Ribbons as quads between adjacent vertices (§3.5): a strip of half-width radius x kernel along
// each vertex's frame normal, normals along the binormal (lit from both sides).
Mesh extrude_ribbons(const LineSet& lines, const ExtrudeParams& params, const Backend& backend);

}  // namespace fc
