#version 450 core
// MBOIT pass 2: each fragment's colour weighted by its alpha and the transmittance the moments
// reconstruct in front of it (additive into an RGBA32F target: rgb = sum c a T, a = sum a T).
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

uniform sampler2D u_b0;
uniform sampler2D u_b;
uniform sampler2D u_b_extra;

layout(location = 0) out vec4 out_accum;

void main() {
  if (!begin_exact_fragment(fragment_depth())) discard;
  load_exact_inputs();
  vec3 ray = view_ray();
  float alpha = fragment_alpha(ray);
  if (alpha <= 0.0) discard;
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 b_extra = MOMENT_COUNT > 4 ? texelFetch(u_b_extra, px, 0) : vec4(0.0);
  float t = transmittance_at(texelFetch(u_b0, px, 0).r, texelFetch(u_b, px, 0), b_extra, moment_depth(moment_distance()));
  out_accum = vec4(fragment_color(ray) * alpha * t, alpha * t);
}
