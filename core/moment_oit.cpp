#include "core/moment_oit.h"

#include <algorithm>
#include <cmath>

namespace fc {

void add_fragment(PowerMoments4& m, float z, float alpha) {
  const float a = -std::log(std::max(1.f - alpha, 1e-6f));  // absorbance, finite for alpha = 1
  const float z2 = z * z;
  m.b0 += a;
  m.b += a * glm::vec4(z, z2, z2 * z, z2 * z2);
}

float total_transmittance(const PowerMoments4& m) { return std::exp(-m.b0); }

float transmittance_at(const PowerMoments4& m, float z, float bias, float overestimation) {
  if (!(m.b0 > 0.f)) return 1.f;
  // Normalized moments, biased towards a known valid distribution so the Hankel matrix stays
  // positive definite in float precision.
  const glm::vec4 bias_vector(0.f, 0.375f, 0.f, 0.375f);
  const glm::vec4 b = (1.f - bias) * (m.b / m.b0) + bias * bias_vector;
  // Solve H c = (1, z, z^2) for the Hankel matrix H = [[1,b1,b2],[b1,b2,b3],[b2,b3,b4]] by its
  // LDL^T (Cholesky) factorization.
  const float d11 = b[1] - b[0] * b[0];
  const float l21d11 = b[2] - b[0] * b[1];
  const float l21 = l21d11 / d11;
  const float d22 = (b[3] - b[1] * b[1]) - l21d11 * l21;
  float c0 = 1.f, c1 = z, c2 = z * z;
  c1 -= b[0];                  // forward substitution: L y = (1, z, z^2)
  c2 -= b[1] + l21 * c1;
  c1 /= d11;                   // D
  c2 /= d22;
  c1 -= l21 * c2;              // backward substitution: L^T c = y
  c0 -= c1 * b[0] + c2 * b[1];
  // The other two support points are the roots of c0 + c1 x + c2 x^2.
  const float disc = std::max(c1 * c1 - 4.f * c2 * c0, 0.f);
  const float s = std::sqrt(disc);
  const float q = -0.5f * (c1 + (c1 >= 0.f ? s : -s));  // numerically stable quadratic roots
  float z1 = q / c2, z2 = c0 / q;
  if (!(std::isfinite(z1))) z1 = 1e30f;
  if (!(std::isfinite(z2))) z2 = 1e30f;
  // Weights of the points (z, z1, z2) reproducing moments (1, b1, b2): Lagrange on Vandermonde.
  auto weight = [&](float x0, float x1, float x2) {
    const float den = (x0 - x1) * (x0 - x2);
    return den != 0.f ? (b[1] - b[0] * (x1 + x2) + x1 * x2) / den : 0.f;
  };
  const float w0 = weight(z, z1, z2), w1 = weight(z1, z, z2), w2 = weight(z2, z, z1);
  float in_front = overestimation * w0;
  if (z1 < z) in_front += w1;
  if (z2 < z) in_front += w2;
  in_front = std::clamp(in_front, 0.f, 1.f);
  return std::exp(-m.b0 * in_front);
}

}  // namespace fc
