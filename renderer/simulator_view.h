#pragma once
// The desktop simulator (flowcave run --simulate): a CAVE or wall seen from outside. Every
// channel is rendered as the display would show it (from the simulated head), its image
// textured onto its screen quad in the room; the head is a marker with its view direction.
// The right part of the window shows the channel images as a grid. A developer checks a
// display set-up this way with no CAVE.
#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "config/display.h"
#include "core/frame_state.h"
#include "renderer/image.h"
#include "renderer/renderer.h"

namespace fc {

// The outside camera: orbiting the room's centre.
struct SimulatorCamera {
  float yaw = 0.6f, pitch = 0.45f;  // radians; pitch up from the floor
  float distance = 0.f;             // 0: fit the room
};

class SimulatorView {
 public:
  // `channel_scale` sizes the channel images against the display's own resolution.
  explicit SimulatorView(const Display& display, float channel_scale = 0.25f);
  ~SimulatorView();
  SimulatorView(const SimulatorView&) = delete;
  SimulatorView& operator=(const SimulatorView&) = delete;

  // Renders every channel with `renderer` (its scene set), then the outside view and the grid
  // into `framebuffer` (0: the window's back buffer) of width x height.
  void draw(Renderer& renderer, const FrameState& frame, const Bounds& world_bounds, const View& style, const SimulatorCamera& camera,
            unsigned framebuffer, int width, int height);
  // The outside view draw() makes in a width x height window: clip coordinates from room
  // coordinates, in the window's left part of `outside_width` pixels (the grid is right of it).
  struct Outside {
    glm::mat4 clip_from_room{1.f};
    int outside_width = 0;
  };
  Outside outside_view(const FrameState& frame, const SimulatorCamera& camera, int width, int height) const;
  // The eye separation the channels are drawn with from now on (metres).
  void set_eye_separation(float metres);
  // draw() into an offscreen target, read back.
  Image render(Renderer& renderer, const FrameState& frame, const Bounds& world_bounds, const View& style, const SimulatorCamera& camera,
               int width, int height);

 private:
  struct Gl;
  Display display_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace fc
