#include "core/moment_oit.h"

#include <algorithm>
#include <cmath>
#include <complex>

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

void add_fragment(PowerMoments& m, double z, double alpha) {
  const double a = -std::log(std::max(1.0 - alpha, 1e-9));
  double p = 1.0;
  for (int k = 0; k <= 2 * m.n; ++k, p *= z) m.b[k] += a * p;
}

namespace {

// Solves A x = y (size n, row-major) by Gaussian elimination with partial pivoting.
bool solve(double* A, double* y, int n) {
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r * n + c]) > std::fabs(A[pivot * n + c])) pivot = r;
    if (A[pivot * n + c] == 0.0) return false;
    for (int k = 0; k < n; ++k) std::swap(A[c * n + k], A[pivot * n + k]);
    std::swap(y[c], y[pivot]);
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r * n + c] / A[c * n + c];
      for (int k = c; k < n; ++k) A[r * n + k] -= f * A[c * n + k];
      y[r] -= f * y[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    for (int k = c + 1; k < n; ++k) y[c] -= A[c * n + k] * y[k];
    y[c] /= A[c * n + c];
  }
  return true;
}

// Roots of sum c_k x^k (degree n <= 4) by Durand-Kerner iteration.
void polynomial_roots(const double* c, int n, std::complex<double>* roots) {
  std::complex<double> r[4];
  const std::complex<double> seed(0.4, 0.9);
  for (int i = 0; i < n; ++i) r[i] = std::pow(seed, i);
  auto eval = [&](std::complex<double> x) {
    std::complex<double> v = 0.0;
    for (int k = n; k >= 0; --k) v = v * x + c[k] / c[n];
    return v;
  };
  for (int iter = 0; iter < 500; ++iter) {
    for (int i = 0; i < n; ++i) {
      std::complex<double> den = 1.0;
      for (int j = 0; j < n; ++j)
        if (j != i) den *= r[i] - r[j];
      r[i] -= eval(r[i]) / den;
    }
  }
  for (int i = 0; i < n; ++i) roots[i] = r[i];
}

}  // namespace

double transmittance_at(const PowerMoments& m, double z, double bias, double overestimation) {
  if (!(m.b[0] > 0.0)) return 1.0;
  const int n = m.n, size = n + 1;
  double mom[9];
  for (int k = 0; k <= 2 * n; ++k) {
    const double uniform = k % 2 ? 0.0 : 1.0 / double(k + 1);  // moments of U[-1, 1]
    mom[k] = (1.0 - bias) * m.b[k] / m.b[0] + bias * uniform;
  }
  double H[25], c[5];
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < size; ++j) H[i * size + j] = mom[i + j];
    c[i] = std::pow(z, i);
  }
  if (!solve(H, c, size)) return std::exp(-m.b[0] * overestimation);
  std::complex<double> roots[4];
  polynomial_roots(c, n, roots);
  double x[5] = {z}, V[25], w[5];
  for (int i = 0; i < n; ++i) x[i + 1] = roots[i].real();
  for (int k = 0; k < size; ++k) {
    for (int i = 0; i < size; ++i) V[k * size + i] = std::pow(x[i], k);
    w[k] = mom[k];
  }
  if (!solve(V, w, size)) return std::exp(-m.b[0] * overestimation);
  double in_front = overestimation * w[0];
  for (int i = 1; i < size; ++i)
    if (x[i] < z) in_front += w[i];
  return std::exp(-m.b[0] * std::clamp(in_front, 0.0, 1.0));
}

}  // namespace fc

namespace fc {

double phase_of(double z) {
  constexpr double pi = 3.14159265358979323846;
  return -pi + 0.5 * kWrappingZone + 0.5 * (z + 1.0) * (2.0 * pi - kWrappingZone);
}

void add_fragment(TrigonometricMoments& m, double z, double alpha) {
  const double a = -std::log(std::max(1.0 - alpha, 1e-9));
  const double phi = phase_of(z);
  m.b0 += a;
  for (int k = 1; k <= m.n; ++k) {
    m.re[k] += a * std::cos(k * phi);
    m.im[k] += a * std::sin(k * phi);
  }
}

namespace {
using complex = std::complex<double>;

// T = L D L^H for the Hermitian Toeplitz matrix T[i][j] = c[j - i] (c[-k] = conj(c[k])).
struct ToeplitzFactor {
  int size = 0;
  complex L[5][5] = {};
  double D[5] = {};
};

bool factor(const complex* c, int size, ToeplitzFactor& f) {
  f.size = size;
  auto T = [&](int i, int j) { return j >= i ? c[j - i] : std::conj(c[i - j]); };
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < i; ++j) {
      complex s = T(i, j);
      for (int k = 0; k < j; ++k) s -= f.L[i][k] * std::conj(f.L[j][k]) * f.D[k];
      f.L[i][j] = s / f.D[j];
    }
    double d = T(i, i).real();
    for (int k = 0; k < i; ++k) d -= std::norm(f.L[i][k]) * f.D[k];
    if (!(d > 0.0)) return false;
    f.D[i] = d;
    f.L[i][i] = 1.0;
  }
  return true;
}

// y = L^-1 conj(e(v)), and K(v, v) = sum |y_k|^2 / D_k.
double christoffel_kernel(const ToeplitzFactor& f, complex v, complex* y) {
  complex power = 1.0;
  double k = 0.0;
  for (int i = 0; i < f.size; ++i, power *= v) {
    complex s = std::conj(power);
    for (int j = 0; j < i; ++j) s -= f.L[i][j] * y[j];
    y[i] = s;
    k += std::norm(s) / f.D[i];
  }
  return k;
}
}  // namespace

double transmittance_at(const TrigonometricMoments& m, double z, double bias, double overestimation) {
  if (!(m.b0 > 0.0)) return 1.0;
  const int n = m.n, size = n + 1;
  complex c[5] = {1.0};
  for (int k = 1; k <= n; ++k) c[k] = (1.0 - bias) * complex(m.re[k], m.im[k]) / m.b0;
  ToeplitzFactor f;
  if (!factor(c, size, f)) return std::exp(-m.b0 * overestimation);
  const double phi = phase_of(z);
  const complex u = std::polar(1.0, phi);
  complex y[5], kappa[5];
  const double k_uu = christoffel_kernel(f, u, y);
  for (int i = size - 1; i >= 0; --i) {  // kappa = L^-H D^-1 y
    complex s = y[i] / f.D[i];
    for (int j = i + 1; j < size; ++j) s -= std::conj(f.L[j][i]) * kappa[j];
    kappa[i] = s;
  }
  // The other support points: roots of sum kappa_k w^k, by Durand-Kerner from points spread
  // over the circle.
  complex roots[4];
  for (int i = 0; i < n; ++i) roots[i] = std::polar(1.0, 0.4 + 2.0 * 3.14159265358979323846 * i / n);
  for (int iter = 0; iter < 200; ++iter) {
    for (int i = 0; i < n; ++i) {
      complex value = 0.0, den = 1.0;
      for (int k = n; k >= 0; --k) value = value * roots[i] + kappa[k] / kappa[n];
      for (int j = 0; j < n; ++j)
        if (j != i) den *= roots[i] - roots[j];
      roots[i] -= value / den;
    }
  }
  double in_front = overestimation / k_uu;
  for (int i = 0; i < n; ++i) {
    const complex v = roots[i] / std::abs(roots[i]);
    if (std::arg(v) < phi) in_front += 1.0 / christoffel_kernel(f, v, y);
  }
  return std::exp(-m.b0 * std::clamp(in_front, 0.0, 1.0));
}

float moment_depth(float distance, float near, float far) {
  near = std::max(near, 1e-6f);
  far = std::max(far, near * 1.0001f);
  const float d = std::clamp(distance, near, far);
  return 2.f * std::log(d / near) / std::log(far / near) - 1.f;
}

}  // namespace fc
