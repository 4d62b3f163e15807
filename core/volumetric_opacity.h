#pragma once
// Opacity along volumetric cross sections (geometric-flow paper §4.2), the fragment-side math
// as plain functions so the CPU tests check exactly what the renderer's shader does (the GLSL
// in shaders/ mirrors these line by line).
//
// A view ray through a thin extruded line is treated as straight over the tube: projected into
// the glyph plane (orthogonal to the tube), it enters and leaves the glyph's bounding circle at
// angles psi_in, psi_out (atan2(z, y)); the traveled-distance table gives the in-plane distance
// inside the glyph, divided by the sine of the angle between ray and tube (1/sin clamped to 5),
// and Beer's law turns distance into opacity.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

inline constexpr float kMaxInvSin = 5.f;  // §4.2: "we clamp the reciprocal of the sine above by 5"

struct GlyphPlaneRay {
  bool hit = false;      // false when the projected ray misses the bounding circle
  float psi_in = 0.f;    // entry angle on the bounding circle, atan2(z, y), in [-pi, pi]
  float psi_out = 0.f;   // exit angle
  float inv_sin = 1.f;   // 1 / sin(angle between ray and tube), clamped to kMaxInvSin
};

// The view ray (unit `ray_dir`) through `point`, in the glyph plane of the line at `center` with
// unit tangent, normal (glyph y) and binormal (glyph z); `scale` is the glyph's world size (the
// radius), `radius` the bounding circle in glyph units.
FC_HOST_DEVICE inline GlyphPlaneRay glyph_plane_ray(glm::vec3 point, glm::vec3 ray_dir, glm::vec3 center,
                                                    glm::vec3 tangent, glm::vec3 normal, glm::vec3 binormal,
                                                    float scale, float radius) {
  GlyphPlaneRay r;
  const glm::vec3 across = ray_dir - glm::dot(ray_dir, tangent) * tangent;
  const float sin_angle = glm::length(across);
  r.inv_sin = sin_angle > 1.f / kMaxInvSin ? 1.f / sin_angle : kMaxInvSin;
  if (!(sin_angle > 0.f)) return r;  // along the tube: no in-plane ray
  const glm::vec3 rel = (point - center) / scale;
  const glm::vec2 o(glm::dot(rel, normal), glm::dot(rel, binormal));
  const glm::vec2 d = glm::normalize(glm::vec2(glm::dot(across, normal), glm::dot(across, binormal)));
  const float b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
  const float disc = b * b - c;
  if (!(disc > 0.f)) return r;
  const float s = std::sqrt(disc);
  const glm::vec2 in = o + (-b - s) * d, out = o + (-b + s) * d;
  r.hit = true;
  r.psi_in = std::atan2(in.y, in.x);
  r.psi_out = std::atan2(out.y, out.x);
  return r;
}

// The distance traveled through the tube from the in-plane table distance (glyph units).
FC_HOST_DEVICE inline float traveled_distance(float in_plane, float scale, float inv_sin) {
  return in_plane * scale * inv_sin;
}

// Beer's law: alpha = 1 - exp(-sigma d).
FC_HOST_DEVICE inline float beer_opacity(float sigma, float distance) { return 1.f - std::exp(-sigma * distance); }

}  // namespace fc
