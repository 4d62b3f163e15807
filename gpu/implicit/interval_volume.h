#pragma once
// Interval volumes, stream surfaces and time surfaces of an implicit flow (implicit-flow-volumes
// paper §4, §6): a scalar Phi(f, u, v, t) per sample, and on the grid's tetrahedral split (six
// tetrahedra per cell around its main diagonal, conforming across cells) the iso-surfaces of Phi
// (stream surfaces: Phi is constant along the flow) and of t (time surfaces) by marching
// tetrahedra, and the interval volume lo <= Phi <= hi as tetrahedra. Tetrahedra with a sample
// that did not end on Phi's surface are left out.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/implicit_params.h"
#include "core/implicit_volume.h"
#include "core/inflow_texture.h"
#include "core/mesh.h"

namespace fc {

// Phi per sample; NaN where the sample did not end on Phi's surface. `texture`: that surface's
// inflow texture (PhiKind::Texture only; its grey level is the mean of r, g, b times opacity).
std::vector<float> implicit_scalar(const ImplicitVolume& volume, const ImplicitScalar& phi, const InflowTexture* texture = nullptr);

// The coordinate along a stream surface's contour on the inflow surface, for stripes (§6.2.1):
// the angle about a disc's centre in turns, the position along a stripe (v for stripes of u).
float contour_coordinate(const ImplicitScalar& phi, float u, float v);

// The iso-surface `field` = `value` as a mesh of one ring per vertex (the renderer's surface
// path): normals towards larger values, ring_t and ring_color the advection time over
// `time_scale` (what the colour map shows), ring_value the contour coordinate (stream
// surfaces) or the time; per-ring arc length the contour coordinate too (the stripes' texture
// coordinate). Vertices on a grid edge are shared.
Mesh iso_surface(const ImplicitVolume& volume, const std::vector<float>& field, float value, const ImplicitScalar& phi, float time_scale);

struct Tetrahedra {
  std::vector<glm::vec3> positions;  // four per tetrahedron
  double volume() const;
};
// The part of the grid where lo <= field <= hi (exact for a field linear in each tetrahedron).
Tetrahedra interval_tetrahedra(const ImplicitVolume& volume, const std::vector<float>& field, float lo, float hi);

// Every surface the parameters' interval asks for, in order: Phi = lo and Phi = hi (when lo <
// hi), the other iso-values of Phi, then the time surfaces (of the samples inside the interval,
// or of Phi's surface without one); and the interval volume's size.
// `texture` is the inflow texture of Phi's surface, for a texture Phi (made by the master, which
// reads image files). Throws std::invalid_argument without an interval, or for a texture Phi
// without its texture.
struct ImplicitSurfaces {
  std::vector<Mesh> meshes;
  double interval_volume = 0.0;
};
ImplicitSurfaces implicit_surfaces(const ImplicitVolume& volume, const ImplicitParams& params, const InflowTexture* texture = nullptr);

// The meshes as one (rings renumbered), for files.
Mesh merged_meshes(const std::vector<Mesh>& meshes);

}  // namespace fc
