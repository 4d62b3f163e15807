#include "core/vector_field.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace fc {

std::size_t sample_count(glm::ivec3 d) {
  if (d.x < 0 || d.y < 0 || d.z < 0) return 0;
  std::uint64_t n = 0;
  if (__builtin_mul_overflow(std::uint64_t(d.x), std::uint64_t(d.y), &n) || __builtin_mul_overflow(n, std::uint64_t(d.z), &n) ||
      n > kMaxFieldSamples) {
    return 0;
  }
  return std::size_t(n);
}

Box bounds(const VectorField& f) {
  return {f.origin, f.origin + glm::vec3(f.dims - 1) * f.spacing};
}

bool contains(const VectorField& f, glm::vec3 p) { return inside(view(f), p); }

bool sample(const VectorField& f, glm::vec3 p, glm::vec3& out) {
  return fc::sample(view(f), p, out) == SampleStatus::Ok;
}

FieldView view(const VectorField& f) {
  return field_view(f.samples.empty() ? nullptr : &f.samples[0].x, f.dims, f.origin, f.spacing);
}

void validate(const VectorField& f, bool allow_non_finite) {
  std::ostringstream e;
  if (f.dims.x < 2 || f.dims.y < 2 || f.dims.z < 2) {
    e << "dims " << f.dims.x << "x" << f.dims.y << "x" << f.dims.z
      << ": a vector field needs at least 2 samples along each axis";
  } else if (!(f.spacing.x > 0 && f.spacing.y > 0 && f.spacing.z > 0) ||
             !std::isfinite(f.spacing.x + f.spacing.y + f.spacing.z)) {
    e << "spacing " << f.spacing.x << " " << f.spacing.y << " " << f.spacing.z
      << ": must be finite and positive";
  } else if (!std::isfinite(f.origin.x + f.origin.y + f.origin.z)) {
    e << "origin is not finite";
  } else if (sample_count(f.dims) == 0) {
    e << "dims " << f.dims.x << "x" << f.dims.y << "x" << f.dims.z << ": more than " << kMaxFieldSamples << " samples";
  } else if (!std::isfinite(bounds(f).upper.x + bounds(f).upper.y + bounds(f).upper.z)) {
    e << "origin + (dims - 1) * spacing is not finite";
  } else if (f.samples.size() != sample_count(f.dims)) {
    e << "has " << f.samples.size() << " samples, dims " << f.dims.x << "x" << f.dims.y << "x"
      << f.dims.z << " need " << sample_count(f.dims);
  } else if (!allow_non_finite) {
    for (std::size_t i = 0; i < f.samples.size(); ++i) {
      const glm::vec3 s = f.samples[i];
      if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z)) {
        const std::size_t nx = f.dims.x, nxy = nx * f.dims.y;
        e << "sample " << i << " (grid index " << i % nx << "," << (i / nx) % f.dims.y << ","
          << i / nxy << ") is not finite";
        break;
      }
    }
  }
  if (!e.str().empty()) throw std::invalid_argument(e.str());
}

}  // namespace fc
