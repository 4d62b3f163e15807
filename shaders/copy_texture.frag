#version 450 core
// Writes a texture to the target unchanged (blending and the colour mask decide how it
// combines); u_source_offset maps target pixels to source pixels (a viewport, a guard band).
uniform sampler2D u_source;
uniform ivec2 u_source_offset;
layout(location = 0) out vec4 out_color;
void main() { out_color = texelFetch(u_source, ivec2(gl_FragCoord.xy) + u_source_offset, 0); }
