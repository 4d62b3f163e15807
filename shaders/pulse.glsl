// Animated pulses along the arc length: mirrors core/pulse.h pulse_factor. Set per frame by
// the renderer; the phase comes from the master's FrameState.
#ifndef FC_PULSE
#define FC_PULSE 0
#endif
#if FC_PULSE
uniform bool u_pulse_enabled;
uniform int u_pulse_mode;     // 0 stair up, 1 stair down, 2 stair triangle, 3 dash
uniform float u_pulse_length;
uniform float u_pulse_spacing;
uniform bool u_pulse_width;   // modulate the width (else the opacity)
uniform float u_phase;

float pulse_factor(float s) {
  float period = u_pulse_length + u_pulse_spacing;
  if (!u_pulse_enabled || !(period > 0.0) || !(u_pulse_length > 0.0)) return 1.0;
  float u = mod(s - u_phase * period, period);
  if (u >= u_pulse_length) return 1.0;
  float x = u / u_pulse_length;
  if (u_pulse_mode == 0) return x;
  if (u_pulse_mode == 1) return 1.0 - x;
  if (u_pulse_mode == 2) return 1.0 - abs(2.0 * x - 1.0);
  return 0.0;
}
bool pulse_width() { return u_pulse_width; }
#else
float pulse_factor(float s) { return 1.0; }
bool pulse_width() { return false; }
#endif
