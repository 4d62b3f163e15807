#pragma once
// HID input reports, parsed at the edge into six navigation axes and a button mask.
// 3Dconnexion SpaceMouse family: report 1 holds the translation as three little-endian int16
// (7 bytes with the id; newer devices send 13 bytes, the rotation after it), report 2 the
// rotation, report 3 the buttons as a little-endian bit mask; about +-350 counts at full
// deflection. Generic gamepads and joysticks: axes and buttons where the config says.
// The six axes are in the room: tx right, ty up, tz towards the viewer (+z), and rotations
// about those axes (right-handed), each in -1 .. 1 after dead zone, sensitivity and inversion.
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "config/input_config.h"

namespace fc {

struct HidReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SixAxis {
  std::array<float, 6> axes{};  // tx ty tz rx ry rz
  std::uint32_t buttons = 0;
  bool operator==(const SixAxis&) const = default;
};

// The SpaceMouse's last counts per axis (device axes: x right, y towards the back, z down)
// and buttons: reports update parts of it.
struct SpaceMouseCounts {
  std::array<std::int16_t, 6> counts{};  // x y z rx ry rz as the device reports them
  std::uint32_t buttons = 0;
};

enum class SpaceMouseReport { Translation, Rotation, TranslationAndRotation, Buttons, Ignored };

// Applies one report (id byte first); throws HidReportError for an empty or truncated one.
// Report ids the family uses for other things (battery, LEDs) are Ignored.
SpaceMouseReport apply_spacemouse_report(std::span<const std::uint8_t> report, SpaceMouseCounts& counts);
SixAxis spacemouse_axes(const SpaceMouseCounts& counts, const SpaceMouseConfig& config);

// One full input report of a mapped gamepad; throws HidReportError when it is shorter than
// the config's report size.
SixAxis parse_gamepad_report(std::span<const std::uint8_t> report, const GamepadConfig& config);

// The dead zone (a share of full scale) taken out, rescaled to -1 .. 1.
float dead_zoned(float value, float dead_zone);

}  // namespace fc
