#pragma once
// A non-owning view of a regular-grid vector field, and the per-element sampling functions
// every stage uses (trilinear interpolation). Plain pointers and sizes only, so the same view
// works in host loops and CUDA kernels.
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

struct FieldView {
  const float* data = nullptr;  // xyz interleaved, x fastest, then y, then z
  int nx = 0, ny = 0, nz = 0;
  glm::vec3 origin{0.f};
  glm::vec3 spacing{1.f};
  glm::vec3 inv_spacing{1.f};
  glm::vec3 upper{0.f};  // origin + (dims - 1) * spacing
  glm::vec3 grid_max{0.f};  // dims - 1, as floats (grid-space upper bound)
  const float* last = nullptr;  // data + 3 * (samples - 1): the last sample
};

enum class SampleStatus : std::uint8_t { Ok, Outside };

// True when p lies in the closed box [origin, upper].
FC_HOST_DEVICE inline bool inside(const FieldView& f, glm::vec3 p) {
  return p.x >= f.origin.x && p.y >= f.origin.y && p.z >= f.origin.z && p.x <= f.upper.x &&
         p.y <= f.upper.y && p.z <= f.upper.z;
}

// Trilinear interpolation at world position p. A NaN position counts as outside.
#if defined(__GNUC__) && !defined(__CUDACC__)
__attribute__((always_inline))
#endif
FC_HOST_DEVICE inline SampleStatus sample(const FieldView& f, glm::vec3 p, glm::vec3& out) {
  const float gx = (p.x - f.origin.x) * f.inv_spacing.x;
  const float gy = (p.y - f.origin.y) * f.inv_spacing.y;
  const float gz = (p.z - f.origin.z) * f.inv_spacing.z;
  // Negated comparisons so that NaN fails the test.
  if (!(gx >= 0.f && gy >= 0.f && gz >= 0.f && gx <= f.grid_max.x && gy <= f.grid_max.y &&
        gz <= f.grid_max.z)) {
    return SampleStatus::Outside;
  }
  int ix = int(gx), iy = int(gy), iz = int(gz);
  ix = ix > f.nx - 2 ? f.nx - 2 : ix;  // a point on the upper face uses the last cell
  iy = iy > f.ny - 2 ? f.ny - 2 : iy;
  iz = iz > f.nz - 2 ? f.nz - 2 : iz;
  const float fx = gx - float(ix), fy = gy - float(iy), fz = gz - float(iz);
  const std::int64_t sx = 3, sy = 3 * std::int64_t(f.nx), sz = sy * f.ny;
  const float* c = f.data + ix * sx + iy * sy + iz * sz;
#if !defined(__CUDACC__)
  // Host fast path: each corner as one 16-byte load (x, y, z and the next sample's x, which
  // is ignored), lerped four lanes at a time. The very last sample has nothing after it, so
  // the last cell takes the scalar path below.
  if (c + sz + sy + sx < f.last) {
    typedef float v4 __attribute__((vector_size(16)));
    auto load = [](const float* q) {
      v4 v;
      __builtin_memcpy(&v, q, 16);
      return v;
    };
    const v4 c000 = load(c), c100 = load(c + sx), c010 = load(c + sy), c110 = load(c + sy + sx);
    const v4 c001 = load(c + sz), c101 = load(c + sz + sx), c011 = load(c + sz + sy), c111 = load(c + sz + sy + sx);
    const v4 c00 = c000 + fx * (c100 - c000), c10 = c010 + fx * (c110 - c010);
    const v4 c01 = c001 + fx * (c101 - c001), c11 = c011 + fx * (c111 - c011);
    const v4 c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    const v4 r = c0 + fz * (c1 - c0);
    out = glm::vec3(r[0], r[1], r[2]);
    return SampleStatus::Ok;
  }
#endif
  float r[3];
  for (int k = 0; k < 3; ++k) {
    const float c00 = c[k] + fx * (c[sx + k] - c[k]);
    const float c10 = c[sy + k] + fx * (c[sy + sx + k] - c[sy + k]);
    const float c01 = c[sz + k] + fx * (c[sz + sx + k] - c[sz + k]);
    const float c11 = c[sz + sy + k] + fx * (c[sz + sy + sx + k] - c[sz + sy + k]);
    const float c0 = c00 + fy * (c10 - c00);
    const float c1 = c01 + fy * (c11 - c01);
    r[k] = c0 + fz * (c1 - c0);
  }
  out = glm::vec3(r[0], r[1], r[2]);
  return SampleStatus::Ok;
}

// p clamped into the domain box.
FC_HOST_DEVICE inline glm::vec3 clamp_to_domain(const FieldView& f, glm::vec3 p) {
  return glm::vec3(p.x < f.origin.x ? f.origin.x : (p.x > f.upper.x ? f.upper.x : p.x),
                   p.y < f.origin.y ? f.origin.y : (p.y > f.upper.y ? f.upper.y : p.y),
                   p.z < f.origin.z ? f.origin.z : (p.z > f.upper.z ? f.upper.z : p.z));
}

}  // namespace fc
