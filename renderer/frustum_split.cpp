#include "renderer/frustum_split.h"

#include <algorithm>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "renderer/channel_frustum.h"
#include "renderer/display_frame.h"

namespace fc {

SplitComparison compare_wall_split(Renderer& renderer, Display display, const HeadPose& head, const glm::mat4& room_from_world,
                                   const Bounds& world_bounds, const View& style, bool guard_band_for_tiles) {
  if (!display.wall) throw std::invalid_argument("the frustum-split check needs a display with a wall");
  WallLayout& wall = *display.wall;
  wall.bezel_compensation = false;  // the tiles abut: together they are the whole wall
  const std::vector<Screen> tiles = wall_screens(wall);
  std::copy(tiles.begin(), tiles.end(), display.screens.begin() + wall.first_screen);
  const std::optional<WallPlane> plane = wall_plane(wall);
  const int count = wall.rows * wall.columns;
  if (!plane || int(display.windows.size()) < count) throw std::invalid_argument("the wall's windows are not one per tile");
  SplitComparison out;
  out.tiles = count;
  out.width = plane->full_size.x;
  out.height = plane->full_size.y;
  // (a) The whole wall as one channel.
  Display whole = display;
  whole.wall.reset();
  whole.screens.push_back(plane->screen);
  // The legend in the wall's corner, which every tile draws its part of (a legend on one tile
  // is moved there for the check).
  display.legend.screen = kLegendOnWall;
  whole.legend.screen = int(whole.screens.size()) - 1;
  Window one;
  one.size = plane->full_size;
  one.channels.push_back(Channel{int(whole.screens.size()) - 1, glm::ivec4(0, 0, out.width, out.height), Eye::Mono});
  whole.windows = {one};
  whole.stereo.mode = StereoMode::Mono;
  // The whole wall in exact mode, as its tiles are drawn (renderer/view.h View::exact).
  View exact_style = style;
  exact_style.exact = true;
  out.whole = render_window(renderer, whole, 0, head, room_from_world, world_bounds, exact_style).image;
  // (b) Every tile's window on its own, stitched.
  out.stitched.width = out.width;
  out.stitched.height = out.height;
  out.stitched.pixels.resize(out.whole.pixels.size());
  View tile_style = style;
  if (!guard_band_for_tiles) tile_style.guard_band = 0;
  display.stereo.mode = StereoMode::Mono;
  for (int i = 0; i < count; ++i) {
    const Window& w = display.windows[std::size_t(i)];
    if (w.channels.size() != 1 || w.channels[0].screen != wall.first_screen + i) throw std::invalid_argument("the wall's windows are not one per tile");
    const Image img = render_window(renderer, display, i, head, room_from_world, world_bounds, tile_style).image;
    const glm::ivec2 at = plane->tile_offsets[std::size_t(i)];
    const int top = out.height - at.y - img.height;  // image rows count from the top
    for (int y = 0; y < img.height; ++y)
      std::copy_n(img.pixels.begin() + std::ptrdiff_t(y) * img.width, img.width,
                  out.stitched.pixels.begin() + std::ptrdiff_t(top + y) * out.width + at.x);
  }
  for (std::size_t i = 0; i < out.whole.pixels.size(); ++i) {
    const glm::vec4 d = glm::abs(out.whole.pixels[i] - out.stitched.pixels[i]);
    const float m = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
    if (m > out.max_abs_diff) out.worst_pixel = {int(i % std::size_t(out.width)), int(i / std::size_t(out.width))};
    out.max_abs_diff = std::max(out.max_abs_diff, m);
    out.mismatched_pixels += m > 1.f / 255.f;
  }
  out.passes = out.max_abs_diff <= 1.f / 255.f;
  return out;
}

}  // namespace fc
