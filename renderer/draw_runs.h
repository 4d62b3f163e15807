#pragma once
// What a view draws of a buffer cut into chunks: the planes of its part of the frustum, whether
// a chunk's box meets them, and the runs of visible chunks as glMultiDrawElements takes them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <epoxy/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fc {

// Runs of an index buffer's indices (uint32), merged where they touch.
struct DrawRuns {
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;  // byte offsets into the index buffer
  std::vector<std::uint32_t> chunks;  // the chunks added, in order (exact mode draws them one by one)
  std::size_t indices = 0;
  void clear();
  void add(std::uint64_t first_index, std::uint64_t index_count, std::uint32_t chunk = 0);
};

// Gribb and Hartmann's planes in clip space, each a . x + w >= 0 inside: left, right, bottom,
// top (at `ndc` = (x0, x1, y0, y1), the part of the image a target covers), near, far.
std::array<glm::vec4, 6> frustum_planes(const glm::mat4& view_projection, const glm::vec4& ndc);
// Whether some of the box is on the plane's inner side (its corner furthest along the normal).
bool reaches(const glm::vec4& plane, const glm::vec3& lo, const glm::vec3& hi);
// Whether all of the box is strictly on the plane's inner side (its corner furthest against it).
bool beyond(const glm::vec4& plane, const glm::vec3& lo, const glm::vec3& hi);

}  // namespace fc
