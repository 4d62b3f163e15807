#pragma once
// Draws a colour legend (renderer/legend_layout.h) over a frame's colour target, last: after
// every surface, line and volume, so nothing covers it. The font atlas is rasterized once per
// pixel size the legend needs; a font that cannot be read leaves the bar without text and is
// reported once on stderr.
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/vector_int2.hpp>
#include <glm/ext/vector_int4.hpp>

#include "renderer/font_atlas.h"
#include "renderer/frame_targets.h"
#include "renderer/gl/gl_object.h"
#include "renderer/gl/program.h"
#include "renderer/legend_layout.h"
#include "renderer/material_textures.h"

namespace fc {

class LegendPass {
 public:
  // `area`: where the legend's corner is, in pixels of its image (x, y, width, height from
  // the bottom left); `image_from_target`: that image's pixel of the target's pixel (0, 0).
  void draw(const ColorLegend& legend, const MaterialTextures& colors, RenderStyle::Corner corner, const glm::ivec4& area,
            const glm::ivec2& image_from_target, FrameTargets& targets, ProgramCache& programs, GLuint vao);
  // The quads of the last draw (tests probe along the bar).
  const std::vector<LegendQuad>& quads() const { return quads_; }

 private:
  const FontAtlas& font_for(int pixel_size);
  FontAtlas font_;
  GlTexture atlas_;
  bool font_failed_ = false;
  GlBuffer buffer_;
  std::size_t buffer_bytes_ = 0;
  std::vector<LegendQuad> quads_;
};

}  // namespace fc
