#pragma once
// Text for images (the colour legend): the printable ASCII glyphs of a TrueType font rasterized
// by FreeType at one pixel size, hinted, into one coverage atlas. Glyphs are placed at whole
// pixels and read texel for texel, so text is crisp at every size it is rasterized for, and a
// tile of a wall shows exactly its part of the text the whole wall shows.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fc {

// DejaVu Sans from Debian's fonts-dejavu-core (scripts/install-deps.sh).
inline constexpr const char* kLegendFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct FontGlyph {
  int x = 0, y = 0, width = 0, height = 0;  // its box in the atlas, rows from the top
  int left = 0, top = 0;                    // the box's offset from the pen: right, and up from the baseline
  int advance = 0;                          // pixels to the next pen position
};

struct FontAtlas {
  int pixel_size = 0;
  int ascender = 0, descender = 0;  // pixels above and below (negative) the baseline
  int width = 0, height = 0;
  std::vector<std::uint8_t> coverage;  // width x height, rows from the top
  static constexpr char kFirst = ' ', kLast = '~';
  std::array<FontGlyph, kLast - kFirst + 1> glyphs{};
  // Characters outside the table are drawn as '?'.
  const FontGlyph& glyph(char c) const { return glyphs[std::size_t((c >= kFirst && c <= kLast ? c : '?') - kFirst)]; }
  int text_width(std::string_view text) const;
};

// Throws std::runtime_error naming the file when it cannot be read as a font, and for a size
// outside 4..512 pixels.
FontAtlas rasterize_font(const std::string& path, int pixel_size);

}  // namespace fc
