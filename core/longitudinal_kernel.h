#pragma once
// Longitudinal kernels (geometric-flow paper §3.4): 1D functions of a line parameter (t by
// default) that scale the glyph's radius, or the opacity for an oriented-LIC look. Each is
// sampled into a table and read with linear interpolation, as the paper binds it as a 1D
// texture; user kernels are tables from the scene file.
#include <string>
#include <vector>

namespace fc {

enum class KernelShape {
  Constant,  // 1
  Ramp,      // t
  Ramps,     // k ramps: frac(k t)
  Triangle,  // 1 - |2t - 1|
  Table,     // user values, evenly spaced over [0,1]
};

struct LongitudinalKernel {
  KernelShape shape = KernelShape::Constant;
  int ramps = 4;                // KernelShape::Ramps
  std::vector<float> table;     // KernelShape::Table, at least 2 values
  float floor = 0.f;            // result is floor + (1 - floor) * kernel(t)
  bool operator==(const LongitudinalKernel&) const = default;
};

// Throws std::invalid_argument for a bad kernel (ramps < 1, table too short or not finite,
// floor outside [0, 1]).
void validate(const LongitudinalKernel& k);
// The kernel sampled at `size` evenly spaced points of [0,1] (the 1D texture).
std::vector<float> sample_kernel(const LongitudinalKernel& k, int size = 256);

}  // namespace fc
