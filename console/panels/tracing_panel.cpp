// Tracing: the integrator and its steps, the direction, how far lines go, and ribbon frames.
#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

void tracing_panel(PanelContext& c) {
  TraceParams& t = c.spec.tracing;
  enum_combo(c, "integrator", t.integrator, kIntegratorNames);
  enum_combo(c, "direction", t.direction, kDirectionNames);
  enum_combo(c, "step unit", t.step_unit, kStepUnitNames);
  ImGui::DragFloat("step", &t.step, 0.005f, 1e-4f, 10.f, "%.4f", ImGuiSliderFlags_Logarithmic);
  track(c, "step");
  if (t.integrator == Integrator::Rk45) {
    ImGui::DragFloat("tolerance", &t.tolerance, 1e-5f, 1e-8f, 1.f, "%.2e", ImGuiSliderFlags_Logarithmic);
    track(c, "tolerance");
    ImGui::DragFloatRange2("min / max step", &t.min_step, &t.max_step, 0.001f, 1e-5f, 10.f, "%.4f");
    track(c, "min / max step");
  }
  ImGui::DragInt("max steps", &t.max_steps, 5.f, 1, 1000000);
  track(c, "max steps");
  bool limited = t.max_length < 1e29f;
  if (ImGui::Checkbox("limit the length", &limited)) t.max_length = limited ? 10.f : 1e30f;
  track(c, "limit the length");
  if (limited) {
    ImGui::DragFloat("max length", &t.max_length, 0.05f, 1e-3f, 1e6f, "%.3f", ImGuiSliderFlags_Logarithmic);
    track(c, "max length");
  }
  ImGui::DragFloat("min speed", &t.min_speed, 1e-7f, 0.f, 1.f, "%.2e", ImGuiSliderFlags_Logarithmic);
  track(c, "min speed");
  enum_combo(c, "frames (ribbon normals)", t.frame, kFrameModeNames);
  if (t.frame == FrameMode::Companion) {
    ImGui::DragFloat("frame offset", &t.frame_offset, 0.005f, 1e-4f, 1.f);
    track(c, "frame offset");
  }
}

}  // namespace fc
