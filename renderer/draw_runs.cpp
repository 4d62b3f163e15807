#include "renderer/draw_runs.h"

#include <glm/matrix.hpp>

namespace fc {

void DrawRuns::clear() {
  counts.clear();
  offsets.clear();
  chunks.clear();
  indices = 0;
}

void DrawRuns::add(std::uint64_t first, std::uint64_t count, std::uint32_t chunk) {
  chunks.push_back(chunk);
  const auto* at = reinterpret_cast<const void*>(std::uintptr_t(first * 4u));
  if (!offsets.empty() && static_cast<const char*>(offsets.back()) + std::size_t(counts.back()) * 4u == at) counts.back() += GLsizei(count);
  else counts.push_back(GLsizei(count)), offsets.push_back(at);
  indices += count;
}

std::array<glm::vec4, 6> frustum_planes(const glm::mat4& vp, const glm::vec4& ndc) {
  const glm::mat4 m = glm::transpose(vp);  // rows of vp
  return {m[0] - ndc.x * m[3], ndc.y * m[3] - m[0], m[1] - ndc.z * m[3], ndc.w * m[3] - m[1], m[2] + m[3], m[3] - m[2]};
}

bool reaches(const glm::vec4& p, const glm::vec3& lo, const glm::vec3& hi) {
  const glm::vec3 c(p.x >= 0.f ? hi.x : lo.x, p.y >= 0.f ? hi.y : lo.y, p.z >= 0.f ? hi.z : lo.z);
  return p.x * c.x + p.y * c.y + p.z * c.z + p.w >= 0.f;
}

bool beyond(const glm::vec4& p, const glm::vec3& lo, const glm::vec3& hi) {
  const glm::vec3 c(p.x >= 0.f ? lo.x : hi.x, p.y >= 0.f ? lo.y : hi.y, p.z >= 0.f ? lo.z : hi.z);
  return p.x * c.x + p.y * c.y + p.z * c.z + p.w > 0.f;
}

}  // namespace fc
