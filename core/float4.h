#pragma once
// Four-lane float vectors for per-element kernels: x, y, z and a spare lane that every helper
// here ignores (it may hold garbage), so each operation on a point or a velocity is one SIMD
// instruction on the host (GCC/Clang vector extensions; no intrinsics). The CUDA backend (its own issue) supplies a struct with the same
// operators and helper names under __CUDACC__.
#include <cmath>

#include <glm/vec3.hpp>

#if defined(__CUDACC__)
#error "core/float4.h: the CUDA variant of F4 arrives with the CUDA backend"
#endif

namespace fc {

typedef float F4 __attribute__((vector_size(16)));
typedef int I4 __attribute__((vector_size(16)));

inline F4 f4(float x, float y, float z) { return F4{x, y, z, 0.f}; }
inline F4 f4(glm::vec3 v) { return F4{v.x, v.y, v.z, 0.f}; }
inline F4 splat(float s) { return F4{s, s, s, s}; }
inline glm::vec3 to_vec3(F4 v) { return glm::vec3(v[0], v[1], v[2]); }
inline float dot3(F4 a, F4 b) {
  const F4 m = a * b;
  return m[0] + m[1] + m[2];
}
inline float length3(F4 a) { return std::sqrt(dot3(a, a)); }
inline F4 cross3(F4 a, F4 b) {
  return F4{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0], 0.f};
}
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
// x - x is 0 for finite x and NaN for NaN or infinity.
inline bool finite3(F4 v) { return all3((v - v) == F4{}); }

}  // namespace fc
