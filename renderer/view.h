#pragma once
// What one channel draws for one frame: the camera (any projection, off-axis included), the
// image size, and the scene's RenderStyle (guard band, how transparent surfaces are
// composited). Plain data.
#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/render_style.h"
#include "core/scene.h"

namespace fc {

struct View : RenderStyle {
  View() = default;
  explicit View(const RenderStyle& style) : RenderStyle(style) {}
  int width = 640, height = 480;
  glm::mat4 view{1.f}, projection{1.f};
  glm::vec3 eye{0.f, 0.f, 1.f};
  // A tile of a larger image: this view's pixels are [image_offset, image_offset + size) of a
  // full_size image drawn with `projection` (zero: the view is the whole image). Tiles drawn so
  // share the whole image's viewport transform, so they rasterize exactly as it does.
  glm::ivec2 image_offset{0}, full_size{0};
  // The colour legend (RenderStyle::legend) sits in its corner of this rectangle of the full
  // image (x, y, width, height from the bottom left); zero: the whole image.
  glm::ivec4 legend_area{0};
  // Exact mode: every fragment of a surface decided from its triangle's plane and its pixel's
  // place in the whole image (depth, facing, the outline pass's inputs), never from values the
  // rasterizer interpolated, which round relative to each target's origin. A tile then renders
  // bit for bit as its part of the whole image: on for the tiles of a wall (and the whole wall
  // the frustum-split check compares them with). It reads each triangle's plane and corners in
  // the fragment shader and writes depth there: slower, so off elsewhere.
  bool exact = false;
  // The animation phase of this frame (FrameState), for the pulses.
  float phase = 0.f;
  // The wand's ray (world coordinates): from its origin along its direction, drawn opaque.
  bool wand_ray = false;
  glm::vec3 wand_origin{0.f}, wand_direction{0.f, 0.f, -1.f};
  float wand_length = 1.f;
  glm::vec3 wand_color{1.f, 0.8f, 0.15f};
  // The operator console's panel in the room (--console room): its texture (a GuiPass's, in
  // this context; 0: none) on the quad of these world corners (bottom left, bottom right, top
  // right, top left), drawn opaque with depth like any surface, so both eyes see it in place.
  unsigned panel_texture = 0;
  std::array<glm::vec3, 4> panel_corners{};
};

// A perspective view of the box from the -y side, slightly above.
View framing_view(const Bounds& bounds, int width, int height);

// The eye distances the transparent geometry (bounds) spans, which the moments' log depth
// covers: the same for every channel and tile that shares the eye.
glm::vec2 moment_depth_range(const Bounds& transparent, const glm::vec3& eye, const glm::vec3& view_dir, bool orthographic);

// `projection` widened so that a width x height image grows by `guard` pixels on every side
// with the original image, pixel for pixel, in its middle.
glm::mat4 with_guard_band(const glm::mat4& projection, int width, int height, int guard);

// The part of `projection` that shows pixels [x0, x0 + w) x [y0, y0 + h) of a full image of
// full_width x full_height (y from the bottom, as GL counts): how a tile of a larger frustum
// is rendered.
glm::mat4 sub_projection(const glm::mat4& projection, int full_width, int full_height, int x0, int y0, int w, int h);

}  // namespace fc
