#pragma once
// One name table per enum of the scene model, read by both directions: a value's name in a
// scene file (name_of) and the value a name stands for (value_of, whose error lists the names).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/colormap.h"
#include "core/extrude_params.h"
#include "core/illuminated_lines.h"
#include "core/pulse.h"
#include "core/render_style.h"
#include "core/trace_params.h"

namespace fc {

// Where the seeds of traced lines go.
enum class SeedPlacement { Random, LineRake, PlaneRake, File };

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

inline constexpr NameTable<SeedPlacement, 4> kSeedPlacementNames{
    {{SeedPlacement::Random, "random"}, {SeedPlacement::LineRake, "line"}, {SeedPlacement::PlaneRake, "plane"}, {SeedPlacement::File, "file"}}};
inline constexpr NameTable<Integrator, 2> kIntegratorNames{{{Integrator::Rk4, "rk4"}, {Integrator::Rk45, "rk45"}}};
inline constexpr NameTable<Direction, 3> kDirectionNames{{{Direction::Forward, "forward"}, {Direction::Backward, "backward"}, {Direction::Both, "both"}}};
inline constexpr NameTable<StepUnit, 2> kStepUnitNames{{{StepUnit::Cell, "cell"}, {StepUnit::World, "world"}}};
inline constexpr NameTable<FrameMode, 3> kFrameModeNames{{{FrameMode::None, "none"}, {FrameMode::Linearized, "linearized"}, {FrameMode::Companion, "companion"}}};
inline constexpr NameTable<FrameSource, 2> kFrameSourceNames{{{FrameSource::RotationMinimizing, "rmf"}, {FrameSource::Traced, "traced"}}};
inline constexpr NameTable<KernelShape, 5> kKernelShapeNames{{{KernelShape::Constant, "constant"}, {KernelShape::Ramp, "ramp"}, {KernelShape::Ramps, "ramps"},
                                                             {KernelShape::Triangle, "triangle"}, {KernelShape::Table, "table"}}};
inline constexpr NameTable<RenderStyle::Transparency, 4> kTransparencyNames{{{RenderStyle::Transparency::Opaque, "opaque"},
                                                                             {RenderStyle::Transparency::Blended, "blended"},
                                                                             {RenderStyle::Transparency::Mboit, "mboit"},
                                                                             {RenderStyle::Transparency::Exact, "exact"}}};
inline constexpr NameTable<HaloMode, 4> kHaloModeNames{{{HaloMode::None, "none"}, {HaloMode::Invisible, "invisible"}, {HaloMode::Opaque, "opaque"}, {HaloMode::Colored, "colored"}}};
inline constexpr NameTable<RenderStyle::Corner, 4> kCornerNames{{{RenderStyle::Corner::BottomRight, "bottom_right"},
                                                                 {RenderStyle::Corner::BottomLeft, "bottom_left"},
                                                                 {RenderStyle::Corner::TopRight, "top_right"},
                                                                 {RenderStyle::Corner::TopLeft, "top_left"}}};
inline constexpr NameTable<ColormapSpace, 3> kColormapSpaceNames{
    {{ColormapSpace::Rgb, "rgb"}, {ColormapSpace::Lab, "lab"}, {ColormapSpace::Diverging, "diverging"}}};
inline constexpr NameTable<PulseMode, 4> kPulseModeNames{
    {{PulseMode::StairUp, "up"}, {PulseMode::StairDown, "down"}, {PulseMode::StairTriangle, "triangle"}, {PulseMode::Dash, "dash"}}};

template <class E, std::size_t N>
const char* name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const NameTable<E, N>& table, std::string_view name) {
  for (const auto& [e, n] : table)
    if (name == n) return e;
  return std::nullopt;
}

// "a", "b" or "c": the names, for messages.
template <class E, std::size_t N>
std::string names_of(const NameTable<E, N>& table) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + ("\"" + std::string(table[i].second) + "\"");
  return s;
}

}  // namespace fc
