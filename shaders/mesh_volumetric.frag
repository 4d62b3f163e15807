#version 450 core
// Transparent tubes blended "over" in draw order (premultiplied): the simple mode, and the
// reference for a single layer. MBOIT (mboit_*.frag) composites any number of layers.
#define EXACT_INPUTS 1  // exact mode: opacity inputs from the triangle's corners
#include "shading.glsl"
#include "pulse.glsl"
#include "volumetric.glsl"

// Depth writes are off in this pass: testing the opaque depth before shading changes nothing
// but the work (a fragment it discards writes nothing either way). Exact mode writes its depth.
#if !FC_EXACT
layout(early_fragment_tests) in;
#endif

layout(location = 0) out vec4 out_color;

void main() {
  if (!begin_exact_fragment(fragment_depth())) discard;
  load_exact_inputs();
  vec3 ray = view_ray();
  float alpha = fragment_alpha(ray);
  if (alpha < 0.0) discard;
  out_color = vec4(fragment_color(ray) * alpha, alpha);
}
