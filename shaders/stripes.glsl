// Stripes on an implicit flow's stream surfaces (core/scene.h Material::stripes, implicit-flow-
// volumes paper §6.2.1-6.2.2): streamlines across the contour coordinate from a square-wave
// texture whose coarser mip levels have half as many lines (not averaged: lines drop out as one
// zooms out, and come back in), and time lines across the advection time that move with the
// frame's phase.
uniform int u_stripes;
uniform int u_time_stripes;
uniform float u_stripe_width;
uniform float u_stripe_phase;
uniform sampler1D u_stripe_texture;

// Compiled in per material (renderer/passes.h draw_surfaces): 0 where it has no stripes.
#ifndef FC_STRIPES
#define FC_STRIPES 1
#endif

// How dark the stripes make this fragment: 0 none, 1 on a line.
float stripe_darkness(float contour, float time) {
  float dark = 0.0;
#if FC_STRIPES
  if (u_stripes > 0) dark = texture(u_stripe_texture, contour).r;
  if (u_time_stripes > 0) {
    float x = time * float(u_time_stripes) - u_stripe_phase;
    float w = max(fwidth(x), 1e-4);
    float d = fract(x);
    dark = max(dark, smoothstep(0.0, w, d) * (1.0 - smoothstep(u_stripe_width, u_stripe_width + w, d)));
  }
#endif
  return dark;
}

vec3 striped(vec3 base, float contour, float time) { return base * (1.0 - 0.85 * stripe_darkness(contour, time)); }
