#version 450 core
// MBOIT pass 2 for the implicit flow volume: every sample adds its colour weighted by its
// opacity and the transmittance the moments reconstruct in front of it (shaders/mboit_resolve.frag).
const float PI = 3.14159265358979;
#include "volume_sample.glsl"
#include "moment_oit.glsl"

uniform sampler2D u_opaque_depth;
uniform sampler2D u_b0;
uniform sampler2D u_b;
uniform sampler2D u_b_extra;

layout(location = 0) out vec4 out_accum;

void main() {
  VolumeRay r = volume_ray(gl_FragCoord.xy);
  ivec2 px = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_opaque_depth, px, 0).r;
  float tb = depth < 1.0 ? min(r.t1, ray_distance(r, gl_FragCoord.xy, depth)) : r.t1;
  if (!(tb > r.t0)) discard;
  float b0 = texelFetch(u_b0, px, 0).r;
  vec4 b = texelFetch(u_b, px, 0);
  vec4 b_extra = MOMENT_COUNT > 4 ? texelFetch(u_b_extra, px, 0) : vec4(0.0);
  vec4 sum = vec4(0.0);
  vec2 k = sample_range(r, r.t0, tb);
  for (float i = k.x; i <= k.y && i - k.x < 4096.0; i += 1.0) {
    float t = sample_distance(r, i);
    vec3 p = r.o + t * r.d;
    vec4 paint = volume_paint(r, p, r.width + r.spread * t);
    if (paint.a <= 0.0) continue;
    float a = step_alpha(paint.a);
    float transmittance = transmittance_at(b0, b, b_extra, moment_depth(eye_distance(p)));
    sum += vec4(paint.rgb * a * transmittance, a * transmittance);
  }
  if (sum.a <= 0.0) discard;
  out_accum = sum;
}
