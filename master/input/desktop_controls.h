#pragma once
// The desktop's keys and mouse as navigation input: I/K forward and back, J/L turn, N/M
// sideways, U/O down and up, Home resets the view; dragging with the left button turns the
// world (about the scene in orbit, the view in fly and walk), 50 pixels per frame being full
// deflection. The same six axes as a SpaceMouse (master/input/hid_reports.h).
#include "master/input/hid_reports.h"
#include "core/desktop_input.h"

namespace fc {

// `before`: the last frame's controls (for the drag).
SixAxis desktop_axes(const DesktopInput& now, const DesktopInput& before);

}  // namespace fc
