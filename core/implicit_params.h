#pragma once
// The implicit flow's parameters (implicit-flow-volumes paper §3, §5.1): the sample grid, the
// termination (inflow) surfaces with their (u, v) parameterizations, and the bounds of the
// backward advection, which the paper leaves open. Plain data, read by host and device code.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/vector_int3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/inflow_texture.h"
#include "core/volume_look.h"

namespace fc {

enum class SurfaceKind : std::uint8_t { Face, Rectangle, Disc, Sphere, Cylinder };

// One termination surface. (u, v) on each kind, all in [0, 1]:
//   face of the field's box (0..5: x-, x+, y-, y+, z-, z+): the two other axes in x, y, z
//     order, normalized over the face (face x-: u from y, v from z);
//   rectangle (corner `origin`, edges `edge_u`, `edge_v`): the position along each edge;
//   disc (`centre`, `normal`, `radius`): planar, (0.5, 0.5) at the centre, across the diameter
//     along the basis disc_basis() gives;
//   sphere (`centre`, `radius`): u the longitude about z (0 at -x), v the polar angle from +z;
//   cylinder (axis from `centre` along `axis`, `radius`; open, no caps): u the angle about the
//     axis, v the position along it.
struct TerminationSurface {
  SurfaceKind kind = SurfaceKind::Face;
  std::uint8_t id = 0;    // f of the samples that end on it (0..254)
  std::uint8_t face = 0;  // Face
  glm::vec3 origin{0.f}, edge_u{0.f}, edge_v{0.f};  // Rectangle
  glm::vec3 centre{0.f}, normal{0.f, 0.f, 1.f}, axis{0.f, 0.f, 1.f};  // Disc, Sphere, Cylinder
  float radius = 0.f;
  bool operator==(const TerminationSurface&) const = default;
};

inline constexpr const char* kBoxFaceNames[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};

// The scalar Phi(f, u, v, t) of interval volumes (§6.1) on the samples that ended on one
// surface (the others are outside every interval): u, v or t themselves, a basis shape placed
// on the surface (a disc: its radius minus the distance from its centre in (u, v), positive
// inside; stripes: 0.5 + 0.5 cos(2 pi n u), or of v), or the grey level of its inflow texture.
enum class PhiKind : std::uint8_t { U, V, Time, Disc, Stripes, Texture };
inline constexpr const char* kPhiKindNames[] = {"u", "v", "t", "disc", "stripes", "texture"};

struct ImplicitScalar {
  PhiKind kind = PhiKind::U;
  std::uint8_t surface = 0;
  glm::vec2 centre{0.5f};  // Disc, in (u, v)
  float radius = 0.25f;    // Disc
  int stripes = 4;         // Stripes: periods across the surface
  bool along_v = false;    // Stripes: of v instead of u
  bool operator==(const ImplicitScalar&) const = default;
};

// Interval volumes, stream and time surfaces (§6): the interval [lo, hi] of Phi, whose boundary
// is the stream surfaces Phi = lo and Phi = hi; nested stream surfaces at more values of Phi; and
// time surfaces, iso-surfaces of the advection time.
struct IntervalSpec {
  ImplicitScalar phi;
  float lo = 0.f, hi = 0.f;  // lo < hi: the interval volume's two boundary surfaces
  std::vector<float> iso;    // more stream surfaces
  std::vector<float> times;  // time surfaces
  // Stripes (Material::stripes): streamlines on the stream surfaces (a power of two), time
  // lines on every surface, and their width.
  int stripes = 0, time_stripes = 0;
  float stripe_width = 0.15f;
  bool operator==(const IntervalSpec&) const = default;
};

// An opacity table over the advection time as a scene says it (core/volume_look.h OpacityTable):
// a built-in name or the values themselves.
struct OpacityTableSpec {
  std::string name = "puffs";
  std::vector<float> values;  // when not empty, instead of the name
  float period = 1.f, cycles = 1.f;
  bool operator==(const OpacityTableSpec&) const = default;
};

// The dual inflow texture (§5.3) as a scene says it: a built-in tileable pattern.
struct DetailSpec {
  std::string pattern = "grid";
  int size = 128, cells = 4;
  glm::vec4 colour{1.f, 1.f, 1.f, 1.f};
  glm::vec2 tiles{4.f, 4.f};
  DetailMode mode = DetailMode::Replace;
  std::optional<OpacityTableSpec> animation;
  bool operator==(const DetailSpec&) const = default;
};

// The scalars of the field itself whose time-weighted mean along each path a volume can hold
// (ImplicitParams::mean), named as the line attributes computed from the field are; any other
// name is a point array of the field's file.
inline constexpr const char* kPathMeanScalars[3] = {"velocity_magnitude", "vorticity_magnitude", "normalized_helicity"};
inline bool is_field_quantity(const std::string& name) {
  for (const char* n : kPathMeanScalars)
    if (name == n) return true;
  return false;
}

struct ImplicitParams {
  glm::ivec3 dims{0};            // the sample grid; 0: the field's own grid
  std::optional<std::array<float, 6>> box;  // a superimposed grid's box (lower, upper); default: the field's
  std::vector<TerminationSurface> surfaces;
  // Advection bounds. Steps are in cells of the field (its smallest spacing), RK45 as tracing.
  float step = 0.5f, min_step = 0.01f, max_step = 8.f, tolerance = 1e-3f;
  int max_steps = 4000;
  float max_time = 0.f;   // flow time; 0: 4 times the box diagonal over the field's mean speed
  float min_speed = 1e-6f;
  bool max_speed = false;  // also store the maximum speed along each path
  // Also store the time-weighted mean of a scalar along each path: one of the field's point
  // quantities (line attributes' names: velocity_magnitude, vorticity_magnitude,
  // normalized_helicity), or a one-component point array of the field's file (a density); on
  // the field's grid, interpolated trilinearly; "" for none.
  std::string mean;
  // The inflow textures, at most one per surface (not read by the advection: painting one
  // never recomputes the volume).
  std::vector<InflowSpec> inflow;
  std::optional<IntervalSpec> interval;
  // Drawing the volume: the opacity per unit length of fully opaque paint (0: none drawn).
  float density = 8.f;
  // Its animation (§5.2): an opacity table over the advection time moving with the phase, and
  // a release age sweeping from the first value to the second over each phase cycle.
  std::optional<OpacityTableSpec> animation;
  std::optional<glm::vec2> age;
  std::optional<DetailSpec> detail;
  bool operator==(const ImplicitParams&) const = default;
};

}  // namespace fc
