#pragma once
// The console inside the CAVE (--console room): the panels drawn on a rectangle placed in the
// room and operated by the wand. The wand's ray hits the panel's plane where the mouse is; the
// flystick's pick button clicks, its joystick scrolls, and the grab button held on the panel
// carries it along with the wand. Plain geometry, so it is tested without a display.
#include <array>
#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/ext/vector_int2.hpp>

#include "config/display.h"
#include "core/gui_input.h"

namespace fc {

struct RoomPanel {
  glm::vec3 centre{0.f, 1.3f, -1.f};
  glm::vec3 right{1.f, 0.f, 0.f}, up{0.f, 1.f, 0.f};  // unit, orthogonal; the panel faces right x up
  float width = 0.8f, height = 0.6f;                    // metres
  glm::ivec2 pixels{960, 720};                          // the console's texture
  // Corners bottom left, bottom right, top right, top left.
  std::array<glm::vec3, 4> corners() const;
};

// The default placement: hovering 40 cm in front of the front wall (the screen called
// "front", else the first upright one), centred on it, at chest height (1.3 m), facing the room.
RoomPanel default_room_panel(const Display& display);

// Where a ray from `origin` along `direction` meets the panel's front, in texture pixels from
// the top left; none when it misses, hits from behind or points away.
std::optional<glm::vec2> panel_hit(const RoomPanel& panel, const glm::vec3& origin, const glm::vec3& direction);

// The wand: its pose, and the pick and grab buttons held, the joystick's vertical axis.
struct RoomWand {
  glm::vec3 position{0.f};
  glm::quat orientation{1.f, 0.f, 0.f, 0.f};  // points down its -z
  bool pick = false, grab = false;
  float joystick = 0.f;
};

// The panel's operation by the wand from frame to frame.
class RoomPanelControl {
 public:
  explicit RoomPanelControl(RoomPanel panel) : panel_(panel) {}
  // The console's input for this frame (the mouse where the ray hits), and the panel carried
  // while the grab button is held on it.
  GuiInput update(const RoomWand& wand);
  const RoomPanel& panel() const { return panel_; }
  bool grabbing() const { return grab_.has_value(); }

 private:
  RoomPanel panel_;
  struct Grab {
    glm::vec3 centre, right, up;  // in the wand's frame at the grab
  };
  std::optional<Grab> grab_;
};

}  // namespace fc
