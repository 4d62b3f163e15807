#pragma once
// Cross-sectional glyphs (geometric-flow paper §3.2-3.3): closed 2D polygons in the plane
// orthogonal to a line (coordinates y, z), each vertex flat or smooth, and the glyph transfer
// function that morphs between glyphs placed at attribute values in [0,1].
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace fc {

// Flat vertices use the normals of their two edges (and are duplicated at extrusion); smooth
// ones the average of both edge normals (§3.3).
enum class VertexKind : unsigned char { Smooth, Flat };

struct Glyph {
  std::vector<glm::vec2> points;  // either orientation (extrusion orients them); first point not repeated
  std::vector<VertexKind> kinds;  // one per point
  bool operator==(const Glyph&) const = default;
};

// Built-in shapes with `n` vertices, centred on the line, unit size (radius 1 or half-width 1).
Glyph make_circle(int n);
Glyph make_ellipse(int n, float a, float b);
Glyph make_triangle(int n);  // n >= 3: corners flat, extra vertices spread along the edges
Glyph make_quad(int n);      // n >= 4
Glyph make_star(int n, float inner = 0.5f);  // n even, alternating outer and inner radius
// The streamribbon: a flat strip of width 2 along y and (almost) no thickness, resampled to n
// vertices (n even) so it morphs with any n-vertex glyph; only its two edge vertices, (1, 0)
// (vertex 0) and (-1, 0) (vertex n/2), are flat (§5.1, Fig. 10).
Glyph make_ribbon(int n, float thickness = 1e-3f);

// Twice the signed area (positive when counter-clockwise).
float signed_area2(const Glyph& g);
// Radius of the smallest origin-centred circle holding the glyph (the traveled-distance tables'
// bounding circle).
float bounding_radius(const Glyph& g);

// Throws std::invalid_argument: fewer than 3 vertices, flags not matching points, non-finite
// coordinates, zero area, or two edges that cross (a self-intersecting polygon).
void validate(const Glyph& g);

// Vertex-wise linear interpolation with fixed correspondences; a vertex is flat when it is flat
// in either glyph (§3.3). Both glyphs must have the same vertex count.
Glyph morph(const Glyph& a, const Glyph& b, float u);

enum class MorphMode {
  Continuous,  // each line vertex interpolates by its own attribute value
  Instant,     // one global value picks the shape for every line
  Threshold,   // hard switch between neighbouring glyphs at each stop's value
};

struct GlyphStop {
  float value = 0.f;  // attribute value in [0,1]
  Glyph glyph;
  bool operator==(const GlyphStop&) const = default;
};

struct GlyphTransferFunction {
  std::vector<GlyphStop> stops;  // increasing values
  MorphMode mode = MorphMode::Continuous;
  float instant = 0.f;  // MorphMode::Instant: the value used for every vertex
  bool operator==(const GlyphTransferFunction&) const = default;
};

// Throws std::invalid_argument naming the stop: no stops, values outside [0,1] or not
// increasing, invalid glyphs, or stops with different vertex counts.
void validate(const GlyphTransferFunction& tf);

// Where value x falls: between stops `lower` and `lower + 1` at fraction `u` (u = 0 and lower =
// last stop beyond the ends). Threshold mode rounds u to 0 below the upper stop's value.
struct MorphPoint {
  int lower = 0;
  float u = 0.f;
};
MorphPoint locate(const GlyphTransferFunction& tf, float x);
// The glyph for attribute value x (the instant value in Instant mode).
Glyph glyph_at(const GlyphTransferFunction& tf, float x);

}  // namespace fc
