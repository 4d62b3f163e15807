#pragma once
// What every renderer needs per frame, from the master's clock and input (DESIGN.md: "Frames
// must agree"): the frame number, time and animation phase, the head pose in the room, and the
// navigation (room from world). Renderers never use a clock of their own.
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace fc {

struct FrameState {
  std::uint64_t frame = 0;
  double time = 0.0;   // seconds since the start
  float phase = 0.f;   // animation phase in [0, 1)
  glm::vec3 head_position{0.f, 1.7f, 0.f};
  glm::quat head_orientation{1.f, 0.f, 0.f, 0.f};
  glm::mat4 room_from_world{1.f};
  // The tracked wand in the room, drawn as a ray where it points (wand_visible).
  std::uint32_t wand_visible = 0;
  glm::vec3 wand_position{0.f};
  glm::quat wand_orientation{1.f, 0.f, 0.f, 0.f};
  // The view's settings changed while the session runs (0 / -1: the display's own): the eye
  // separation in metres, and the stereo mode (config's StereoMode) to preview.
  float eye_separation = 0.f;
  std::int32_t stereo_mode = -1;
  std::uint64_t scene_version = 0;  // the scene this frame draws
  std::uint64_t style_version = 0;  // and the style it draws it with
};

}  // namespace fc
