#pragma once
// Generalized off-axis perspective projection (Kooima, "Generalized Perspective Projection"):
// a screen's corners and an eye position give the frustum through that screen, in room
// coordinates. A channel's View in the scene's world coordinates follows from the navigation
// matrix (room from world): navigation moves the world, never the screens.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "config/display.h"
#include "core/scene.h"
#include "renderer/view.h"

namespace fc {

struct ChannelFrustum {
  glm::mat4 view{1.f};        // room -> eye space, axes along the screen's right, up, normal
  glm::mat4 projection{1.f};  // glFrustum(l, r, b, t, near, far)
  glm::vec3 eye{0.f};         // room
  float left = 0.f, right = 0.f, bottom = 0.f, top = 0.f, near = 0.f, far = 0.f;
};

// The frustum through `screen` from `eye` (room), clipped at near and far along the screen's
// normal. The eye must be in front of the screen (on its normal's side).
ChannelFrustum off_axis_frustum(const Screen& screen, const glm::vec3& eye, float near, float far);

// Near and far planes that hold a bounding sphere (room coordinates) seen through `screen` from
// `eye`: the same for every screen of one plane, so the tiles of a wall agree.
glm::vec2 depth_range(const Screen& screen, const glm::vec3& eye, const glm::vec3& center, float radius);


// The renderer's View for a channel: frustum in world coordinates through `room_from_world`,
// size width x height; technique and the rest from `style`.
View channel_view(const ChannelFrustum& frustum, const glm::mat4& room_from_world, int width, int height, const View& style);

// Where a room point lands in a channel: normalized device x, y in [-1, 1] when inside.
glm::vec3 project_to_channel(const ChannelFrustum& frustum, const glm::vec3& room_point);

}  // namespace fc
