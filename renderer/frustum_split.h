#pragma once
// The frustum-split consistency check: a tiled wall (bezels off, so the tiles abut) rendered
// (a) as one frustum through the whole wall at the full resolution and (b) tile by tile, each
// through its own off-axis frustum, then stitched and compared. Screen-space passes keep
// tiles exact only through the guard band, which `guard_band_for_tiles = false` turns off to
// show that the check can fail.
#include <cstddef>

#include <glm/mat4x4.hpp>

#include "config/display.h"
#include "renderer/image.h"
#include "renderer/renderer.h"

namespace fc {

struct SplitComparison {
  int tiles = 0, width = 0, height = 0;
  float max_abs_diff = 0.f;             // over every pixel and channel
  std::size_t mismatched_pixels = 0;    // pixels off by more than 1/255 in any channel
  glm::ivec2 worst_pixel{-1};           // where max_abs_diff is (x, y from the top left); -1 when none differs
  bool passes = false;
  Image whole, stitched;
};

// `display` must have a generated wall (one window per tile); its bezels are turned off. Tiles
// render as their windows do (render_window); `style` gives the passes and the guard band.
SplitComparison compare_wall_split(Renderer& renderer, Display display, const HeadPose& head, const glm::mat4& room_from_world,
                                   const Bounds& world_bounds, const View& style, bool guard_band_for_tiles = true);

}  // namespace fc
