#version 450 core
// MBOIT pass 1 for the implicit flow volume: every sample of the march adds its absorbance
// moments, as a transparent fragment does (shaders/mboit_moments.frag), so the volume and the
// transparent geometry are composited in one order-independent sum. The absorbance of a sample
// is density x opacity x step exactly: -ln of the step's transmittance.
const float PI = 3.14159265358979;
#include "volume_sample.glsl"
#include "moment_oit.glsl"

uniform sampler2D u_opaque_depth;

layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_b;
layout(location = 2) out vec4 out_b_extra;

void main() {
  VolumeRay r = volume_ray(gl_FragCoord.xy);
  float depth = texelFetch(u_opaque_depth, ivec2(gl_FragCoord.xy), 0).r;
  float tb = depth < 1.0 ? min(r.t1, ray_distance(r, gl_FragCoord.xy, depth)) : r.t1;
  if (!(tb > r.t0)) discard;
  float b0 = 0.0;
  vec4 b = vec4(0.0), b_extra = vec4(0.0);
  vec2 k = sample_range(r, r.t0, tb);
  for (float i = k.x; i <= k.y && i - k.x < 4096.0; i += 1.0) {
    float t = sample_distance(r, i);
    vec3 p = r.o + t * r.d;
    vec4 paint = volume_paint(r, p, r.width + r.spread * t);
    if (paint.a <= 0.0) continue;
    float absorbance = u_density * paint.a * u_step;
    vec4 mb, me;
    moments_of(moment_depth(eye_distance(p)), absorbance, mb, me);
    b0 += absorbance;
    b += mb;
    b_extra += me;
  }
  if (b0 <= 0.0) discard;
  out_b0 = b0;
  out_b = b;
  out_b_extra = b_extra;
}
