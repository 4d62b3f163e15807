#version 450 core
// The operator console's panel in the room (world coordinates of its four corners: bottom
// left, bottom right, top right, top left), a strip of two triangles.
uniform mat4 u_view_projection;
uniform vec3 u_corners[4];
out vec2 v_uv;
void main() {
  const int corner[4] = int[4](0, 1, 3, 2);  // strip order
  const vec2 uv[4] = vec2[4](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 1));  // GL rows: the GUI's bottom first
  int c = corner[gl_VertexID];
  v_uv = uv[c];
  gl_Position = u_view_projection * vec4(u_corners[c], 1.0);
}
