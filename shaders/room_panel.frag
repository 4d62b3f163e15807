#version 450 core
// The console's texture (sRGB, premultiplied) over the panel's own dark ground, in linear
// light like every other surface of the colour target. Opaque: it writes depth.
in vec2 v_uv;
uniform sampler2D u_gui;
layout(location = 0) out vec4 out_color;
vec3 to_linear(vec3 s) { return mix(s / 12.92, pow((s + 0.055) / 1.055, vec3(2.4)), greaterThan(s, vec3(0.04045))); }
void main() {
  vec4 g = texture(u_gui, v_uv);
  vec3 ground = vec3(0.04, 0.04, 0.05);
  vec3 srgb = g.rgb + (1.0 - g.a) * ground;
  out_color = vec4(to_linear(srgb), 1.0);
}
