#include "master/input/navigation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace fc {

namespace {
glm::mat4 pose_matrix(const HeadPose& p) { return glm::translate(glm::mat4(1.f), p.position) * glm::mat4_cast(p.orientation); }

// A rotation by the three rotation axes (a rotation vector, radians) about `pivot`.
glm::mat4 turn_about(const glm::vec3& pivot, const glm::vec3& rotation) {
  const float angle = glm::length(rotation);
  if (!(angle > 0.f)) return glm::mat4(1.f);
  return glm::translate(glm::mat4(1.f), pivot) * glm::rotate(glm::mat4(1.f), angle, rotation / angle) * glm::translate(glm::mat4(1.f), -pivot);
}
}  // namespace

Navigation::Navigation(const glm::mat4& home, const glm::vec3& scene_centre, float scene_radius, NavigationMode mode, float speed)
    : home_(home), centre_(scene_centre), radius_(std::max(scene_radius, 1e-6f)), speed_(speed), mode_(mode) {}

Navigation::Navigation(const NavigationState& s) : Navigation(s.home, s.centre, s.radius, s.mode, s.speed) { navigation_ = s.navigation; }

void Navigation::update(const NavigationInput& in) {
  if (in.reset) reset();
  if (in.next_mode) mode_ = mode_ == NavigationMode::Orbit ? NavigationMode::Fly : mode_ == NavigationMode::Fly ? NavigationMode::Walk : NavigationMode::Orbit;
  if (in.grab && in.wand) {  // the world follows the wand while the button is held
    const glm::mat4 wand = pose_matrix(*in.wand);
    if (!grab_start_) grab_start_ = Grab{wand, navigation_};
    navigation_ = wand * glm::inverse(grab_start_->wand_at_start) * grab_start_->navigation_at_start;
    return;
  }
  grab_start_.reset();
  const float dt = float(std::clamp(in.dt, 0.0, 0.25));  // a stall does not throw the world away
  const float step = speed_ * radius_ * dt, turn = speed_ * 0.5f * std::numbers::pi_v<float> * dt;
  glm::vec3 move(in.axes[0], in.axes[1], in.axes[2]);
  glm::vec3 rotation(in.axes[3], in.axes[4], in.axes[5]);
  rotation.y += -in.wand_turn;
  if (in.wand) move += (in.wand->orientation * glm::vec3(0.f, 0.f, -1.f)) * in.wand_forward;
  if (mode_ == NavigationMode::Walk) {
    move.y = 0.f;
    rotation = glm::vec3(0.f, rotation.y, 0.f);
  }
  const glm::vec3 pivot = mode_ == NavigationMode::Orbit ? glm::vec3(navigation_ * home_ * glm::vec4(centre_, 1.f)) : in.head.position;
  // The viewer moves by `move` and turns by `rotation`: the world does the inverse.
  const glm::mat4 viewer = glm::translate(glm::mat4(1.f), move * step) * turn_about(pivot, rotation * turn);
  navigation_ = glm::inverse(viewer) * navigation_;
}

}  // namespace fc
