#pragma once
// A 3D vector field on a regular grid: the master's main input.
#include <vector>

#include <glm/vec3.hpp>
#include <glm/ext/vector_int3.hpp>

#include "core/field_view.h"

namespace fc {

struct Box {
  glm::vec3 lower{0.f};
  glm::vec3 upper{0.f};
  glm::vec3 size() const { return upper - lower; }
  bool operator==(const Box&) const = default;
};

struct VectorField {
  glm::ivec3 dims{0};        // samples along x, y, z; at least 2 each
  glm::vec3 origin{0.f};     // world position of sample (0,0,0)
  glm::vec3 spacing{1.f};    // distance between samples, positive
  std::vector<glm::vec3> samples;  // dims.x * dims.y * dims.z, x fastest

  bool operator==(const VectorField&) const = default;
};

// The most samples a grid may hold: the kernels index samples in 32 bits (core/field_view.h).
inline constexpr std::size_t kMaxFieldSamples = 0x7fffffff;

// dims.x * dims.y * dims.z, or 0 when a dimension is negative or the product exceeds
// kMaxFieldSamples (so a bad size can never wrap into a small one).
std::size_t sample_count(glm::ivec3 dims);
Box bounds(const VectorField& f);
bool contains(const VectorField& f, glm::vec3 p);
// Trilinear sample; false when p is outside the domain.
bool sample(const VectorField& f, glm::vec3 p, glm::vec3& out);
FieldView view(const VectorField& f);
// Throws std::invalid_argument naming what is wrong: dims, spacing, sample count, and (unless
// allow_non_finite) the first non-finite sample, by grid index. Stages accept NaN samples and
// stop lines there; readers reject them by default.
void validate(const VectorField& f, bool allow_non_finite = false);

}  // namespace fc
