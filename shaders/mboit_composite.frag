#version 450 core
// MBOIT pass 3: the normalized transparent colour covers 1 - exp(-b0) of the pixel, written
// premultiplied so that blending puts it "over" the opaque image, which shows through the rest.
uniform sampler2D u_b0;
uniform sampler2D u_accum;

layout(location = 0) out vec4 out_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float coverage = 1.0 - exp(-texelFetch(u_b0, px, 0).r);
  vec4 accum = texelFetch(u_accum, px, 0);
  vec3 transparent = accum.a > 0.0 ? accum.rgb / accum.a : vec3(0.0);
  out_color = vec4(transparent * coverage, coverage);
}
