// Moment-based OIT with four power moments: mirrors core/moment_oit.{h,cpp} line by line.
const float MOMENT_BIAS = 5e-7;
const float MOMENT_OVERESTIMATION = 0.25;

float absorbance_of(float alpha) { return -log(max(1.0 - alpha, 1e-6)); }

vec4 moments_of(float z, float a) {
  float z2 = z * z;
  return a * vec4(z, z2, z2 * z, z2 * z2);
}

float mboit_weight(vec4 b, float x0, float x1, float x2) {
  float den = (x0 - x1) * (x0 - x2);
  return den != 0.0 ? (b.y - b.x * (x1 + x2) + x1 * x2) / den : 0.0;
}

float transmittance_at(float b0, vec4 bsum, float z) {
  if (!(b0 > 0.0)) return 1.0;
  vec4 b = (1.0 - MOMENT_BIAS) * (bsum / b0) + MOMENT_BIAS * vec4(0.0, 0.375, 0.0, 0.375);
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
  return exp(-b0 * clamp(in_front, 0.0, 1.0));
}
