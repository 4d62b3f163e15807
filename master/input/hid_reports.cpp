#include "master/input/hid_reports.h"

#include <algorithm>
#include <cmath>

namespace fc {

namespace {
std::int16_t le16(std::span<const std::uint8_t> r, std::size_t at) { return std::int16_t(std::uint16_t(r[at]) | std::uint16_t(r[at + 1]) << 8); }
}  // namespace

float dead_zoned(float v, float dead_zone) {
  const float a = std::abs(v);
  if (!(a > dead_zone)) return 0.f;
  return std::copysign(std::min(1.f, (a - dead_zone) / (1.f - dead_zone)), v);
}

SpaceMouseReport apply_spacemouse_report(std::span<const std::uint8_t> r, SpaceMouseCounts& c) {
  if (r.empty()) throw HidReportError("SpaceMouse: empty report");
  auto need = [&](std::size_t n, const char* what) {
    if (r.size() < n) throw HidReportError(std::string("SpaceMouse: ") + what + " report of " + std::to_string(r.size()) + " bytes, expected " + std::to_string(n));
  };
  switch (r[0]) {
    case 1:
      need(7, "translation");
      for (std::size_t k = 0; k < 3; ++k) c.counts[k] = le16(r, 1 + 2 * k);
      if (r.size() >= 13) {  // newer devices: rotation in the same report
        for (std::size_t k = 0; k < 3; ++k) c.counts[3 + k] = le16(r, 7 + 2 * k);
        return SpaceMouseReport::TranslationAndRotation;
      }
      return SpaceMouseReport::Translation;
    case 2:
      need(7, "rotation");
      for (std::size_t k = 0; k < 3; ++k) c.counts[3 + k] = le16(r, 1 + 2 * k);
      return SpaceMouseReport::Rotation;
    case 3: {
      need(2, "button");
      std::uint32_t mask = 0;
      for (std::size_t k = 1; k < std::min<std::size_t>(r.size(), 5); ++k) mask |= std::uint32_t(r[k]) << (8 * (k - 1));
      c.buttons = mask;
      return SpaceMouseReport::Buttons;
    }
    default:
      return SpaceMouseReport::Ignored;
  }
}

SixAxis spacemouse_axes(const SpaceMouseCounts& c, const SpaceMouseConfig& k) {
  // Device axes to the room: x stays right, the device's z (pushing the cap down) is -y,
  // its y (pulling the cap towards the user) is +z; the same for the rotations.
  const int from[6] = {0, 2, 1, 3, 5, 4};
  const float sign[6] = {1.f, -1.f, 1.f, 1.f, -1.f, 1.f};
  SixAxis s;
  for (std::size_t a = 0; a < 6; ++a) {
    const float v = dead_zoned(sign[a] * float(c.counts[std::size_t(from[a])]) / k.full_scale, k.dead_zone);
    const float sensitivity = a < 3 ? k.translation_sensitivity[int(a)] : k.rotation_sensitivity[int(a) - 3];
    s.axes[a] = (k.invert[a] ? -v : v) * sensitivity;
  }
  s.buttons = c.buttons;
  return s;
}

SixAxis parse_gamepad_report(std::span<const std::uint8_t> r, const GamepadConfig& k) {
  if (r.size() < std::size_t(k.report_size))
    throw HidReportError("gamepad: report of " + std::to_string(r.size()) + " bytes, expected " + std::to_string(k.report_size));
  SixAxis s;
  for (const GamepadAxis& a : k.axes) {
    float raw = 0.f;
    if (a.bits == 8) raw = a.is_signed ? float(std::int8_t(r[std::size_t(a.byte)])) : float(r[std::size_t(a.byte)]);
    else raw = a.is_signed ? float(le16(r, std::size_t(a.byte))) : float(std::uint16_t(le16(r, std::size_t(a.byte))));
    const float v = std::clamp(2.f * (raw - a.min) / (a.max - a.min) - 1.f, -1.f, 1.f);
    s.axes[std::size_t(a.role)] = dead_zoned(v, k.dead_zone);
  }
  for (std::size_t b = 0; b < k.buttons.size(); ++b)
    if (r[std::size_t(k.buttons[b].byte)] >> k.buttons[b].bit & 1u) s.buttons |= 1u << b;
  return s;
}

}  // namespace fc
