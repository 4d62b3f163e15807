#version 450 core
// Exact transparency by depth peeling: each pass keeps, per pixel, the nearest transparent
// fragment behind the previous pass's layer (the depth test picks the nearest of those left).
#define EXACT_INPUTS 1  // exact mode: opacity inputs from the triangle's corners
#include "shading.glsl"
#include "pulse.glsl"
#include "volumetric.glsl"

uniform sampler2D u_previous_depth;  // the last peeled layer's depth (0: none yet)
uniform sampler2D u_opaque_depth;    // fragments behind opaque surfaces are hidden

layout(location = 0) out vec4 out_layer;  // premultiplied

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float z = fragment_depth();
  if (!begin_exact_fragment(z)) discard;
  load_exact_inputs();
  if (z <= texelFetch(u_previous_depth, px, 0).r || z >= texelFetch(u_opaque_depth, px, 0).r) discard;
  vec3 ray = view_ray();
  float alpha = fragment_alpha(ray);
  if (alpha < 0.0) discard;
  out_layer = vec4(fragment_color(ray) * alpha, alpha);
}
