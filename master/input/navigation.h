#pragma once
// Navigation: the input of a frame moves the world in the room, never the screens. The
// navigation is a rigid room-space transform applied after `home` (the scene fitted into the
// room): room_from_world = navigation * home. Each mode reads the same six axes (a SpaceMouse,
// a gamepad, keys), as the viewer's motion; the world moves the other way:
//   orbit: rotations turn the world about the scene's centre, translations move it;
//   fly:   rotations turn it about the head, translations and the wand's joystick move the
//          viewer (the joystick along the wand's pointing direction);
//   walk:  fly held to the floor: no vertical motion, turns about the vertical only.
// Holding the grab button makes the world follow the wand (grab-world) in any mode. Speeds
// scale with the scene's size in the room. Deterministic: the same inputs give the same
// matrices, bit for bit.
#include <array>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "config/display.h"
#include "config/input_config.h"

namespace fc {

struct NavigationInput {
  double dt = 0.0;              // seconds this frame advances
  std::array<float, 6> axes{};  // tx ty tz rx ry rz, -1 .. 1 (see master/input/hid_reports.h)
  HeadPose head;                // where the viewer is (the pivot of fly and walk turns)
  std::optional<HeadPose> wand;
  float wand_forward = 0.f, wand_turn = 0.f;  // the wand's joystick, -1 .. 1
  bool grab = false;       // held
  bool reset = false;      // pressed this frame
  bool next_mode = false;  // pressed this frame
  bool pick = false;       // pressed this frame: report the line the wand points at
};

// What carries over from one frame to the next, but a grab in progress: a recording started
// mid-session begins from it (master/input/input_recording.h).
struct NavigationState {
  glm::mat4 home{1.f}, navigation{1.f};
  glm::vec3 centre{0.f};
  float radius = 1.f, speed = 1.f;
  NavigationMode mode = NavigationMode::Orbit;
  bool operator==(const NavigationState&) const = default;
};

class Navigation {
 public:
  // `scene_radius`: the scene's bounding radius in the room under `home` (metres);
  // `speed`: scene radii per second at full deflection (rotations: `speed` turns of 90 degrees).
  Navigation(const glm::mat4& home, const glm::vec3& scene_centre, float scene_radius, NavigationMode mode, float speed);
  explicit Navigation(const NavigationState& state);
  NavigationState state() const { return {home_, navigation_, centre_, radius_, speed_, mode_}; }
  void update(const NavigationInput& in);
  glm::mat4 room_from_world() const { return navigation_ * home_; }
  const glm::mat4& navigation() const { return navigation_; }
  NavigationMode mode() const { return mode_; }
  void set_speed(float speed) { speed_ = speed; }
  float speed() const { return speed_; }
  void reset() { navigation_ = glm::mat4(1.f), grab_start_.reset(); }

 private:
  glm::mat4 home_;
  glm::vec3 centre_;  // in the world, under home: the orbit pivot
  float radius_, speed_;
  NavigationMode mode_;
  glm::mat4 navigation_{1.f};
  struct Grab {
    glm::mat4 wand_at_start, navigation_at_start;
  };
  std::optional<Grab> grab_start_;
};

}  // namespace fc
