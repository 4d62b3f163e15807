#pragma once
// One LineSurface of a Scene on the GPU: the line vertices and segment starts the strip
// shader expands (shaders/line.vert), the texture-encoded shading model, and the material's
// transfer functions. Made once per scene version.
#include <cstddef>

#include <glm/vec4.hpp>

#include "core/scene.h"
#include "renderer/gl/gl_object.h"
#include "renderer/material_textures.h"

namespace fc {

struct LineBuffers {
  GlVertexArray vao, halo_vao;  // no attributes: the strips are made from gl_VertexID; corner indices
  GlBuffer vertices, segments, corners, halo_corners;
  GlTexture shading;  // RG32F, (ambient + diffuse, specular) over (L.T, V.T)
  MaterialTextures textures;
  std::size_t segment_count = 0;
  Material material;
  LineStyle style;
  bool has_halo() const { return style.halo != HaloMode::None; }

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
};

}  // namespace fc
