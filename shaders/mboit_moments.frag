#version 450 core
// MBOIT pass 1: each transparent fragment adds its absorbance moments (additive blending into
// an R32F and one or two RGBA32F targets).
#define EXACT_INPUTS 1  // exact mode: opacity inputs from the triangle's corners
#include "shading.glsl"
#include "pulse.glsl"
#include "volumetric.glsl"
#include "moment_oit.glsl"

// Depth writes are off in this pass: testing the opaque depth before shading changes nothing
// but the work (a fragment it discards writes nothing either way). Exact mode writes its depth.
#if !FC_EXACT
layout(early_fragment_tests) in;
#endif

layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_b;
layout(location = 2) out vec4 out_b_extra;  // moments 5-8; unused with four

void main() {
  if (!begin_exact_fragment(fragment_depth())) discard;
  load_exact_inputs();
  float alpha = fragment_alpha(view_ray());
  if (alpha <= 0.0) discard;
  float a = absorbance_of(alpha);
  out_b0 = a;
  moments_of(moment_depth(moment_distance()), a, out_b, out_b_extra);
}
