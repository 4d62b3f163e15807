#version 450 core
// Opaque shading of extruded meshes; the base colour comes from the transfer function texture.
#include "shading.glsl"

in vec3 v_world;
in vec3 v_normal;
in float v_value;
in float v_contour;
flat in float v_facing;
#if FC_AO
in float v_occlusion;
#define OCCLUSION v_occlusion
#else
#define OCCLUSION 0.0
#endif

uniform vec3 u_eye;
uniform vec3 u_view_dir;      // orthographic views: the one viewing direction
uniform bool u_orthographic;
uniform sampler1D u_transfer;
uniform float u_roughness;
#include "exact_fragment.glsl"
#include "stripes.glsl"

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal;  // facing the viewer and the eye distance, for the outline pass

void main() {
#if FC_EXACT
  bool front;
  vec4 plane = exact_plane(front);
  if (u_cull_back && !front) discard;
  vec3 exact = exact_point(plane);
  gl_FragDepth = exact_depth(exact);
  if (cut_off(exact, u_eye, u_view_dir)) discard;
  float facing = front ? 1.0 : -1.0;
#else
  if (cut_off(v_world, u_eye, u_view_dir)) discard;
  float facing = v_facing;
#endif
  // Two-sided (ribbons, caps seen from inside), by the triangle's facing.
  vec3 n = facing * normalize(v_normal);
  vec3 v = u_orthographic ? -u_view_dir : normalize(u_eye - v_world);
  vec3 base = striped(texture(u_transfer, color_input(v_value, v_world, u_eye, u_view_dir, u_orthographic)).rgb, v_contour, v_value);
  out_color = vec4(occluded(shade_surface(n, v, v_world, base, u_roughness), OCCLUSION), 1.0);
#if FC_EXACT
  // The outline pass decides from the triangle's own plane: the face normal and the exact point.
  out_normal = vec4(plane.xyz, eye_distance(exact, u_eye, u_view_dir, u_orthographic));
#else
  out_normal = vec4(n, eye_distance(v_world, u_eye, u_view_dir, u_orthographic));
#endif
}
