#pragma once
// One LineSurface of a Scene on the GPU: the line vertices and segment starts the strip
// shader expands (shaders/line.vert), the texture-encoded shading model, and the material's
// transfer functions. Made once per scene version.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/scene.h"
#include "renderer/draw_runs.h"
#include "renderer/gl/gl_object.h"
#include "renderer/material_textures.h"

namespace fc {

// Segments per chunk for culling: 512 segments of dense lines span a few lines' stretches.
inline constexpr std::uint32_t kSegmentsPerChunk = 512;

// A run of segments and the box of their line vertices.
struct SegmentChunk {
  std::uint32_t first = 0, count = 0;
  glm::vec3 lo{0.f}, hi{0.f};
};

struct LineBuffers {
  GlVertexArray vao, halo_vao;  // no attributes: the strips are made from gl_VertexID; corner indices
  GlBuffer vertices, segments, corners, halo_corners;
  GlTexture shading;  // RG32F, (ambient + diffuse, specular) over (L.T, V.T)
  MaterialTextures textures;
  std::size_t segment_count = 0;
  Material material;
  LineStyle style;
  bool has_halo() const { return style.halo != HaloMode::None; }
  std::vector<SegmentChunk> chunks;  // made at upload, in segment order
  // The runs of corner indices the current view draws (cull_to): the lines', and their halos'
  // (wider, so kept where a line's are not); every segment until culled.
  mutable DrawRuns line_runs, halo_runs, halo_strip_runs;
  mutable std::vector<std::pair<float, std::uint32_t>> kept_;  // cull_to's chunks, by distance
  std::size_t visible_segments() const { return line_runs.indices / 6; }

  static LineBuffers upload(const LineSurface& lines);
  // Another material and style for the same lines (a style edit): the transfer-function and
  // shading textures, and the halo strips' corners the first time a halo is drawn.
  void set_look(const Material& material, const LineStyle& style);

  // Sets the line's uniforms on `program` (current) and draws its strips: the line itself, or
  // its halo (wider by the halo ratio, `halo_depth` behind; its colour is the halo colour, or
  // `background` for opaque halos). `scene_radius` scales the halo depth. A halo is one strip
  // whose inside the shader discards, or with `exact` (renderer/view.h View::exact) the two
  // strips beside the line, whose inner edges are geometry: a wall's tile and the whole wall
  // then cover the same pixels with it (the discard tests an interpolated value).
  void draw(GLuint program, bool halo, float scene_radius, const glm::vec4& background, bool exact = false) const;
  // Keeps the chunks whose strips can reach the part of the image `view_projection` maps to
  // `ndc` = (x0, x1, y0, y1): their boxes against its side planes, widened by how far a strip
  // reaches from its line (three half widths: a mitre of two, a cap of one), in pixels
  // (`ndc_per_pixel`) or, for world widths, in world units.
  // `front_to_back`: the runs ordered by their chunks' distance, nearest first (opaque lines;
  // the halos' always).
  void cull_to(const glm::mat4& view_projection, const glm::vec4& ndc, const glm::vec2& ndc_per_pixel, bool front_to_back = false) const;
};

}  // namespace fc
