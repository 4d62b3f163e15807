#version 450 core
// Silhouette and crease outlines in screen space (geometric-flow paper §4.1, [ND03]) from the
// opaque pass's normals and eye distances (the normal target's w; 0: background): a pixel is
// on an outline when, within `u_width` pixels, a neighbour is much farther or nearer (a depth
// discontinuity, relative to the pixel's own distance) or its normal turns by more than the
// crease angle. The outline is blended over
// the colour; flat interiors have neither, so they stay untouched.
uniform sampler2D u_normal;
uniform float u_width;          // pixels
uniform float u_depth_jump;     // relative depth difference that counts as a silhouette
uniform float u_crease_cos;     // cosine of the crease angle
uniform vec4 u_outline_color;

layout(location = 0) out vec4 out_color;

float view_distance(ivec2 px) {
  float d = texelFetch(u_normal, px, 0).w;
  return d > 0.0 ? d : 1e30;  // 0: the background
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_normal, 0);
  float z = view_distance(px);
  vec3 n = texelFetch(u_normal, px, 0).xyz;
  int r = int(ceil(u_width));
  float edge = 0.0;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx == 0 && dy == 0 || float(dx * dx + dy * dy) > u_width * u_width) continue;
      ivec2 q = clamp(px + ivec2(dx, dy), ivec2(0), size - 1);
      float zq = view_distance(q);
      // Only the nearer side of a depth jump draws the line, so it hugs the object.
      bool jump = zq > 1e29 ? z < 1e29 : (z < 1e29 && zq - z > u_depth_jump * z);
      bool crease = z < 1e29 && zq < 1e29 && dot(n, texelFetch(u_normal, q, 0).xyz) < u_crease_cos;
      if (jump || crease) edge = 1.0;
    }
  }
  if (edge == 0.0) discard;
  out_color = u_outline_color;
}
