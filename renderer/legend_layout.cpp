#include "renderer/legend_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fc {

int legend_font_size(glm::ivec2 area) { return std::clamp(int(std::lround(float(area.y) / 45.f)), 9, 160); }

std::vector<std::string> legend_labels(const ColorLegend& l) {
  std::vector<std::string> out;
  for (int k = 0; k < kLegendTicks; ++k) {
    const float v = l.lo + (l.hi - l.lo) * float(k) / float(kLegendTicks - 1);
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", std::abs(v) < 1e-6f * std::max(std::abs(l.lo), std::abs(l.hi)) ? 0.0 : double(v));
    out.emplace_back(b);
  }
  return out;
}

std::vector<LegendQuad> layout_legend(const ColorLegend& legend, const glm::ivec4& area, RenderStyle::Corner corner, const FontAtlas& font) {
  const int f = font.pixel_size;
  const int pad = std::max(2, f / 2), margin = f, line = font.ascender - font.descender;
  const int stroke = std::max(1, f / 14), tick = std::max(2, f / 3);
  const int bar_w = f, bar_h = std::max(2 * f, std::min(8 * f, area.w - 2 * margin - 2 * pad - 2 * line));
  const std::vector<std::string> labels = legend_labels(legend);
  int label_w = 0;
  for (const std::string& s : labels) label_w = std::max(label_w, font.text_width(s));
  const int title_w = font.text_width(legend.title);
  const int inner_w = std::max(bar_w + tick + pad / 2 + label_w, title_w);
  const int panel_w = inner_w + 2 * pad;
  const int panel_h = pad + line / 2 + bar_h + line / 2 + pad / 2 + line + pad;
  const bool right = corner == RenderStyle::Corner::BottomRight || corner == RenderStyle::Corner::TopRight;
  const bool top = corner == RenderStyle::Corner::TopRight || corner == RenderStyle::Corner::TopLeft;
  const int x0 = right ? area.x + area.z - margin - panel_w : area.x + margin;
  const int y0 = top ? area.y + area.w - margin - panel_h : area.y + margin;

  std::vector<LegendQuad> q;
  auto solid = [&](int ax, int ay, int bx, int by, glm::vec4 c) { q.push_back({LegendQuad::Kind::Solid, {ax, ay, bx, by}, {0, 0}, c}); };
  const glm::vec4 white(1.f), panel(0.f, 0.f, 0.f, 0.6f);
  solid(x0, y0, x0 + panel_w, y0 + panel_h, panel);
  const int bx = x0 + pad, by = y0 + pad + line / 2;
  q.push_back({LegendQuad::Kind::Bar, {bx, by, bx + bar_w, by + bar_h}, {0, 0}, white});
  // A frame around the bar and ticks to the right of it.
  solid(bx - stroke, by - stroke, bx + bar_w + stroke, by, white);
  solid(bx - stroke, by + bar_h, bx + bar_w + stroke, by + bar_h + stroke, white);
  solid(bx - stroke, by, bx, by + bar_h, white);
  solid(bx + bar_w, by, bx + bar_w + stroke, by + bar_h, white);
  auto text = [&](const std::string& s, int pen_x, int baseline) {
    for (char c : s) {
      const FontGlyph& g = font.glyph(c);
      if (g.width > 0 && g.height > 0)
        q.push_back({LegendQuad::Kind::Glyph, {pen_x + g.left, baseline + g.top - g.height, pen_x + g.left + g.width, baseline + g.top}, {g.x, g.y}, white});
      pen_x += g.advance;
    }
  };
  const int label_x = bx + bar_w + tick + pad / 2;
  for (int k = 0; k < kLegendTicks; ++k) {
    const int ty = by + int(std::lround(float(bar_h) * float(k) / float(kLegendTicks - 1)));
    const int t0 = std::clamp(ty - stroke / 2 - (k == kLegendTicks - 1 ? stroke : 0), by - stroke, by + bar_h);
    solid(bx + bar_w, t0, bx + bar_w + tick, t0 + stroke, white);
    // The label's middle (half the ascender above the baseline) at the tick.
    text(labels[std::size_t(k)], label_x, ty - font.ascender / 2 + font.ascender / 6);
  }
  text(legend.title, x0 + pad, by + bar_h + line / 2 + pad / 2 - font.descender);
  return q;
}

const LegendQuad* legend_bar(const std::vector<LegendQuad>& quads) {
  for (const LegendQuad& q : quads)
    if (q.kind == LegendQuad::Kind::Bar) return &q;
  return nullptr;
}

}  // namespace fc
