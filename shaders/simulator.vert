#version 450 core
// The desktop simulator's outside view: screen quads textured with their channels' images,
// and lines (screen edges, the head marker) in a flat colour.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;
uniform mat4 u_view_projection;
out vec2 v_uv;
void main() {
  v_uv = in_uv;
  gl_Position = u_view_projection * vec4(in_position, 1.0);
}
