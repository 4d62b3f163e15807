#pragma once
// A non-owning view of a regular-grid vector field, and the per-element sampling function every
// stage uses (trilinear interpolation). Plain pointers, sizes and SIMD lanes (core/float4.h).
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/float4.h"
#include "core/host_device.h"

namespace fc {

struct FieldView {
  const float* data = nullptr;  // xyz interleaved, x fastest, then y, then z
  int nx = 0, ny = 0, nz = 0;
  glm::vec3 origin{0.f};
  glm::vec3 spacing{1.f};
  glm::vec3 inv_spacing{1.f};
  glm::vec3 upper{0.f};  // origin + (dims - 1) * spacing
  // The same in SIMD lanes (spare lane 0), for the kernels' hot path.
  F4 origin4{}, inv_spacing4{}, upper4{};
  F4 grid_max4{};   // dims - 1: the grid-space upper bound
  F4 cell_max4{};   // dims - 2: index of the last cell
  std::int64_t stride_y = 0, stride_z = 0;  // floats between neighbours along y and z
  int nxy = 0;                               // samples per z slice
  int wide_limit = 0;  // cells with a lower sample index may read 16 bytes per corner
};

// The view of samples at `data` (xyz interleaved) on a grid of `dims` (each at least 2) from
// `origin`: the host's (core/vector_field.h view) and, over a copy on a GPU, the device's.
inline FieldView field_view(const float* data, glm::ivec3 dims, glm::vec3 origin, glm::vec3 spacing) {
  FieldView v;
  v.data = data;
  v.nx = dims.x;
  v.ny = dims.y;
  v.nz = dims.z;
  v.origin = origin;
  v.spacing = spacing;
  v.inv_spacing = 1.f / spacing;
  v.upper = origin + glm::vec3(dims - 1) * spacing;
  v.origin4 = f4(v.origin);
  v.inv_spacing4 = f4(v.inv_spacing);
  v.upper4 = f4(v.upper);
  v.grid_max4 = f4(glm::vec3(dims - 1));
  v.cell_max4 = f4(glm::vec3(dims - 2));
  v.stride_y = 3 * std::int64_t(dims.x);
  v.stride_z = v.stride_y * dims.y;
  v.nxy = dims.x * dims.y;
  // A cell's last corner is index + nxy + nx + 1; its 16-byte load reads one float of the next
  // sample, which must exist.
  v.wide_limit = int(std::int64_t(dims.x) * dims.y * dims.z - 1 - (std::int64_t(v.nxy) + dims.x + 1));
  return v;
}

enum class SampleStatus : std::uint8_t { Ok, Outside };

// True when p lies in the closed box [origin, upper] (false for NaN).
FC_HOST_DEVICE inline bool inside(const FieldView& f, glm::vec3 p) {
  return p.x >= f.origin.x && p.y >= f.origin.y && p.z >= f.origin.z && p.x <= f.upper.x &&
         p.y <= f.upper.y && p.z <= f.upper.z;
}
FC_HOST_DEVICE inline bool inside(const FieldView& f, F4 p) { return all3((p >= f.origin4) & (p <= f.upper4)); }

// Trilinear interpolation at world position p. `use_gradient(gx, gy, gz)` receives the
// velocity's partial derivatives inside the cell in grid units (dv/dx = gx / spacing.x, ...),
// computed from the same eight corners; pass NoGradient{} when they are not needed (the compiler
// then drops them). A NaN position counts as outside.
struct NoGradient {
  FC_HOST_DEVICE void operator()(F4, F4, F4) const {}
};

// The interpolation at grid-space position g in [0, dims - 1].
template <class UseGradient>
FC_HOST_DEVICE __attribute__((always_inline)) inline void interpolate_at(const FieldView& f, F4 g, F4& out, UseGradient&& use_gradient) {
  const I4 i = truncate_to_int(min4(g, f.cell_max4));  // a point on the upper face uses the last cell
  const F4 t = g - to_float(i);
  const std::int64_t sx = 3, sy = f.stride_y, sz = f.stride_z;
  // Sample index in 32 bits (grids hold at most 2^31 samples), scaled to floats once.
  const int index = i[0] + f.nx * i[1] + f.nxy * i[2];
  const float* c = f.data + 3 * std::int64_t(index);
  const float fx = t[0], fy = t[1], fz = t[2];
  auto interpolate = [&](auto load) {
    const F4 c000 = load(c), c100 = load(c + sx), c010 = load(c + sy), c110 = load(c + sy + sx);
    const F4 c001 = load(c + sz), c101 = load(c + sz + sx), c011 = load(c + sz + sy), c111 = load(c + sz + sy + sx);
    const F4 e00 = c100 - c000, e10 = c110 - c010, e01 = c101 - c001, e11 = c111 - c011;
    const F4 c00 = c000 + fx * e00, c10 = c010 + fx * e10, c01 = c001 + fx * e01, c11 = c011 + fx * e11;
    const F4 dy0 = c10 - c00, dy1 = c11 - c01;
    const F4 c0 = c00 + fy * dy0, c1 = c01 + fy * dy1;
    const F4 dz = c1 - c0;
    out = c0 + fz * dz;  // lane 3 holds the next sample's x: kernels ignore the spare lane
    const F4 ex0 = e00 + fy * (e10 - e00), ex1 = e01 + fy * (e11 - e01);
    use_gradient(ex0 + fz * (ex1 - ex0), dy0 + fz * (dy1 - dy0), dz);
  };
#if defined(__CUDACC__)
  // Three loads: a 16-byte read at 12-byte strides is misaligned on a GPU.
  interpolate([](const float* q) { return f4(q[0], q[1], q[2]); });
#else
  if (index < f.wide_limit) {
    // Each corner as one 16-byte load: x, y, z and the next sample's x (ignored).
    interpolate([](const float* q) {
      F4 v;
      __builtin_memcpy(&v, q, 16);
      return v;
    });
  } else {
    interpolate([](const float* q) { return f4(q[0], q[1], q[2]); });  // the last corner: nothing after it
  }
#endif
}

template <class UseGradient>
FC_HOST_DEVICE __attribute__((always_inline)) inline SampleStatus sample_with_gradient(const FieldView& f, F4 p, F4& out,
                                                                        UseGradient&& use_gradient) {
  const F4 g = (p - f.origin4) * f.inv_spacing4;
  // Ordered comparisons are false for NaN, so a NaN position fails too.
  if (!all3((g >= F4{}) & (g <= f.grid_max4))) return SampleStatus::Outside;
  interpolate_at(f, g, out, use_gradient);
  return SampleStatus::Ok;
}

// At the point of the box nearest p: the field continued outward, constant along each face's
// normal (a NaN coordinate takes the box's lower bound; callers check their results).
FC_HOST_DEVICE __attribute__((always_inline)) inline void sample_nearest_inside(const FieldView& f, F4 p, F4& out) {
  interpolate_at(f, min4(max4((p - f.origin4) * f.inv_spacing4, F4{}), f.grid_max4), out, NoGradient{});
}

FC_HOST_DEVICE __attribute__((always_inline)) inline SampleStatus sample(const FieldView& f, F4 p, F4& out) {
  return sample_with_gradient(f, p, out, NoGradient{});
}

// With the world-space gradient: gradient[a] = dv/dx_a.
FC_HOST_DEVICE inline SampleStatus sample(const FieldView& f, F4 p, F4& out, F4* gradient) {
  return sample_with_gradient(f, p, out, [&](F4 gx, F4 gy, F4 gz) {
    gradient[0] = gx * f.inv_spacing[0];
    gradient[1] = gy * f.inv_spacing[1];
    gradient[2] = gz * f.inv_spacing[2];
  });
}

// The gradient applied to d: (J d) = sum_a d_a dv/dx_a.
FC_HOST_DEVICE inline F4 apply_gradient(const F4* gradient, F4 d) { return d[0] * gradient[0] + d[1] * gradient[1] + d[2] * gradient[2]; }

FC_HOST_DEVICE inline SampleStatus sample(const FieldView& f, glm::vec3 p, glm::vec3& out) {
  F4 o;
  const SampleStatus s = sample(f, f4(p), o);
  if (s == SampleStatus::Ok) out = to_vec3(o);
  return s;
}

// p clamped into the domain box.
FC_HOST_DEVICE inline F4 clamp_to_domain(const FieldView& f, F4 p) { return min4(max4(p, f.origin4), f.upper4); }
FC_HOST_DEVICE inline glm::vec3 clamp_to_domain(const FieldView& f, glm::vec3 p) { return to_vec3(clamp_to_domain(f, f4(p))); }

}  // namespace fc
