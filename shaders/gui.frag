#version 450 core
// Blended in sRGB, as the GUI's colours are given (the target is not an sRGB framebuffer).
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 o_color;
void main() { o_color = v_color * texture(u_font, v_uv); }
