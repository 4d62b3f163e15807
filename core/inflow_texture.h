#pragma once
// Inflow textures (implicit-flow-volumes paper §5.1): per termination surface an RGBA image over
// its (u, v), the paint the flow carries from the surface into the volume. A texture is made
// from a built-in pattern and then painted: a stroke is data (the surface, (u, v) points, a
// radius, a colour and a mode), applied in order, so a painted texture is replayed exactly from
// its stroke list. Colours are linear RGB with an opacity.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fc {

struct InflowTexture {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;  // row-major, v rows from 0; texel (i, j) is centred at ((i + 0.5) / width, (j + 0.5) / height)
  bool operator==(const InflowTexture&) const = default;
  glm::vec4& at(int i, int j) { return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
  const glm::vec4& at(int i, int j) const { return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
};

// The paper's four painting modes.
enum class PaintMode : std::uint8_t {
  ClearAndPaint,  // the texture cleared to transparent, then the stroke painted (a moving flow volume)
  Add,            // the stroke composited over what is there (building up regions of interest)
  Erase,          // the opacity under the brush multiplied by 1 - the colour's opacity
  Fade,           // every texel's opacity multiplied by `fade`, then the stroke added (a motion blur)
};
inline constexpr const char* kPaintModeNames[] = {"clear", "add", "erase", "fade"};

struct BrushStroke {
  std::uint8_t surface = 0;          // the termination surface's id
  std::vector<glm::vec2> points;     // (u, v), joined in order; one point is a dab
  float radius = 0.05f;              // in (u, v) units: texels whose centres lie this close to the stroke
  glm::vec4 colour{1.f, 1.f, 1.f, 1.f};
  PaintMode mode = PaintMode::Add;
  float fade = 0.9f;                 // Fade: the opacity kept per stroke
  bool operator==(const BrushStroke&) const = default;
};

// The inflow texture of the termination surface with this id, as drawn (Scene, SceneStyle).
struct SurfaceInflow {
  std::uint8_t surface = 0;
  InflowTexture texture;
  bool operator==(const SurfaceInflow&) const = default;
};

// One surface's inflow texture as a scene says it: a pattern, then its strokes in order.
struct InflowSpec {
  std::uint8_t surface = 0;  // the termination surface's id
  int width = 256, height = 256;
  std::string pattern = "clear";
  // An image file instead of the pattern (PNG or EXR, its own size; read by the master,
  // master/inflow_textures.h): the path as the scene gives it.
  std::string image;
  glm::vec4 colour{1.f, 1.f, 1.f, 1.f};  // the pattern's
  int cells = 8;
  std::vector<BrushStroke> strokes;
  bool operator==(const InflowSpec&) const = default;
};

// Built-in patterns: "clear" (transparent), "solid" (the colour everywhere), "checker" and
// "stripes_u"/"stripes_v" (`cells` squares or stripes across, the colour and transparent), and
// "grid" (lines of the colour, a tenth of a cell wide, between transparent cells: a tileable
// high-frequency texture, §5.3). Throws std::invalid_argument for another name or a size
// outside 1..4096.
InflowTexture inflow_pattern(const std::string& name, int width, int height, glm::vec4 colour, int cells = 8);
const std::vector<std::string>& inflow_pattern_names();

// Applies one stroke (its surface is the caller's business).
void apply_stroke(InflowTexture& texture, const BrushStroke& stroke);

// The pattern (or `image`, the spec's image file as read) with every stroke applied, in order:
// the same spec gives the same texels.
InflowTexture make_inflow_texture(const InflowSpec& spec, const InflowTexture* image = nullptr);

// Bilinear between texel centres at (u, v), clamped to the edge.
glm::vec4 sample(const InflowTexture& texture, glm::vec2 uv);

// Whether the centre of texel (i, j) lies within the stroke's radius of its polyline.
bool under_brush(const InflowTexture& texture, const BrushStroke& stroke, int i, int j);

}  // namespace fc
