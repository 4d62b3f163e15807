// Exact mode (renderer/view.h View::exact): a fragment's point, depth and facing from its
// triangle's plane (triangle_planes.comp, by triangle: triangle_id()) and the pixel's place in the
// whole image alone, never from values the rasterizer interpolated (those round relative to
// the target's origin, which a wall's tile and the whole wall place differently), so both
// decide every fragment alike: the depth test, the outline pass, peeling. Needs u_eye,
// u_view_dir, u_orthographic.
#ifndef FC_EXACT
#define FC_EXACT 0
#endif
#if FC_EXACT
layout(std430, binding = 5) readonly buffer Planes { vec4 triangle_plane[]; };
uniform mat4 u_view_projection;
uniform mat4 u_inverse_view_projection;
uniform vec2 u_viewport_size;  // of the whole image, its guard band and clip margin included
uniform vec2 u_pixel_origin;   // where this target's pixel (0, 0) lies in it (whole pixels)
uniform bool u_cull_back;      // back faces give no fragments
uniform uint u_first_triangle; // the draw's first triangle: a view draws its chunks one by one

#include "facing.glsl"

// The fragment's triangle in the mesh (or in the triangles the view keeps of a chunk:
// front_faces.comp, whose planes and indices are then bound instead).
uint triangle_id() { return u_first_triangle + uint(gl_PrimitiveID); }

// The triangle's plane, its normal turned towards the eye; `front`: it was wound so.
vec4 exact_plane(out bool front) {
  vec4 p = triangle_plane[triangle_id()];
  front = plane_faces_eye(p);
  return front ? p : -p;
}

// The eye ray through this pixel's centre, where it meets the plane.
vec3 exact_point(vec4 plane) {
  vec2 pixel = gl_FragCoord.xy + u_pixel_origin;  // whole numbers + 0.5: exact
  vec2 ndc = pixel * (2.0 / u_viewport_size) - 1.0;
  vec4 far = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
  vec3 far_point = far.xyz / far.w;
  vec3 origin, direction;
  if (u_orthographic) {
    direction = u_view_dir;
    origin = far_point - direction * dot(far_point - u_eye, direction);
  } else {
    origin = u_eye;
    direction = far_point - u_eye;
  }
  float along = dot(plane.xyz, direction);
  float t = abs(along) > 1e-30 ? (plane.w - dot(plane.xyz, origin)) / along : 0.0;
  return origin + t * direction;
}

float exact_depth(vec3 p) {
  vec4 clip = u_view_projection * vec4(p, 1.0);
  return clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
}
#endif
