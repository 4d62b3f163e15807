#pragma once
// How a scene looks, apart from where it is seen from: the background, the technique and
// moments for transparent surfaces, pulses, depth cut-off and depth opacity, outlines. Plain
// data that travels to every renderer beside the frame state (core/scene_style.h); a
// renderer's View adds the camera and the image to it.
#include <array>

#include <glm/vec4.hpp>

#include "core/pulse.h"

namespace fc {

struct RenderStyle {
  // Pixels rendered beyond every edge and cropped away, so screen-space passes (outlines) see
  // the neighbourhood a larger frustum would: a tile then matches the same region of the
  // whole wall exactly. At least the outline width.
  int guard_band = 0;
  glm::vec4 background{0.05f, 0.05f, 0.07f, 1.f};
  // The technique for transparent surfaces: Blended composites "over" in draw order (exact for
  // one layer); Mboit order-independently from moments; Exact by depth peeling to completion
  // (the reference: as many geometry passes as layers). Opaque draws them as opaque surfaces.
  enum class Transparency { Opaque, Blended, Mboit, Exact };
  Transparency transparency = Transparency::Mboit;
  // MBOIT: 4, 6 or 8 power moments (32-bit float), or as many reals of trigonometric moments.
  int moments = 4;
  bool trigonometric_moments = false;
  // Animated pulses (core/pulse.h) along the arc length: the opacity of transparent surfaces
  // (per fragment), or the width of every tube (per ring). The phase is the frame's, from the
  // master's FrameState.
  bool pulse_enabled = false;
  Pulse pulse;
  bool pulse_width = false;
  // Illuminated lines take one pulse value per segment, at its middle (the illuminated-lines
  // paper's unit), instead of the smooth per-fragment variant.
  bool pulse_per_segment = false;
  // Lines coloured by depth (the distance from the eye over the scene's range, near to far)
  // instead of their colour attribute.
  bool color_by_depth = false;
  // A colour legend (the colour map's bar, its attribute's name and range) in a corner of the
  // image; on a CAVE or wall, of the screen the display names (config/display.h).
  bool legend = false;
  enum class Corner { BottomRight, BottomLeft, TopRight, TopLeft };
  Corner legend_corner = Corner::BottomRight;
  // The dense-lines paper's depth cut-off: fragments nearer than this distance to the camera
  // plane (world units along the view direction) are removed, opening a view into a region of
  // interest; 0 keeps everything.
  float depth_cutoff = 0.f;
  // A transfer function on depth (per frame): transparent opacity times these four values,
  // evenly spaced over the transparent geometry's range of eye distances, near to far.
  bool depth_opacity_enabled = false;
  std::array<float, 4> depth_opacity{1.f, 1.f, 1.f, 1.f};
  // Silhouette and crease outlines of the opaque geometry (§4.1).
  bool outlines = false;
  glm::vec4 outline_color{0.f, 0.f, 0.f, 1.f};
  float outline_width = 1.5f;        // pixels
  float outline_depth_jump = 0.02f;  // relative depth step that makes a silhouette
  float crease_degrees = 70.f;
  bool operator==(const RenderStyle&) const = default;
};

}  // namespace fc
