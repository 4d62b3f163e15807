#pragma once
// Four-lane float vectors for per-element kernels: x, y, z and a spare lane that every helper
// here ignores (it may hold garbage), so each operation on a point or a velocity is one SIMD
// instruction on the host (GCC/Clang vector extensions; no intrinsics). Under nvcc the same
// names are a 16-byte aligned struct with the same operators and helpers, element by element,
// so the kernels compile unchanged for the device (a comparison gives -1 or 0 per lane, as the
// vector extension does).
#include <cmath>

#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

#if defined(__CUDACC__)

struct alignas(16) F4 {
  float v[4];
  FC_HOST_DEVICE float& operator[](int i) { return v[i]; }
  FC_HOST_DEVICE float operator[](int i) const { return v[i]; }
};
struct alignas(16) I4 {
  int v[4];
  FC_HOST_DEVICE int& operator[](int i) { return v[i]; }
  FC_HOST_DEVICE int operator[](int i) const { return v[i]; }
};

#define FC_F4_BINARY(op)                                                                                           \
  FC_HOST_DEVICE inline F4 operator op(F4 a, F4 b) { return F4{{a[0] op b[0], a[1] op b[1], a[2] op b[2], a[3] op b[3]}}; } \
  FC_HOST_DEVICE inline F4 operator op(float s, F4 b) { return F4{{s op b[0], s op b[1], s op b[2], s op b[3]}}; }          \
  FC_HOST_DEVICE inline F4 operator op(F4 a, float s) { return F4{{a[0] op s, a[1] op s, a[2] op s, a[3] op s}}; }          \
  FC_HOST_DEVICE inline F4& operator op##=(F4& a, F4 b) { return a = a op b; }
FC_F4_BINARY(+)
FC_F4_BINARY(-)
FC_F4_BINARY(*)
FC_F4_BINARY(/)
#undef FC_F4_BINARY
FC_HOST_DEVICE inline F4 operator-(F4 a) { return F4{{-a[0], -a[1], -a[2], -a[3]}}; }

#define FC_F4_COMPARE(op)                                                                                                 \
  FC_HOST_DEVICE inline I4 operator op(F4 a, F4 b) {                                                                      \
    return I4{{a[0] op b[0] ? -1 : 0, a[1] op b[1] ? -1 : 0, a[2] op b[2] ? -1 : 0, a[3] op b[3] ? -1 : 0}};              \
  }
FC_F4_COMPARE(<)
FC_F4_COMPARE(<=)
FC_F4_COMPARE(>)
FC_F4_COMPARE(>=)
FC_F4_COMPARE(==)
#undef FC_F4_COMPARE
FC_HOST_DEVICE inline I4 operator&(I4 a, I4 b) { return I4{{a[0] & b[0], a[1] & b[1], a[2] & b[2], a[3] & b[3]}}; }

FC_HOST_DEVICE inline I4 truncate_to_int(F4 a) { return I4{{int(a[0]), int(a[1]), int(a[2]), int(a[3])}}; }
FC_HOST_DEVICE inline F4 to_float(I4 a) { return F4{{float(a[0]), float(a[1]), float(a[2]), float(a[3])}}; }
// a < b ? a : b lane by lane, as the vector extension selects (b where either is NaN).
FC_HOST_DEVICE inline F4 min4(F4 a, F4 b) { return F4{{a[0] < b[0] ? a[0] : b[0], a[1] < b[1] ? a[1] : b[1], a[2] < b[2] ? a[2] : b[2], a[3] < b[3] ? a[3] : b[3]}}; }
FC_HOST_DEVICE inline F4 max4(F4 a, F4 b) { return F4{{a[0] > b[0] ? a[0] : b[0], a[1] > b[1] ? a[1] : b[1], a[2] > b[2] ? a[2] : b[2], a[3] > b[3] ? a[3] : b[3]}}; }
FC_HOST_DEVICE inline bool all3(I4 m) { return (m[0] & m[1] & m[2]) != 0; }

#else

typedef float F4 __attribute__((vector_size(16)));
typedef int I4 __attribute__((vector_size(16)));

inline I4 truncate_to_int(F4 a) { return __builtin_convertvector(a, I4); }
inline F4 to_float(I4 a) { return __builtin_convertvector(a, F4); }
inline F4 min4(F4 a, F4 b) { return a < b ? a : b; }
inline F4 max4(F4 a, F4 b) { return a > b ? a : b; }
// True when lanes x, y, z of a comparison mask are all set.
inline bool all3(I4 m) {
#if defined(__SSE__)
  return (__builtin_ia32_movmskps(reinterpret_cast<F4>(m)) & 7) == 7;  // one instruction, not three extracts
#else
  return (m[0] & m[1] & m[2]) != 0;
#endif
}

#endif

FC_HOST_DEVICE inline F4 f4(float x, float y, float z) { return F4{x, y, z, 0.f}; }
FC_HOST_DEVICE inline F4 f4(glm::vec3 v) { return F4{v.x, v.y, v.z, 0.f}; }
FC_HOST_DEVICE inline F4 splat(float s) { return F4{s, s, s, s}; }
FC_HOST_DEVICE inline glm::vec3 to_vec3(F4 v) { return glm::vec3(v[0], v[1], v[2]); }
FC_HOST_DEVICE inline float dot3(F4 a, F4 b) {
  const F4 m = a * b;
  return m[0] + m[1] + m[2];
}
FC_HOST_DEVICE inline float length3(F4 a) { return std::sqrt(dot3(a, a)); }
FC_HOST_DEVICE inline F4 cross3(F4 a, F4 b) {
  return F4{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0], 0.f};
}
// x - x is 0 for finite x and NaN for NaN or infinity.
FC_HOST_DEVICE inline bool finite3(F4 v) { return all3((v - v) == F4{}); }

}  // namespace fc
