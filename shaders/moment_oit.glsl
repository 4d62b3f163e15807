// Moment-based OIT: mirrors core/moment_oit.{h,cpp}. MOMENT_COUNT (4, 6, 8) and TRIGONOMETRIC
// (0, 1) are set by the renderer. Needs shading.glsl's PI.
#ifndef MOMENT_COUNT
#define MOMENT_COUNT 4
#endif
#ifndef TRIGONOMETRIC
#define TRIGONOMETRIC 0
#endif
const int MOMENT_PAIRS = MOMENT_COUNT / 2;
const float MOMENT_OVERESTIMATION = 0.25;
// Biases toward a valid distribution, large enough that 32-bit floats keep the moment matrix
// positive definite: core/moment_oit.h moment_bias() says why these values.
#if TRIGONOMETRIC
const float MOMENT_BIAS = MOMENT_COUNT == 4 ? 4e-7 : (MOMENT_COUNT == 6 ? 8e-6 : 5e-5);
#else
const float MOMENT_BIAS = MOMENT_COUNT == 4 ? 5e-7 : (MOMENT_COUNT == 6 ? 6e-5 : 1e-4);
#endif
const float WRAPPING_ZONE = PI / 10.0;

uniform vec2 u_moment_range;  // distances from the eye that map to depth -1 and 1

float absorbance_of(float alpha) { return -log(max(1.0 - alpha, 1e-6)); }

// core/moment_oit.h moment_depth: log distance over the range, in [-1, 1].
float moment_depth(float distance) {
  float near = max(u_moment_range.x, 1e-6), far = max(u_moment_range.y, near * 1.0001);
  return 2.0 * log(clamp(distance, near, far) / near) / log(far / near) - 1.0;
}

float phase_of(float z) { return -PI + 0.5 * WRAPPING_ZONE + 0.5 * (z + 1.0) * (2.0 * PI - WRAPPING_ZONE); }

// The moments of one fragment of absorbance a at depth z: b holds moments 1-4, b_extra 5-8.
void moments_of(float z, float a, out vec4 b, out vec4 b_extra) {
#if TRIGONOMETRIC
  float phi = phase_of(z);
  b = a * vec4(cos(phi), sin(phi), cos(2.0 * phi), sin(2.0 * phi));
  b_extra = a * vec4(cos(3.0 * phi), sin(3.0 * phi), cos(4.0 * phi), sin(4.0 * phi));
#else
  float z2 = z * z, z4 = z2 * z2;
  b = a * vec4(z, z2, z2 * z, z4);
  b_extra = a * z4 * vec4(z, z2, z2 * z, z4);
#endif
}

#if !TRIGONOMETRIC && MOMENT_COUNT == 4
// Four power moments in closed form: the canonical three-point representation.
float mboit_weight(vec4 b, float x0, float x1, float x2) {
  float den = (x0 - x1) * (x0 - x2);
  return den != 0.0 ? (b.y - b.x * (x1 + x2) + x1 * x2) / den : 0.0;
}

float reconstruct_in_front(vec4 bn, vec4 unused, float z) {
  vec4 b = (1.0 - MOMENT_BIAS) * bn + MOMENT_BIAS * vec4(0.0, 0.375, 0.0, 0.375);
  float d11 = b.y - b.x * b.x;
  float l21d11 = b.z - b.x * b.y;
  float l21 = l21d11 / d11;
  float d22 = (b.w - b.y * b.y) - l21d11 * l21;
  float c0 = 1.0, c1 = z, c2 = z * z;
  c1 -= b.x;
  c2 -= b.y + l21 * c1;
  c1 /= d11;
  c2 /= d22;
  c1 -= l21 * c2;
  c0 -= c1 * b.x + c2 * b.y;
  float disc = max(c1 * c1 - 4.0 * c2 * c0, 0.0);
  float s = sqrt(disc);
  float q = -0.5 * (c1 + (c1 >= 0.0 ? s : -s));
  float z1 = q / c2, z2 = c0 / q;
  if (isnan(z1) || isinf(z1)) z1 = 1e30;
  if (isnan(z2) || isinf(z2)) z2 = 1e30;
  float w0 = mboit_weight(b, z, z1, z2), w1 = mboit_weight(b, z1, z, z2), w2 = mboit_weight(b, z2, z, z1);
  float in_front = MOMENT_OVERESTIMATION * w0;
  if (z1 < z) in_front += w1;
  if (z2 < z) in_front += w2;
  return in_front;
}
#elif !TRIGONOMETRIC
// 6 or 8 power moments: H = L D L^T for the Hankel matrix of the biased moments; the kernel
// polynomial c = H^-1 e(z) has the other support points as its real roots (closed-form cubic
// or quartic), each weighted by its Christoffel number 1 / K(x, x).
const int S = MOMENT_PAIRS + 1;

// K(x, x) = sum y^2 / D with y = L^-1 e(x).
float kernel_at(float L[25], float D[5], float x, out float y[5]) {
  float power = 1.0, k = 0.0;
  for (int i = 0; i < S; ++i, power *= x) {
    float s = power;
    for (int j = 0; j < i; ++j) s -= L[i * 5 + j] * y[j];
    y[i] = s;
    k += s * s / D[i];
  }
  return k;
}

float cube_root(float x) { return sign(x) * pow(abs(x), 1.0 / 3.0); }

// Roots of c0 + c1 x + c2 x^2 + x^3 (three real ones expected; 1e30 marks a missing root).
vec3 monic_cubic_roots(float c0, float c1, float c2) {
  float a = c2, b = c1, c = c0;
  float p = b - a * a / 3.0;
  float q = a * (2.0 * a * a - 9.0 * b) / 27.0 + c;
  float shift = -a / 3.0;
  if (p < 0.0) {
    float r = sqrt(-p / 3.0);
    float theta = acos(clamp(-q / (2.0 * r * r * r), -1.0, 1.0)) / 3.0;
    return shift + 2.0 * r * vec3(cos(theta), cos(theta - 2.0 * PI / 3.0), cos(theta - 4.0 * PI / 3.0));
  }
  float d = sqrt(max(q * q / 4.0 + p * p * p / 27.0, 0.0));
  return vec3(shift + cube_root(-q / 2.0 + d) + cube_root(-q / 2.0 - d), 1e30, 1e30);
}

vec2 monic_quadratic_roots(float b, float c) {
  float s = sqrt(max(b * b - 4.0 * c, 0.0));
  float q = -0.5 * (b + (b >= 0.0 ? s : -s));
  return q != 0.0 ? vec2(q, c / q) : vec2(0.0);
}

void polynomial_roots(float c[5], out float roots[4]) {
#if MOMENT_COUNT == 6
  vec3 r = monic_cubic_roots(c[0] / c[3], c[1] / c[3], c[2] / c[3]);
  roots[0] = r.x; roots[1] = r.y; roots[2] = r.z; roots[3] = 1e30;
#else
  // Ferrari: depress x = y - a/4, then the largest root m of the resolvent cubic splits the
  // quartic into two quadratics y^2 -+ sqrt(2m) y + (p/2 + m +- q / (2 sqrt(2m))).
  float a = c[3] / c[4], b = c[2] / c[4], cc = c[1] / c[4], d = c[0] / c[4];
  float a2 = a * a;
  float p = b - 3.0 * a2 / 8.0;
  float q = cc - a * b / 2.0 + a2 * a / 8.0;
  float r = d - a * cc / 4.0 + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
  vec3 mr = monic_cubic_roots(-q * q / 8.0, p * p / 4.0 - r, p);
  float m = mr.x;
  if (mr.y < 1e29) m = max(m, mr.y);
  if (mr.z < 1e29) m = max(m, mr.z);
  vec2 r01, r23;
  if (m > 1e-12) {
    float s = sqrt(2.0 * m);
    r01 = monic_quadratic_roots(-s, p / 2.0 + m + q / (2.0 * s));
    r23 = monic_quadratic_roots(s, p / 2.0 + m - q / (2.0 * s));
  } else {  // biquadratic
    vec2 u = monic_quadratic_roots(p, r);
    r01 = vec2(sqrt(max(u.x, 0.0)), -sqrt(max(u.x, 0.0)));
    r23 = vec2(sqrt(max(u.y, 0.0)), -sqrt(max(u.y, 0.0)));
  }
  float shift = -a / 4.0;
  roots[0] = r01.x + shift; roots[1] = r01.y + shift; roots[2] = r23.x + shift; roots[3] = r23.y + shift;
#endif
}

float reconstruct_in_front(vec4 b, vec4 b_extra, float z) {
  float raw[8] = float[8](b.x, b.y, b.z, b.w, b_extra.x, b_extra.y, b_extra.z, b_extra.w);
  float m[9];
  m[0] = 1.0;
  for (int k = 1; k <= 2 * MOMENT_PAIRS; ++k) {
    float uniform_moment = (k % 2 == 1) ? 0.0 : 1.0 / float(k + 1);  // of U[-1, 1]
    m[k] = (1.0 - MOMENT_BIAS) * raw[k - 1] + MOMENT_BIAS * uniform_moment;
  }
  float L[25], D[5];
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < i; ++j) {
      float s = m[i + j];
      for (int k = 0; k < j; ++k) s -= L[i * 5 + k] * L[j * 5 + k] * D[k];
      L[i * 5 + j] = s / D[j];
    }
    float d = m[2 * i];
    for (int k = 0; k < i; ++k) d -= L[i * 5 + k] * L[i * 5 + k] * D[k];
    if (!(d > 0.0)) return MOMENT_OVERESTIMATION;
    D[i] = d;
  }
  // c = L^-T D^-1 y with y = L^-1 e(z).
  float y[5];
  float kzz = kernel_at(L, D, z, y);
  float c[5];
  for (int i = S - 1; i >= 0; --i) {
    float s = y[i] / D[i];
    for (int j = i + 1; j < S; ++j) s -= L[j * 5 + i] * c[j];
    c[i] = s;
  }
  for (int i = S; i < 5; ++i) c[i] = 0.0;
  float roots[4];
  polynomial_roots(c, roots);
  float in_front = MOMENT_OVERESTIMATION / kzz;
  for (int i = 0; i < MOMENT_PAIRS; ++i)
    if (roots[i] < z) in_front += 1.0 / kernel_at(L, D, roots[i], y);
  return in_front;
}
#else
// Trigonometric moments: T = L D L^H for the Hermitian Toeplitz matrix of the biased moments;
// the kernel polynomial kappa = T^-1 conj(e(u)) at u = exp(i phase) has the other support
// points as roots on the unit circle (two: the quadratic formula; more: Durand-Kerner), each
// weighted by 1 / K(v, v).
const int S = MOMENT_PAIRS + 1;

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 cconj(vec2 a) { return vec2(a.x, -a.y); }
vec2 cdiv(vec2 a, vec2 b) { return cmul(a, cconj(b)) / dot(b, b); }

float trigonometric_kernel(vec2 L[25], float D[5], vec2 v, out vec2 y[5]) {
  vec2 power = vec2(1.0, 0.0);
  float k = 0.0;
  for (int i = 0; i < S; ++i) {
    vec2 s = cconj(power);
    for (int j = 0; j < i; ++j) s -= cmul(L[i * 5 + j], y[j]);
    y[i] = s;
    k += dot(s, s) / D[i];
    power = cmul(power, v);
  }
  return k;
}

float reconstruct_in_front(vec4 b, vec4 b_extra, float z) {
  vec2 c[5];
  c[0] = vec2(1.0, 0.0);
  c[1] = (1.0 - MOMENT_BIAS) * b.xy;
  c[2] = (1.0 - MOMENT_BIAS) * b.zw;
  c[3] = (1.0 - MOMENT_BIAS) * b_extra.xy;
  c[4] = (1.0 - MOMENT_BIAS) * b_extra.zw;
  vec2 L[25];
  float D[5];
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < i; ++j) {
      vec2 s = cconj(c[i - j]);  // T[i][j], i > j
      for (int k = 0; k < j; ++k) s -= cmul(L[i * 5 + k], cconj(L[j * 5 + k])) * D[k];
      L[i * 5 + j] = s / D[j];
    }
    float d = 1.0;
    for (int k = 0; k < i; ++k) d -= dot(L[i * 5 + k], L[i * 5 + k]) * D[k];
    if (!(d > 0.0)) return MOMENT_OVERESTIMATION;
    D[i] = d;
  }
  float phi = phase_of(z);
  vec2 y[5], kappa[5];
  float kuu = trigonometric_kernel(L, D, vec2(cos(phi), sin(phi)), y);
  for (int i = S - 1; i >= 0; --i) {
    vec2 s = y[i] / D[i];
    for (int j = i + 1; j < S; ++j) s -= cmul(cconj(L[j * 5 + i]), kappa[j]);
    kappa[i] = s;
  }
  vec2 roots[4];
#if MOMENT_COUNT == 4
  // Two roots: the quadratic formula with a complex square root.
  vec2 disc = cmul(kappa[1], kappa[1]) - 4.0 * cmul(kappa[2], kappa[0]);
  float len = length(disc);
  vec2 root = vec2(sqrt(max(0.5 * (len + disc.x), 0.0)), (disc.y < 0.0 ? -1.0 : 1.0) * sqrt(max(0.5 * (len - disc.x), 0.0)));
  roots[0] = cdiv(-kappa[1] + root, 2.0 * kappa[2]);
  roots[1] = cdiv(-kappa[1] - root, 2.0 * kappa[2]);
#else
  for (int i = 0; i < MOMENT_PAIRS; ++i) {
    float angle = 0.4 + 2.0 * PI * float(i) / float(MOMENT_PAIRS);
    roots[i] = vec2(cos(angle), sin(angle));
  }
  for (int iter = 0; iter < 24; ++iter) {
    for (int i = 0; i < MOMENT_PAIRS; ++i) {
      vec2 value = vec2(0.0), den = vec2(1.0, 0.0);
      for (int k = MOMENT_PAIRS; k >= 0; --k) value = cmul(value, roots[i]) + cdiv(kappa[k], kappa[MOMENT_PAIRS]);
      for (int j = 0; j < MOMENT_PAIRS; ++j)
        if (j != i) den = cmul(den, roots[i] - roots[j]);
      roots[i] -= cdiv(value, den);
    }
  }
#endif
  float in_front = MOMENT_OVERESTIMATION / kuu;
  for (int i = 0; i < MOMENT_PAIRS; ++i) {
    vec2 v = normalize(roots[i]);
    if (atan(v.y, v.x) < phi) in_front += 1.0 / trigonometric_kernel(L, D, v, y);
  }
  return in_front;
}
#endif

// Transmittance of everything in front of depth z, from the summed moments.
float transmittance_at(float b0, vec4 b, vec4 b_extra, float z) {
  if (!(b0 > 0.0)) return 1.0;
  return exp(-b0 * clamp(reconstruct_in_front(b / b0, b_extra / b0, z), 0.0, 1.0));
}
