#version 450 core
// The implicit flow volume ray-marched (implicit-flow-volumes paper §5; the modern form of its
// view-aligned slices), composited front to back and written premultiplied: over the opaque
// image (the rays end at the opaque depth), or, with exact transparency, the stretch between
// two peeled layers (u_segment: behind the previous layer, up to the current one), put "under"
// what is accumulated.
#include "volume_sample.glsl"

uniform sampler2D u_opaque_depth;
uniform bool u_segment;
uniform sampler2D u_previous_depth;  // 0: no layer peeled yet
uniform sampler2D u_layer_depth;     // 1: no layer here

layout(location = 0) out vec4 out_color;

void main() {
  VolumeRay r = volume_ray(gl_FragCoord.xy);
  ivec2 px = ivec2(gl_FragCoord.xy);
  float ta = r.t0, tb = r.t1;
  float depth = texelFetch(u_opaque_depth, px, 0).r;
  if (u_segment) depth = min(depth, texelFetch(u_layer_depth, px, 0).r);
  if (depth < 1.0) tb = min(tb, ray_distance(r, gl_FragCoord.xy, depth));
  if (u_segment) {
    float previous = texelFetch(u_previous_depth, px, 0).r;
    if (previous > 0.0) ta = max(ta, ray_distance(r, gl_FragCoord.xy, previous));
  }
  if (!(tb > ta)) discard;
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  vec2 k = sample_range(r, ta, tb);
  for (float i = k.x; i <= k.y && i - k.x < 4096.0; i += 1.0) {
    float t = sample_distance(r, i);
    vec4 paint = volume_paint(r, r.o + t * r.d, r.width + r.spread * t);
    if (paint.a <= 0.0) continue;
    float a = step_alpha(paint.a);
    color += (1.0 - alpha) * a * paint.rgb;
    alpha += (1.0 - alpha) * a;
    if (alpha > 0.995) break;
  }
  if (alpha <= 0.0) discard;
  out_color = vec4(color, alpha);
}
