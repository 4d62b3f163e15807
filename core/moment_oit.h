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
// The bias the 32-bit shaders use (shaders/moment_oit.glsl mirrors it): 4 power moments take
// the paper's 5e-7; 6 and 8 need more, as their Hankel matrices are worse conditioned
// (8 moments with 2.5e-3 were less accurate than 6 on the tornado; 1e-4 keeps them ahead and
// float-stable); trigonometric moments are well conditioned and need little.
constexpr double moment_bias(int count, bool trigonometric) {
  if (trigonometric) return count == 4 ? 4e-7 : (count == 6 ? 8e-6 : 5e-5);
  return count == 4 ? 5e-7 : (count == 6 ? 6e-5 : 1e-4);
}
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

// Trigonometric moments (MBOIT §3.3): depth z in [-1, 1] becomes the angle phase_of(z) on the
// unit circle, leaving a wrapping zone of pi/10 around +-pi between the farthest and the
// nearest depth; each fragment adds a * exp(i k phase), k = 1..n (n = 2, 3, 4: the same 4, 6
// or 8 reals as power moments). The bound comes from the canonical representation with a
// point at the query angle: its other n points are the roots of the kernel polynomial
// K(w) = sum kappa_k w^k, T kappa = conj(e(u)) with the Hermitian Toeplitz matrix T of the
// moments, all on the unit circle; each point's weight is the Christoffel number 1 / K(v, v).
// Points at angles below the query's (counting from -pi, the middle of the wrapping zone) are
// in front. Moments are biased toward the uniform distribution on the circle (all zero).
inline constexpr double kWrappingZone = 3.14159265358979323846 / 10.0;
double phase_of(double depth);
struct TrigonometricMoments {
  int n = 2;
  double b0 = 0.0;
  double re[5] = {0}, im[5] = {0};  // index k = 1..n: sum a cos(k phase), sum a sin(k phase)
};
void add_fragment(TrigonometricMoments& m, double depth, double alpha);
double transmittance_at(const TrigonometricMoments& m, double depth, double bias = 1e-7,
                        double overestimation = kMomentOverestimation);

// The depth the moments see: log of the distance from the eye, mapped from [near, far] to
// [-1, 1]. The distance (not the projected depth) keeps the mapping the same for every channel
// and tile that shares an eye, and the log spends the moments' precision evenly.
float moment_depth(float distance, float near, float far);

}  // namespace fc
