// View and session: the frame time, the rebuild in flight, resetting the view, saving the
// scene file, recording the session and capturing every channel.
#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

void view_panel(PanelContext& c) {
  const ConsoleState& s = c.state;
  ImGui::Text("frame %llu: %.1f ms", static_cast<unsigned long long>(s.frame), s.frame_ms);
  if (!c.memory.frame_ms.empty())
    ImGui::PlotLines("frame ms", c.memory.frame_ms.data(), int(c.memory.frame_ms.size()), 0, nullptr, 0.f, FLT_MAX, ImVec2(ImGui::CalcItemWidth(), 50.f));
  ImGui::Text("%zu triangles, scene version %llu, style version %llu", s.triangles, static_cast<unsigned long long>(s.scene_version),
              static_cast<unsigned long long>(s.style_version));
  // One column per pass any window ran, in the order the first window names them.
  std::vector<std::string> passes;
  for (const WindowTiming& t : s.timings)
    for (const auto& [name, ms] : t.passes)
      if (std::find(passes.begin(), passes.end(), name) == passes.end()) passes.push_back(name);
  if (!s.timings.empty() && ImGui::BeginTable("pass times", int(passes.size()) + 2, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("GPU ms");
    for (const std::string& p : passes) ImGui::TableSetupColumn(p.c_str());
    ImGui::TableSetupColumn("total");
    ImGui::TableHeadersRow();
    for (const WindowTiming& t : s.timings) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s (%d)", t.window.c_str(), t.draws);
      for (const std::string& p : passes) {
        ImGui::TableNextColumn();
        const auto it = std::find_if(t.passes.begin(), t.passes.end(), [&](const auto& e) { return e.first == p; });
        if (it != t.passes.end()) ImGui::Text("%.2f", it->second);
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", t.total_ms);
    }
    ImGui::EndTable();
  }
  if (!s.navigation.empty()) ImGui::Text("navigation: %s", s.navigation.c_str());
  if (ImGui::Button("Next navigation mode")) c.actions.next_navigation_mode = true;
  track(c, "Next navigation mode");
  // The display's settings (not the scene's): they go to Session::set_view.
  if (s.speed > 0.f) {
    float speed = s.speed;
    if (ImGui::SliderFloat("navigation speed", &speed, 0.05f, 5.f, "%.2f", ImGuiSliderFlags_Logarithmic)) c.actions.view_settings["speed"] = speed;
    track(c, "navigation speed");
  }
  float mm = s.eye_separation * 1000.f;
  if (ImGui::SliderFloat("eye separation (mm)", &mm, 0.f, 120.f, "%.1f")) c.actions.view_settings["eye_separation"] = mm / 1000.f;
  track(c, "eye separation (mm)");
  std::string stereo = s.stereo;
  if (name_combo(c, "stereo preview", stereo, {"display", "mono", "side_by_side", "top_bottom", "anaglyph", "quad"})) c.actions.view_settings["stereo"] = stereo;
  // A recording started here plays back from its first frame (Session::start_recording).
  if (s.recording.empty()) {
    if (c.memory.record_path.empty()) c.memory.record_path = "recording.jsonl";
    text_field(c, "recording file", c.memory.record_path);
    ImGui::SameLine();
    if (ImGui::Button("Record")) c.actions.start_recording = c.memory.record_path;
    track(c, "Record");
  } else {
    ImGui::Text("recording to %s from frame %llu (%zu events)", s.recording.c_str(), static_cast<unsigned long long>(s.recording_from), s.recorded_events);
    if (ImGui::Button("Stop recording")) c.actions.stop_recording = true;
    track(c, "Stop recording");
  }
  if (ImGui::Button("Reset view")) c.actions.reset_view = true;
  track(c, "Reset view");
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) c.actions.screenshot = true;
  track(c, "Screenshot");
  if (c.memory.save_path.empty()) c.memory.save_path = s.scene_file;
  text_field(c, "scene file", c.memory.save_path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) c.actions.save_scene = c.memory.save_path;
  track(c, "Save");
  text_field(c, "comment", c.spec.comment);
}

}  // namespace fc
