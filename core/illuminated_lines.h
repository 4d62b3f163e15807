#pragma once
// Lines drawn as lines, not tubes: screen-aligned strips shaded from a texture (illuminated
// lines, texture-encoded Phong shading of Curington's illuminated-lines paper §4), with halos
// (§5; dense-lines paper §7) and everything the transfer functions read per vertex.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace fc {

// The Phong model of a line (illuminated-lines paper §4). A line has no normal, only the
// synthetic one in the plane of tangent and light that faces the light most, so everything
// depends on s = L.T and t = V.T alone:
//   diffuse  = (1 - s^2)^(diffuse_exponent / 2)   the cosine of that normal, to an extra power
//   specular = max(0, sqrt(1 - s^2) sqrt(1 - t^2) - s t)^shininess   (V.R)
// and the texture holds (ambient + diffuse_k diffuse, specular_k specular) over (s, t).
struct LineShading {
  float ambient = 0.12f;
  float diffuse = 0.75f;
  float diffuse_exponent = 2.f;
  float specular = 0.5f;
  float shininess = 32.f;
  int texture_size = 64;
  bool operator==(const LineShading&) const = default;
};

// The analytic value the texture samples: (ambient + diffuse term, specular term).
glm::vec2 line_shading(const LineShading& shading, float s, float t);
// texture_size^2 texels, s along x (fastest) and t along y; texel i holds s = (i + 0.5) / N * 2 - 1,
// so a lookup at u = (s + 1) / 2 with linear filtering interpolates between texel centres.
std::vector<glm::vec2> line_shading_texture(const LineShading& shading);
// Throws std::invalid_argument naming the value out of range.
void validate(const LineShading& shading);

enum class HaloMode { None, Invisible, Opaque, Colored };

struct LineStyle {
  float width = 2.f;         // pixels, or world units with world_width
  bool world_width = false;  // world units: scaled by depth like geometry (dense-lines §7)
  HaloMode halo = HaloMode::None;
  float halo_ratio = 2.5f;   // halo width over line width
  glm::vec3 halo_color{0.f};  // Colored halos; Opaque ones take the background colour
  float halo_depth = 0.02f;  // halos sit this share of the scene radius behind their line
  LineShading shading;
  bool operator==(const LineStyle&) const = default;
};

// Polylines with what the transfer functions read per vertex, already normalized to [0, 1]:
// the colour and the opacity attribute (they may differ), the arc length (pulses) and the six
// line-AO values (empty: none).
struct LineGeometry {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> offsets{0};  // line l is positions[offsets[l] .. offsets[l + 1])
  std::vector<float> color_value, opacity_value, arc_length;
  std::vector<std::array<float, 6>> occlusion;
  std::size_t line_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t segment_count() const;
  bool operator==(const LineGeometry&) const = default;
};
// Throws std::invalid_argument saying which array disagrees.
void validate(const LineGeometry& lines);

// Lines drawn as illuminated lines instead of extruded tubes: their style, and the vertex
// attributes the colour and the opacity transfer functions read.
struct LineDrawing {
  LineStyle style;
  std::string color_attribute, opacity_attribute;
  bool operator==(const LineDrawing&) const = default;
};

}  // namespace fc
