#pragma once
// How an implicit flow volume is drawn, apart from its inflow textures (implicit-flow-volumes
// paper §5.2-5.3): the opacity per unit length of opaque paint; an opacity table over the
// advection time t, shifted every frame by the animation phase, so that puffs move downstream
// through the flow (the same on every channel: the phase is the frame state's); a release age,
// paint only where t is below it, the age sweeping from `age_from` to `age_to` over each phase
// cycle (the paint let go from its surfaces into the flow); and a dual texture: a tileable
// high-frequency pattern over each surface's (u, v), with a table of its own, that replaces the
// paint's colour where it lies or is laid over the paint.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/inflow_texture.h"

namespace fc {

struct OpacityTable {
  std::vector<float> values;  // one period over the advection time, in [0, 1]; empty: 1 everywhere
  float period = 1.f;         // the advection time the table spans (> 0)
  float cycles = 1.f;         // periods the table moves downstream per phase cycle (any sign)
  bool operator==(const OpacityTable&) const = default;
};

enum class DetailMode : std::uint8_t {
  Replace,  // the detail's colour replaces the paint's where the detail lies (§5.3), inside the paint
  Over,     // the detail composited over the paint, visible where there is no paint too
};
inline constexpr const char* kDetailModeNames[] = {"replace", "over"};

struct VolumeLook {
  float density = 8.f;  // 0: the volume is not drawn
  OpacityTable table;
  float age_from = -1.f, age_to = -1.f;  // negative: no release, all paint shown
  InflowTexture detail;                  // empty: no dual texture
  glm::vec2 detail_tiles{4.f, 4.f};      // repetitions of the detail across a surface's (u, v)
  DetailMode detail_mode = DetailMode::Replace;
  OpacityTable detail_table;
  bool operator==(const VolumeLook&) const = default;
};

// The table's factor at advection time t and phase: values at fract(t / period - cycles x
// phase), linear between entries and periodic, as the shader reads it.
float table_factor(const OpacityTable& table, float t, float phase);
// The release age at a phase; negative: none.
float release_age(const VolumeLook& look, float phase);

// Built-in opacity tables of `size` entries: "puffs" (a smooth bump per period, the smoke puffs of
// Max et al.), "bands" (opaque half the period), "saw" (rising across the period, a time front).
std::vector<float> opacity_table(const std::string& name, int size = 256);
const std::vector<std::string>& opacity_table_names();

// Built-in tileable detail textures of size x size: "grid" (lines of the colour at `cells`
// per tile) and "dots" (discs of the colour on a Poisson disc pattern, about cells x cells of
// them, placed by dart throwing on the torus with a fixed seed: the same every time, and seamless
// across tiles). Throws std::invalid_argument for another name or a size outside 4..2048.
InflowTexture detail_pattern(const std::string& name, int size, glm::vec4 colour, int cells);
const std::vector<std::string>& detail_pattern_names();

// Throws std::invalid_argument naming what is wrong.
void validate(const VolumeLook& look);

}  // namespace fc
