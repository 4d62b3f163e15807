#include "renderer/view.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace fc {

View framing_view(const Bounds& bounds, int width, int height) {
  const glm::vec3 center = bounds.empty ? glm::vec3(0.5f) : bounds.center();
  const float radius = std::max(bounds.empty ? 0.5f : bounds.radius(), 1e-6f);
  View v;
  v.width = width;
  v.height = height;
  const float fov = glm::radians(40.f);
  const float distance = radius / std::sin(0.5f * fov) * 0.8f;  // the box corners may leave the frame; the flow fills it
  v.eye = center + distance * glm::normalize(glm::vec3(0.f, -1.f, 0.45f));
  v.view = glm::lookAt(v.eye, center, glm::vec3(0, 0, 1));
  v.projection = glm::perspective(fov, float(width) / float(height), 0.05f * distance, 3.f * distance);
  return v;
}

glm::mat4 sub_projection(const glm::mat4& projection, int full_width, int full_height, int x0, int y0, int w, int h) {
  // NDC x of the sub-rectangle [l, r] maps to [-1, 1]: x' = (2x - (l + r)) / (r - l).
  const float l = 2.f * float(x0) / float(full_width) - 1.f, r = 2.f * float(x0 + w) / float(full_width) - 1.f;
  const float b = 2.f * float(y0) / float(full_height) - 1.f, t = 2.f * float(y0 + h) / float(full_height) - 1.f;
  glm::mat4 crop(1.f);
  crop[0][0] = 2.f / (r - l);
  crop[1][1] = 2.f / (t - b);
  crop[3][0] = -(r + l) / (r - l);
  crop[3][1] = -(t + b) / (t - b);
  return crop * projection;
}

glm::vec2 moment_depth_range(const Bounds& b, const glm::vec3& eye, const glm::vec3& view_dir, bool orthographic) {
  if (b.empty) return {1.f, 2.f};
  const float r = b.radius();
  const float d = orthographic ? glm::dot(b.center() - eye, view_dir) : glm::length(b.center() - eye);
  const float far = std::max(d + r, 1e-4f);
  return {std::max(d - r, 1e-3f * far), far};
}

glm::mat4 with_guard_band(const glm::mat4& projection, int width, int height, int guard) {
  if (guard <= 0) return projection;
  return sub_projection(projection, width, height, -guard, -guard, width + 2 * guard, height + 2 * guard);
}

}  // namespace fc
