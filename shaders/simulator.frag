#version 450 core
uniform sampler2D u_image;
uniform bool u_textured;
uniform vec4 u_color;
in vec2 v_uv;
layout(location = 0) out vec4 out_color;
void main() { out_color = u_textured ? vec4(texture(u_image, v_uv).rgb, 1.0) : u_color; }
