#version 450 core
// Writes a texture to the target unchanged (blending decides how it combines).
uniform sampler2D u_source;
layout(location = 0) out vec4 out_color;
void main() { out_color = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0); }
