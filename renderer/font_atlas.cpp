#include "renderer/font_atlas.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace fc {

int FontAtlas::text_width(std::string_view text) const {
  int w = 0;
  for (char c : text) w += glyph(c).advance;
  return w;
}

namespace {
struct FreeTypeLibrary {
  FT_Library library = nullptr;
  FreeTypeLibrary() {
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType: cannot start");
  }
  ~FreeTypeLibrary() { FT_Done_FreeType(library); }
};
struct FreeTypeFace {
  FT_Face face = nullptr;
  ~FreeTypeFace() {
    if (face) FT_Done_Face(face);
  }
};
}  // namespace

FontAtlas rasterize_font(const std::string& path, int pixel_size) {
  if (pixel_size < 4 || pixel_size > 512) throw std::runtime_error("font size " + std::to_string(pixel_size) + " is not in 4..512 pixels");
  const FreeTypeLibrary ft;
  FreeTypeFace f;
  if (FT_New_Face(ft.library, path.c_str(), 0, &f.face) != 0) throw std::runtime_error(path + ": cannot be read as a font");
  if (FT_Set_Pixel_Sizes(f.face, 0, FT_UInt(pixel_size)) != 0) throw std::runtime_error(path + ": has no size of " + std::to_string(pixel_size) + " pixels");
  FontAtlas a;
  a.pixel_size = pixel_size;
  a.ascender = int(f.face->size->metrics.ascender >> 6);
  a.descender = int(f.face->size->metrics.descender >> 6);
  // One row of glyph cells, each as large as the largest glyph, one pixel apart.
  struct Bitmap {
    int width = 0, rows = 0;
    std::vector<std::uint8_t> pixels;
  };
  std::vector<Bitmap> bitmaps(a.glyphs.size());
  for (char c = FontAtlas::kFirst; c <= FontAtlas::kLast; ++c) {
    const std::size_t i = std::size_t(c - FontAtlas::kFirst);
    if (FT_Load_Char(f.face, FT_ULong(c), FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) != 0) continue;  // drawn as empty
    const FT_GlyphSlot g = f.face->glyph;
    FontGlyph& out = a.glyphs[i];
    out.left = g->bitmap_left;
    out.top = g->bitmap_top;
    out.advance = int((g->advance.x + 32) >> 6);
    out.width = int(g->bitmap.width);
    out.height = int(g->bitmap.rows);
    Bitmap& b = bitmaps[i];
    b.width = out.width, b.rows = out.height;
    b.pixels.resize(std::size_t(b.width) * std::size_t(b.rows));
    for (int y = 0; y < b.rows; ++y)
      std::copy_n(g->bitmap.buffer + std::ptrdiff_t(y) * g->bitmap.pitch, b.width, b.pixels.begin() + std::ptrdiff_t(y) * b.width);
  }
  int x = 1, height = 1;
  for (std::size_t i = 0; i < bitmaps.size(); ++i) {
    a.glyphs[i].x = x, a.glyphs[i].y = 1;
    x += bitmaps[i].width + 1;
    height = std::max(height, bitmaps[i].rows + 2);
  }
  a.width = x, a.height = height;
  a.coverage.assign(std::size_t(a.width) * std::size_t(a.height), 0);
  for (std::size_t i = 0; i < bitmaps.size(); ++i)
    for (int y = 0; y < bitmaps[i].rows; ++y)
      std::copy_n(bitmaps[i].pixels.begin() + std::ptrdiff_t(y) * bitmaps[i].width, bitmaps[i].width,
                  a.coverage.begin() + std::ptrdiff_t(a.glyphs[i].y + y) * a.width + a.glyphs[i].x);
  return a;
}

}  // namespace fc
