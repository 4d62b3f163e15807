#version 450 core
// The colour legend's quads (renderer/legend_layout.h), six vertices each, in whole pixels of
// the image the legend belongs to, moved into this target (a tile's window of that image).
struct LegendQuad {
  ivec4 rect;        // x0, y0, x1, y1 in image pixels from the bottom left
  ivec4 atlas_kind;  // a glyph's atlas texel (x, y), the kind (0 solid, 1 bar, 2 glyph)
  vec4 color;
};
layout(std430, binding = 0) readonly buffer Quads { LegendQuad quads[]; };
uniform ivec2 u_image_from_target;  // image pixel = target pixel + this
uniform vec2 u_target_size;
flat out int v_quad;
void main() {
  const ivec2 corners[6] = ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  v_quad = gl_VertexID / 6;
  ivec4 r = quads[v_quad].rect;
  ivec2 c = corners[gl_VertexID % 6];
  vec2 target = vec2(mix(r.xy, r.zw, c) - u_image_from_target);
  gl_Position = vec4(target / u_target_size * 2.0 - 1.0, 0.0, 1.0);
}
