#pragma once
// A colour legend as plain quads: a translucent panel, the colour bar (the colour map from its
// low end at the bottom to its high end at the top), tick marks with their values, and the
// attribute's name above. Laid out in whole pixels of the image the legend belongs to (the
// whole wall for a tile of it), so every tile draws exactly its part.
#include <string>
#include <vector>

#include <glm/vec4.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/ext/vector_int4.hpp>

#include "core/render_style.h"
#include "renderer/font_atlas.h"

namespace fc {

struct ColorLegend {
  std::string title;  // the attribute's name
  float lo = 0.f, hi = 1.f;  // the values at the bar's ends
};

struct LegendQuad {
  enum class Kind { Solid, Bar, Glyph };
  Kind kind = Kind::Solid;
  glm::ivec4 rect{0};   // x0, y0, x1, y1: pixels [x0, x1) x [y0, y1) from the bottom left
  glm::ivec2 atlas{0};  // a glyph's top left texel in the font atlas
  glm::vec4 color{1.f};  // linear RGB, straight alpha; a glyph's coverage scales the alpha
};

inline constexpr int kLegendTicks = 5;

// The font size a legend in an area of this size gets: about 1/45 of its height.
int legend_font_size(glm::ivec2 area_size);
// The tick labels: kLegendTicks values evenly over [lo, hi], three significant digits.
std::vector<std::string> legend_labels(const ColorLegend& legend);
// The quads of `legend` in `corner` of `area` (x, y, width, height in image pixels from the
// bottom left), with text from `font`.
std::vector<LegendQuad> layout_legend(const ColorLegend& legend, const glm::ivec4& area, RenderStyle::Corner corner, const FontAtlas& font);
// The colour bar's quad among them.
const LegendQuad* legend_bar(const std::vector<LegendQuad>& quads);

}  // namespace fc
