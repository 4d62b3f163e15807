#pragma once
// What glyph extrusion (geometric-flow paper §3.2-3.5) is given, as plain data: the glyph
// transfer function, the attributes it and the kernels read, the radius, and the frames.
#include <string>

#include "core/glyph.h"
#include "core/longitudinal_kernel.h"

namespace fc {

// Rotation-minimizing frames (tubes do not twist), or the normal traced with the line.
enum class FrameSource { RotationMinimizing, Traced };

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
  bool operator==(const ExtrudeParams&) const = default;
};

}  // namespace fc
