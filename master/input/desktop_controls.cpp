#include "master/input/desktop_controls.h"

#include <algorithm>

namespace fc {

SixAxis desktop_axes(const DesktopInput& now, const DesktopInput& before) {
  SixAxis k;
  auto axis = [&](std::uint32_t minus, std::uint32_t plus) { return (now.keys & plus ? 1.f : 0.f) - (now.keys & minus ? 1.f : 0.f); };
  k.axes[0] = axis(kKeyLeft, kKeyRight);
  k.axes[1] = axis(kKeyDown, kKeyUp);
  k.axes[2] = axis(kKeyForward, kKeyBack);
  k.axes[4] = axis(kKeyTurnRight, kKeyTurnLeft);
  if (now.dragging && before.dragging) {  // 50 pixels of drag per frame is full deflection
    k.axes[4] = std::clamp(k.axes[4] - float(now.cursor.x - before.cursor.x) / 50.f, -1.f, 1.f);
    k.axes[3] = std::clamp(-float(now.cursor.y - before.cursor.y) / 50.f, -1.f, 1.f);
  }
  if (now.keys & kKeyHome) k.buttons |= 1u << unsigned(InputAction::Reset);
  if (now.keys & kKeyNextMode) k.buttons |= 1u << unsigned(InputAction::NextMode);
  return k;
}

}  // namespace fc
