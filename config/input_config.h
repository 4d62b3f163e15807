#pragma once
// Input devices, tracking and navigation as plain data: the "input" part of a display file.
//   "input": {
//     "navigation": "orbit" | "fly" | "walk",   (default: fly with a tracker, else orbit)
//     "speed": 0.5,                             (scene radii per second at full deflection)
//     "spacemouse": true | {"vendor": "0x256f", "product": "0xc635", "serial": "...",
//                           "dead_zone": 0.05, "full_scale": 350,
//                           "translation_sensitivity": [1, 1, 1], "rotation_sensitivity": [1, 1, 1],
//                           "invert": ["ty", "rz"], "buttons": {"reset": 0, "grab": 1}},
//     "gamepad": {"vendor": "0x046d", "product": "0xc216", "report_size": 8,
//                 "axes": [{"byte": 1, "bits": 8, "signed": false, "min": 0, "max": 255, "role": "tx"}],
//                 "buttons": [{"byte": 5, "bit": 4, "role": "grab"}], "dead_zone": 0.1},
//     "dtrack": {"port": 5000, "head_body": 0, "wand_flystick": 0, "timeout": 0.5,
//                "calibration": {"offset": [0, 0, 0], "rotation": [1, 0, 0, 0], "unit": 0.001},
//                "grab_button": 0, "reset_button": 3, "pick_button": 1}
//   }
// Device ids are numbers or "0x..." strings. Parsing names the JSON path of every error.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <nlohmann/json_fwd.hpp>

namespace fc {

enum class NavigationMode { Orbit, Fly, Walk };

// What an input can be asked to do besides moving: a button's role.
enum class InputAction { None, Grab, Reset, NextMode, Pick };

struct SpaceMouseConfig {
  // 0: any of the 3Dconnexion vendors (0x046d, 0x256f) and any product.
  std::uint16_t vendor = 0, product = 0;
  std::string serial;
  float dead_zone = 0.05f;    // share of full scale below which an axis reads 0
  float full_scale = 350.f;   // raw count of full deflection
  glm::vec3 translation_sensitivity{1.f}, rotation_sensitivity{1.f};
  std::array<bool, 6> invert{};  // tx ty tz rx ry rz
  std::vector<std::pair<int, InputAction>> buttons{{0, InputAction::Reset}, {1, InputAction::Pick}};
};

// A generic HID gamepad or joystick: where each axis and button sits in its input report.
struct GamepadAxis {
  int byte = 0;  // offset in the report, report id byte included
  int bits = 8;  // 8 or 16 (little endian)
  bool is_signed = false;
  float min = 0.f, max = 255.f;  // raw range, mapped to -1 .. 1
  int role = 0;  // 0..5: tx ty tz rx ry rz
};
struct GamepadButton {
  int byte = 0, bit = 0;
  InputAction action = InputAction::None;
};
struct GamepadConfig {
  std::uint16_t vendor = 0, product = 0;
  std::string serial;
  int report_size = 8;  // bytes
  std::vector<GamepadAxis> axes;
  std::vector<GamepadButton> buttons;
  float dead_zone = 0.1f;
};

// Tracker to room: room = rotation * (unit * tracker) + offset (metres).
struct TrackingCalibration {
  glm::vec3 offset{0.f};
  glm::quat rotation{1.f, 0.f, 0.f, 0.f};
  float unit = 0.001f;  // DTrack sends millimetres
};

struct DTrackConfig {
  int port = 5000;
  int head_body = 0;       // standard body id tracking the head; -1: none
  int wand_flystick = 0;   // flystick id that is the wand; -1: none
  int wand_body = -1;      // or a standard body as the wand (when there is no flystick)
  float timeout = 0.5f;    // seconds without a good packet: the tracker is silent
  TrackingCalibration calibration;
  int grab_button = 0, reset_button = 3, pick_button = 1;  // flystick buttons
};

struct InputConfig {
  std::optional<NavigationMode> navigation;  // empty: fly with a tracker, else orbit
  float speed = 0.5f;
  std::optional<SpaceMouseConfig> spacemouse;
  std::optional<GamepadConfig> gamepad;
  std::optional<DTrackConfig> dtrack;
  NavigationMode mode() const { return navigation.value_or(dtrack ? NavigationMode::Fly : NavigationMode::Orbit); }
};

// Throws ConfigError naming the JSON path (under `path`, e.g. "/input").
InputConfig parse_input_config(const nlohmann::json& j, const std::string& path);
NavigationMode parse_navigation_mode(const std::string& name, const std::string& path);
const char* navigation_mode_name(NavigationMode mode);

}  // namespace fc
