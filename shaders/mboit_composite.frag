#version 450 core
// MBOIT pass 3: the normalized transparent colour covers 1 - exp(-b0) of the pixel; the
// background shows through the rest.
uniform sampler2D u_b0;
uniform sampler2D u_accum;
uniform vec4 u_background;

layout(location = 0) out vec4 out_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float t_total = exp(-texelFetch(u_b0, px, 0).r);
  vec4 accum = texelFetch(u_accum, px, 0);
  vec3 transparent = accum.a > 0.0 ? accum.rgb / accum.a : vec3(0.0);
  out_color = vec4(transparent * (1.0 - t_total) + u_background.rgb * u_background.a * t_total,
                   (1.0 - t_total) + u_background.a * t_total);
}
