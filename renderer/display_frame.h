#pragma once
// One frame of a display window: every channel seen by its eyes as the stereo mode lays them
// out (side by side and top-bottom halve the viewport, anaglyph puts the left eye in red and
// the right in green and blue, quad-buffered keeps a left and a right image), each through
// its off-axis frustum from the head pose, composited into the window's image.
#include <vector>

#include <glm/mat4x4.hpp>

#include "config/display.h"
#include "core/frame_state.h"
#include "renderer/channel_frustum.h"
#include "renderer/image.h"
#include "renderer/renderer.h"

namespace fc {

enum class StereoBuffer { Back, BackLeft, BackRight };

struct EyeView {
  int channel = 0;
  Eye eye = Eye::Mono;
  glm::ivec4 viewport{0};  // in window pixels, from the bottom left
  StereoBuffer buffer = StereoBuffer::Back;
};

// What a window draws per frame, in order.
std::vector<EyeView> eye_views(const Window& window, const Stereo& stereo);
inline std::vector<EyeView> eye_views_of(const Display& d, int window) { return eye_views(d.windows[std::size_t(window)], d.stereo); }

// The frustum of one eye view (room coordinates), near and far fitted to the scene's bounding
// sphere carried into the room by `room_from_world`.
ChannelFrustum eye_view_frustum(const Display& display, const Window& window, const EyeView& view, const HeadPose& head,
                                const glm::mat4& room_from_world, const Bounds& world_bounds);

// The per-frame parts of a channel's style from the master's frame state: the animation
// phase, and the wand's ray in world coordinates (`ray_length` in the room, metres).
View frame_style(View style, const FrameState& frame, float ray_length = 3.f);

// The renderer's View of one eye view. A tile of a wall whose tiles sit whole pixels apart
// (config/display.h wall_plane) is drawn as its window of the whole wall's image, through the
// wall's frustum, so that tiles rasterize exactly as the whole wall does; any other channel
// through its own screen's frustum. The colour legend (RenderStyle::legend) is drawn where the
// display places it (Display::legend): in the corner of the whole wall, which each tile draws
// its part of, or of one screen (a tile: its own corner).
View eye_view(const Display& display, const Window& window, const EyeView& view, const HeadPose& head, const glm::mat4& room_from_world,
              const Bounds& world_bounds, const View& style);

struct WindowFrame {
  Image image;                     // the window (the left eye with quad-buffered stereo)
  Image right;                     // quad-buffered stereo: the right eye
  std::vector<Image> eye_images;   // each eye view on its own, in eye_views() order
};

// Renders every eye view of `window` with `renderer` (its scene set) and composites them.
WindowFrame render_window(Renderer& renderer, const Display& display, int window, const HeadPose& head,
                          const glm::mat4& room_from_world, const Bounds& world_bounds, const View& style);

}  // namespace fc
