#include "console/room_panel.h"

#include <cmath>

namespace fc {

std::array<glm::vec3, 4> RoomPanel::corners() const {
  const glm::vec3 r = 0.5f * width * right, u = 0.5f * height * up;
  return {centre - r - u, centre + r - u, centre + r + u, centre - r + u};
}

RoomPanel default_room_panel(const Display& d) {
  RoomPanel p;
  if (d.screens.empty()) return p;
  // The front wall: the screen called "front", else the first upright one.
  const Screen* front = nullptr;
  for (const Screen& s : d.screens)
    if (s.name == "front") front = &s;
  for (const Screen& s : d.screens)
    if (!front && std::abs(s.normal().y) < 0.5f) front = &s;
  const Screen& s = front ? *front : d.screens.front();
  const glm::vec3 middle = 0.5f * (s.bottom_left + s.top_right());
  p.right = s.right();
  p.up = glm::vec3(0.f, 1.f, 0.f);
  p.right = glm::normalize(p.right - glm::dot(p.right, p.up) * p.up + glm::vec3(1e-6f, 0.f, 0.f));
  const glm::vec3 normal = glm::normalize(glm::cross(p.right, p.up));
  p.centre = glm::vec3(middle.x, 1.3f, middle.z) + 0.4f * normal;
  p.centre.y = 1.3f;
  return p;
}

std::optional<glm::vec2> panel_hit(const RoomPanel& p, const glm::vec3& origin, const glm::vec3& direction) {
  const glm::vec3 normal = glm::cross(p.right, p.up);
  const float along = glm::dot(direction, normal);
  if (!(along < 0.f)) return std::nullopt;  // parallel, or from behind
  const float t = glm::dot(p.centre - origin, normal) / along;
  if (!(t > 0.f)) return std::nullopt;
  const glm::vec3 q = origin + t * direction - p.centre;
  const float u = glm::dot(q, p.right) / p.width + 0.5f, v = 0.5f - glm::dot(q, p.up) / p.height;
  if (u < 0.f || u > 1.f || v < 0.f || v > 1.f) return std::nullopt;
  return glm::vec2(u * float(p.pixels.x), v * float(p.pixels.y));
}

GuiInput RoomPanelControl::update(const RoomWand& w) {
  const glm::vec3 direction = w.orientation * glm::vec3(0.f, 0.f, -1.f);
  const glm::quat to_wand = glm::inverse(w.orientation);
  const std::optional<glm::vec2> hit = panel_hit(panel_, w.position, direction);
  if (w.grab && !grab_ && hit) grab_ = Grab{to_wand * (panel_.centre - w.position), to_wand * panel_.right, to_wand * panel_.up};
  if (!w.grab) grab_.reset();
  if (grab_) {
    panel_.centre = w.position + w.orientation * grab_->centre;
    panel_.right = glm::normalize(w.orientation * grab_->right);
    panel_.up = glm::normalize(w.orientation * grab_->up);
  }
  GuiInput in;
  if (hit && !grab_) {
    in.mouse = *hit;
    in.buttons[0] = w.pick;
    in.wheel = w.joystick;
  }
  return in;
}

}  // namespace fc
