#pragma once
// Moment-based order-independent transparency (Münstermann, Krumpen, Klein, Peters 2018), the
// per-pixel maths with four power moments, on the CPU for tests; shaders/moment_oit.glsl
// mirrors it. Each transparent fragment adds its absorbance a = -ln(1 - alpha) times
// (1, z, z^2, z^3, z^4) at depth z in [-1, 1]. The transmittance in front of depth z is then
// bounded using the canonical three-point distribution that shares the moments and has a point
// at z; `overestimation` (0.25) blends between the lower and the upper bound.
#include <glm/vec4.hpp>

namespace fc {

inline constexpr float kMomentBias4 = 5e-7f;        // single precision, 4 power moments (paper)
inline constexpr float kMomentOverestimation = 0.25f;

struct PowerMoments4 {
  float b0 = 0.f;
  glm::vec4 b{0.f};  // sum of a z, a z^2, a z^3, a z^4
};

void add_fragment(PowerMoments4& m, float depth, float alpha);
// Transmittance of everything in front of `depth`.
float transmittance_at(const PowerMoments4& m, float depth, float bias = kMomentBias4,
                       float overestimation = kMomentOverestimation);
// Transmittance of all fragments: exp(-b0).
float total_transmittance(const PowerMoments4& m);

// The same reconstruction for 2n power moments (n = 2, 3, 4: 4, 6 or 8 moments), in double
// precision on the CPU: the reference the 6- and 8-moment shaders will be held to. Solves
// H c = (1, z, ..., z^n) for the (n+1)x(n+1) Hankel matrix, takes the n real roots of
// sum c_k x^k as the other support points, and their Vandermonde weights. Moments are biased
// by `bias` toward those of the uniform distribution on [-1, 1].
struct PowerMoments {
  int n = 2;                  // 2n power moments
  double b[9] = {0};          // b[k] = sum a z^k, k = 0..2n
};
void add_fragment(PowerMoments& m, double depth, double alpha);
double transmittance_at(const PowerMoments& m, double depth, double bias = 1e-7,
                        double overestimation = kMomentOverestimation);

}  // namespace fc
