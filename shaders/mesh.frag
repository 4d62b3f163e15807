#version 450 core
// Opaque shading of extruded meshes; the base colour comes from the transfer function texture.
#include "shading.glsl"

in vec3 v_world;
in vec3 v_normal;
in float v_value;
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

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal;  // facing the viewer, for the outline pass

void main() {
  if (cut_off(v_world, u_eye, u_view_dir)) discard;
  vec3 n = normalize(v_normal);
  vec3 v = u_orthographic ? -u_view_dir : normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;  // two-sided (ribbons, caps seen from inside)
  vec3 base = texture(u_transfer, color_input(v_value, v_world, u_eye, u_view_dir, u_orthographic)).rgb;
  out_color = vec4(occluded(shade_surface(n, v, v_world, base, u_roughness), OCCLUSION), 1.0);
  out_normal = vec4(n, 1.0);
}
