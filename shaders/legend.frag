#version 450 core
// Each pixel from its whole-pixel place in the legend's image, never from interpolated values,
// so a tile draws its part of the legend exactly as the whole image does.
struct LegendQuad {
  ivec4 rect;
  ivec4 atlas_kind;
  vec4 color;
};
layout(std430, binding = 0) readonly buffer Quads { LegendQuad quads[]; };
uniform ivec2 u_image_from_target;
uniform sampler1D u_transfer;  // the material's colour map
uniform sampler2D u_font;      // glyph coverage, rows from the top
flat in int v_quad;
out vec4 o_color;
void main() {
  LegendQuad q = quads[v_quad];
  ivec2 p = ivec2(gl_FragCoord.xy) + u_image_from_target;
  vec4 c = q.color;
  if (q.atlas_kind.z == 1) {  // the bar: the map from the bottom row's middle to the top row's
    c.rgb = texture(u_transfer, (float(p.y - q.rect.y) + 0.5) / float(q.rect.w - q.rect.y)).rgb;
  } else if (q.atlas_kind.z == 2) {
    c.a *= texelFetch(u_font, q.atlas_kind.xy + ivec2(p.x - q.rect.x, q.rect.w - 1 - p.y), 0).r;
  }
  o_color = c;
}
