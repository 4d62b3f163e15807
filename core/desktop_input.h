#pragma once
// The desktop's keys and mouse as plain events: what the window layer (renderer/gl) reads on the
// main thread and hands to the master's session, which never includes window headers.
#include <cstdint>

#include <glm/vec2.hpp>

namespace fc {

// The desktop's navigation controls as a window saw them: keys held (DesktopKey bits), the
// left mouse button and the cursor. Read on the main thread, as GLFW requires.
enum DesktopKey : std::uint32_t {
  kKeyLeft = 1, kKeyRight = 2, kKeyDown = 4, kKeyUp = 8, kKeyForward = 16, kKeyBack = 32, kKeyTurnLeft = 64, kKeyTurnRight = 128, kKeyHome = 256,
  kKeyNextMode = 512  // the next navigation mode (the console's button; no key)
};
struct DesktopInput {
  std::uint32_t keys = 0;
  bool dragging = false;  // the left mouse button
  glm::dvec2 cursor{0.0};
};

}  // namespace fc
