#pragma once
// A Scene: the immutable, versioned bundle of everything a renderer draws. The master builds
// one per change of its inputs and gives it a new version; renderers upload a scene once per
// version and draw it every frame (DESIGN.md). Surfaces are extruded meshes, each with the
// material that says how it is shaded and whether it is opaque or transparent.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/colormap.h"
#include "core/distance_table.h"
#include "core/illuminated_lines.h"
#include "core/implicit_volume.h"
#include "core/inflow_texture.h"
#include "core/mesh.h"
#include "core/value_range.h"
#include "core/volume_look.h"

namespace fc {

struct Material {
  std::string colormap = "viridis";   // transfer function over the ring value
  // A colour map of its own instead of the named one (an imported ParaView preset): x, r, g, b
  // quadruples, x rising over [0, 1], colours in sRGB, interpolated in `colormap_space`.
  std::vector<float> colormap_points;
  ColormapSpace colormap_space = ColormapSpace::Rgb;
  std::optional<glm::vec3> color;     // a constant colour instead of the transfer function
  float roughness = 0.45f;            // GGX
  // Opaque surfaces write depth and occlude everything behind them; transparent ones are
  // composited with the view's transparency technique.
  bool transparent = false;
  // Opacity of a transparent surface: volumetric (§4.2) with absorption sigma per world unit
  // (needs the surface's distance table), or the constant alpha when sigma is 0; times the
  // transfer-function opacity over the value (evenly spaced over [0, 1], at least 2 entries;
  // empty: 1) and the longitudinal kernel stored per ring.
  float sigma = 0.f;
  float alpha = 1.f;
  std::vector<float> opacity_map;
  // Line AO (the mesh's ring_occlusion, blended by view direction) darkens the shading by
  // this share: 0 ignores it.
  float ao_strength = 1.f;
  // Density peeling (dense-lines paper §6): transparent opacity as a function of the line AO
  // (evenly spaced over occlusion 0..1, at least 2 entries; empty: 1), so lines deep in dense
  // bundles fade and the outer layers remain.
  std::vector<float> ao_opacity_map;
  // Stripes on an implicit flow's stream surfaces (implicit-flow-volumes paper §6.2.1): dark
  // lines across the contour coordinate (the mesh's per-ring arc length), `stripes` of them
  // (a power of two) at the finest level of a square wave whose coarser mip levels halve the
  // count instead of averaging, so streamlines appear as one zooms in; and `time_stripes`
  // across the advection time (the ring colour), moving with the animation phase (§6.2.2).
  // 0: none. `stripe_width`: a stripe's share of its period.
  int stripes = 0, time_stripes = 0;
  float stripe_width = 0.15f;
  // The window of the normalized colour value (0 and 1 at its attribute's min and max) that
  // the colour map and the opacity over the value span (core/value_range.h): {0, 1} maps the
  // whole range. Illuminated lines read their opacity attribute through opacity_window.
  glm::vec2 value_window{0.f, 1.f};
  glm::vec2 opacity_window{0.f, 1.f};
  bool operator==(const Material&) const = default;
};

// World-space point lights (physically based: intensity over squared distance) and the
// headlight, a light at each channel's eye. Headlight only by default.
struct PointLight {
  glm::vec3 position{0.f};
  glm::vec3 color{1.f};
  float intensity = 1.f;
  bool operator==(const PointLight&) const = default;
};
struct Lighting {
  std::vector<PointLight> lights;  // at most kMaxPointLights
  bool headlight = true;
  bool operator==(const Lighting&) const = default;
};
inline constexpr int kMaxPointLights = 8;

struct Surface {
  Mesh mesh;
  DistanceTable distance_table;  // empty unless the material is volumetric
  Material material;
  bool operator==(const Surface&) const = default;
};

// Illuminated lines (core/illuminated_lines.h) with their material: the colour transfer
// function reads color_value, the opacity map opacity_value; roughness and sigma do not apply.
struct LineSurface {
  LineGeometry lines;
  Material material;
  LineStyle style;
  bool operator==(const LineSurface&) const = default;
};

struct Bounds {
  glm::vec3 lo{0.f}, hi{0.f};
  bool empty = true;
  void add(const glm::vec3& p);
  glm::vec3 center() const { return 0.5f * (lo + hi); }
  float radius() const;  // of the bounding sphere around center()
  bool operator==(const Bounds&) const = default;
};

struct Scene {
  std::uint64_t version = 0;
  std::vector<Surface> surfaces;
  std::vector<LineSurface> lines;
  Lighting lighting;
  // The data's domain (the field's box, or the bounds of every line read), which the view is
  // framed by: it stays when filters, seeds or glyphs change what is drawn. Empty: the
  // geometry's bounds.
  Bounds domain;
  // The last `flow_surfaces` surfaces are an implicit flow's stream and time surfaces (the
  // implicit-flow-volumes paper §6), drawn with a material of their own; the ones before are
  // the lines' (the context, then the focus).
  std::uint32_t flow_surfaces = 0;
  // The implicit flow volume itself (implicit-flow-volumes paper §3), ray-marched by the
  // renderer with the style's inflow textures (§5); none without one.
  std::optional<ImplicitVolume> implicit;
  // The look it was built with, as its surfaces' materials are (a style replaces them).
  std::vector<SurfaceInflow> inflow;
  VolumeLook volume_look;
  // The attributes the lines' geometry (surfaces or line surfaces before the flow surfaces)
  // is coloured by, and for illuminated lines made transparent by, with the ranges their
  // values span in this scene: what a style's value windows and the colour legend are made of.
  ValueRange color_range, opacity_range;
  bool operator==(const Scene&) const = default;
};

Bounds bounds_of(const Mesh& mesh);
// Of every surface and line and an implicit volume's box; or of the transparent (or the
// opaque) surfaces and lines only.
Bounds bounds_of(const Scene& scene);
Bounds bounds_of(const Scene& scene, bool transparent);

// What the view is framed by: the domain, else the geometry's bounds.
Bounds framing_bounds(const Scene& scene);

// Triangles drawn: the surfaces' and two per line segment (illuminated lines are strips).
std::size_t triangle_count(const Scene& scene);

// Throws std::invalid_argument naming the surface and what is wrong (mesh, table, material).
void validate(const Scene& scene);
// The material checks of validate, `at` starting the message: a surface's (a volumetric one
// needs a distance table), and a line surface's with its style.
void validate_surface_material(const Material& material, bool has_distance_table, const std::string& at);
void validate_line_look(const Material& material, const LineStyle& style, const std::string& at);

// A scene of one surface.
Scene single_surface_scene(Mesh mesh, Material material = {}, DistanceTable table = {}, std::uint64_t version = 1);

}  // namespace fc
