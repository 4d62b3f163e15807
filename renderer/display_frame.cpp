#include "renderer/display_frame.h"

#include <algorithm>
#include <optional>

#include <glm/geometric.hpp>

namespace fc {

std::vector<EyeView> eye_views(const Window& w, const Stereo& stereo) {
  std::vector<EyeView> out;
  for (std::size_t c = 0; c < w.channels.size(); ++c) {
    const Channel& ch = w.channels[c];
    const glm::ivec4 vp = ch.viewport;
    if (ch.eye != Eye::Mono || stereo.mode == StereoMode::Mono) {
      out.push_back({int(c), ch.eye, vp, StereoBuffer::Back});
      continue;
    }
    switch (stereo.mode) {
      case StereoMode::SideBySide: {
        const int half = vp[2] / 2;
        out.push_back({int(c), Eye::Left, {vp.x, vp.y, half, vp[3]}, StereoBuffer::Back});
        out.push_back({int(c), Eye::Right, {vp.x + half, vp.y, vp[2] - half, vp[3]}, StereoBuffer::Back});
        break;
      }
      case StereoMode::TopBottom: {  // left eye on top
        const int half = vp[3] / 2;
        out.push_back({int(c), Eye::Left, {vp.x, vp.y + vp[3] - half, vp[2], half}, StereoBuffer::Back});
        out.push_back({int(c), Eye::Right, {vp.x, vp.y, vp[2], vp[3] - half}, StereoBuffer::Back});
        break;
      }
      default:  // quad-buffered and anaglyph: both eyes over the whole viewport
        out.push_back({int(c), Eye::Left, vp, StereoBuffer::BackLeft});
        out.push_back({int(c), Eye::Right, vp, StereoBuffer::BackRight});
        break;
    }
  }
  return out;
}

namespace {
ChannelFrustum frustum_through(const Screen& screen, const Display& d, const EyeView& v, const HeadPose& head, const glm::mat4& room_from_world,
                               const Bounds& world_bounds) {
  // A head behind a screen or on it (people walk out of CAVEs) sees through it from just in
  // front: the session goes on (the master says so, once per screen).
  const glm::vec3 eye = eye_in_front(screen, eye_position(head, v.eye, d.stereo.eye_separation));
  const glm::vec3 center = world_bounds.empty ? glm::vec3(0.f) : glm::vec3(room_from_world * glm::vec4(world_bounds.center(), 1.f));
  const float radius = (world_bounds.empty ? 1.f : world_bounds.radius()) * glm::length(glm::vec3(room_from_world[0]));
  const glm::vec2 range = depth_range(screen, eye, center, radius);
  return off_axis_frustum(screen, eye, range.x, range.y);
}
}  // namespace

ChannelFrustum eye_view_frustum(const Display& d, const Window& w, const EyeView& v, const HeadPose& head, const glm::mat4& room_from_world,
                                const Bounds& world_bounds) {
  return frustum_through(d.screens[std::size_t(w.channels[std::size_t(v.channel)].screen)], d, v, head, room_from_world, world_bounds);
}

View frame_style(View style, const FrameState& f, float ray_length) {
  style.phase = f.phase;  // the master's, never a clock of a renderer's
  style.wand_ray = f.wand_visible != 0;
  if (style.wand_ray) {
    const glm::mat4 world_from_room = glm::inverse(f.room_from_world);
    const glm::vec3 tip = f.wand_position + f.wand_orientation * glm::vec3(0.f, 0.f, -ray_length);
    style.wand_origin = glm::vec3(world_from_room * glm::vec4(f.wand_position, 1.f));
    const glm::vec3 end = glm::vec3(world_from_room * glm::vec4(tip, 1.f));
    style.wand_length = glm::length(end - style.wand_origin);
    style.wand_direction = style.wand_length > 0.f ? (end - style.wand_origin) / style.wand_length : glm::vec3(0.f, 0.f, -1.f);
  }
  return style;
}

View eye_view(const Display& d, const Window& w, const EyeView& v, const HeadPose& head, const glm::mat4& room_from_world,
              const Bounds& world_bounds, const View& style) {
  const int screen = w.channels[std::size_t(v.channel)].screen;
  if (d.wall && screen >= d.wall->first_screen && screen < d.wall->first_screen + d.wall->rows * d.wall->columns &&
      glm::ivec2(v.viewport[2], v.viewport[3]) == d.wall->tile_resolution) {
    if (const std::optional<WallPlane> plane = wall_plane(*d.wall)) {
      View tile = channel_view(frustum_through(plane->screen, d, v, head, room_from_world, world_bounds), room_from_world, v.viewport[2],
                               v.viewport[3], style);
      tile.full_size = plane->full_size;
      tile.image_offset = plane->tile_offsets[std::size_t(screen - d.wall->first_screen)];
      tile.exact = d.wall->exact_tiles;  // bit for bit its part of the whole wall (renderer/view.h)
      // The legend in the wall's corner, each tile drawing its part; or in the corner of the tile named.
      tile.legend = style.legend && (d.legend.screen == kLegendOnWall || d.legend.screen == screen);
      if (d.legend.screen == screen) tile.legend_area = glm::ivec4(tile.image_offset, v.viewport[2], v.viewport[3]);
      tile.legend_corner = d.legend.corner;
      return tile;
    }
  }
  View one = channel_view(eye_view_frustum(d, w, v, head, room_from_world, world_bounds), room_from_world, v.viewport[2], v.viewport[3], style);
  one.legend = style.legend && d.legend.screen == screen;
  one.legend_corner = d.legend.corner;
  return one;
}

namespace {
// Copies `src` into `dst` at viewport (x, y from the bottom left), rows top first in both.
void paste(Image& dst, const Image& src, const glm::ivec4& vp, int channel_mask) {
  for (int y = 0; y < src.height; ++y) {
    const int row = dst.height - (vp.y + src.height) + y;
    for (int x = 0; x < src.width; ++x) {
      glm::vec4& to = dst.pixels[std::size_t(row) * std::size_t(dst.width) + std::size_t(vp.x + x)];
      const glm::vec4 from = src.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (channel_mask & (1 << c)) to[c] = from[c];
      to.a = std::max(channel_mask == 7 ? 0.f : to.a, from.a);
    }
  }
}
}  // namespace

WindowFrame render_window(Renderer& renderer, const Display& d, int index, const HeadPose& head, const glm::mat4& room_from_world,
                          const Bounds& world_bounds, const View& style) {
  const Window& w = d.windows[std::size_t(index)];
  WindowFrame f;
  auto blank = [&] {
    Image img;
    img.width = w.size.x;
    img.height = w.size.y;
    img.pixels.assign(std::size_t(w.size.x) * std::size_t(w.size.y), style.background);
    return img;
  };
  f.image = blank();
  const bool quad = d.stereo.mode == StereoMode::QuadBuffer, anaglyph = d.stereo.mode == StereoMode::Anaglyph;
  if (quad) f.right = blank();
  for (const EyeView& v : eye_views(w, d.stereo)) {
    const Image img = renderer.render(eye_view(d, w, v, head, room_from_world, world_bounds, style));
    if (quad && v.buffer == StereoBuffer::BackRight) {
      paste(f.right, img, v.viewport, 7);
    } else if (anaglyph && v.buffer != StereoBuffer::Back) {
      paste(f.image, img, v.viewport, v.buffer == StereoBuffer::BackLeft ? 1 : 6);  // red | green + blue
    } else {
      paste(f.image, img, v.viewport, 7);
    }
    f.eye_images.push_back(img);
  }
  return f;
}

}  // namespace fc
