#version 450 core
// MBOIT pass 1: each transparent fragment adds its absorbance moments (additive blending into
// an R32F and an RGBA32F target).
#include "shading.glsl"
#include "volumetric.glsl"
#include "moment_oit.glsl"

layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_b;

void main() {
  float alpha = fragment_alpha(view_ray());
  if (alpha <= 0.0) discard;
  float a = absorbance_of(alpha);
  float z = 2.0 * gl_FragCoord.z - 1.0;
  out_b0 = a;
  out_b = moments_of(z, a);
}
