#include "renderer/channel_frustum.h"

#include <algorithm>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace fc {

ChannelFrustum off_axis_frustum(const Screen& s, const glm::vec3& eye, float near, float far) {
  const glm::vec3 vr = s.right(), vu = s.up(), vn = s.normal();
  const glm::vec3 va = s.bottom_left - eye, vb = s.bottom_right - eye, vc = s.top_left - eye;
  const float d = -glm::dot(va, vn);  // eye to screen plane
  if (!(d > 1e-6f)) throw std::invalid_argument("eye is not in front of screen '" + s.name + "'");
  ChannelFrustum f;
  f.eye = eye;
  f.near = near;
  f.far = far;
  const float scale = near / d;
  f.left = glm::dot(vr, va) * scale;
  f.right = glm::dot(vr, vb) * scale;
  f.bottom = glm::dot(vu, va) * scale;
  f.top = glm::dot(vu, vc) * scale;
  f.projection = glm::frustum(f.left, f.right, f.bottom, f.top, near, far);
  glm::mat4 rotation(1.f);  // rows: the screen's axes
  for (int i = 0; i < 3; ++i) {
    rotation[i][0] = vr[i];
    rotation[i][1] = vu[i];
    rotation[i][2] = vn[i];
  }
  f.view = rotation * glm::translate(glm::mat4(1.f), -eye);
  return f;
}

glm::vec2 depth_range(const Screen& s, const glm::vec3& eye, const glm::vec3& center, float radius) {
  const float d = glm::dot(eye - center, s.normal());  // depth of the centre along the view axis
  const float far = std::max(d + radius, 0.1f) * 1.01f;
  const float near = std::max({d - radius, 0.001f * far, 0.01f});
  return {std::min(near, 0.5f * far), far};
}


View channel_view(const ChannelFrustum& f, const glm::mat4& room_from_world, int width, int height, const View& style) {
  View v = style;
  v.width = width;
  v.height = height;
  v.view = f.view * room_from_world;
  v.projection = f.projection;
  v.eye = glm::vec3(glm::inverse(room_from_world) * glm::vec4(f.eye, 1.f));
  return v;
}

glm::vec3 project_to_channel(const ChannelFrustum& f, const glm::vec3& p) {
  const glm::vec4 clip = f.projection * f.view * glm::vec4(p, 1.f);
  return glm::vec3(clip) / clip.w;
}

}  // namespace fc
