#pragma once
// Animated pulses along lines (illuminated-lines paper §7): along the Euclidean arc length s a
// pattern repeats with period Length + Spacing: an active zone of `length`, then `spacing` left
// as it was. In the active zone a 'stair' ramps up, down or both (triangle) across the zone,
// and a 'dash' switches the modulated quantity off (transparent, or the thinnest width). The
// phase in [0, 1) moves the pattern by phase x period along the line, so an animation only
// advances the phase (geometry and textures stay cached). Per segment, the value at the
// segment's middle holds for the whole segment (the paper's unit); per fragment it varies
// smoothly. The result multiplies opacity or width: 1 leaves it as it was.
#include <cmath>

#include "core/host_device.h"

namespace fc {

enum class PulseMode { StairUp, StairDown, StairTriangle, Dash };

struct Pulse {
  PulseMode mode = PulseMode::StairUp;
  float length = 0.1f;   // active zone, world units
  float spacing = 0.1f;  // the rest of the period
  bool operator==(const Pulse&) const = default;
};

// The factor at arc length s for the given phase.
FC_HOST_DEVICE inline float pulse_factor(const Pulse& p, float s, float phase) {
  const float period = p.length + p.spacing;
  if (!(period > 0.f) || !(p.length > 0.f)) return 1.f;
  float u = std::fmod(s - phase * period, period);
  if (u < 0.f) u += period;
  if (u >= p.length) return 1.f;  // spacing: left as it was
  const float x = u / p.length;   // across the active zone, [0, 1)
  switch (p.mode) {
    case PulseMode::StairUp: return x;
    case PulseMode::StairDown: return 1.f - x;
    case PulseMode::StairTriangle: return 1.f - std::fabs(2.f * x - 1.f);
    case PulseMode::Dash: return 0.f;
  }
  return 1.f;
}

// Per segment: the factor of the segment from arc length s0 to s1 (its middle).
FC_HOST_DEVICE inline float segment_pulse_factor(const Pulse& p, float s0, float s1, float phase) {
  return pulse_factor(p, 0.5f * (s0 + s1), phase);
}

}  // namespace fc
