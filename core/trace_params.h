#pragma once
// Plain parameters and per-line outcomes of tracing, shared by host and device code.
#include <cstdint>

namespace fc {

enum class Integrator : std::uint8_t { Rk4, Rk45 };
enum class Direction : std::uint8_t { Forward, Backward, Both };
enum class StepUnit : std::uint8_t { World, Cell };  // Cell: fraction of the smallest spacing

// How the ribbon frame is tracked (two-particle frame tracking, geometric-flow paper §3.1 [Tel07]).
enum class FrameMode : std::uint8_t {
  None,        // no normals
  Linearized,  // the companion at an infinitesimal offset: its displacement is advanced with the
               // velocity gradient at the particle's own RK4 stages (no extra field samples)
  Companion,   // a second particle traced at frame_offset, re-placed perpendicular each step
};

// Why a line end is where it is.
enum class StopReason : std::uint8_t {
  Seed,           // the line starts at its seed (forward-only / backward-only tracing)
  Boundary,       // left the domain; the last vertex is on the boundary
  MaxSteps,
  MaxLength,      // the last vertex is at exactly max_length along the line
  CriticalPoint,  // speed fell below min_speed
  InvalidField,   // the field gave NaN or Inf
};
const char* to_string(StopReason r);

struct LineEnds {
  StopReason start = StopReason::Seed;
  StopReason end = StopReason::Seed;
};

struct TraceParams {
  Integrator integrator = Integrator::Rk4;
  Direction direction = Direction::Forward;
  StepUnit step_unit = StepUnit::Cell;
  float step = 0.25f;            // RK4: step length; RK45: initial step length
  float min_step = 1e-3f;        // RK45 only, same unit as step
  float max_step = 1.f;          // RK45 only, same unit as step
  float tolerance = 1e-4f;       // RK45 only: local position error per step, in cells or world
  int max_steps = 1000;          // per direction
  float max_length = 1e30f;      // world units, per direction
  float min_speed = 1e-7f;       // below this the particle is at a critical point
  // Ribbon normals are needed for ribbon glyphs only (tubes use rotation-minimizing frames built
  // at extrusion), so tracing leaves them off unless asked. RK45 uses Companion when not None.
  FrameMode frame = FrameMode::None;
  float frame_offset = 0.05f;    // Companion distance, in step units
  bool operator==(const TraceParams&) const = default;
};

}  // namespace fc
