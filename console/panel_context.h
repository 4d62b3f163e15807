#pragma once
// What every panel function is given: the spec its widgets edit in place (the console sends
// the difference as the frame's edit), the session state it shows, the non-edit requests,
// the console's log and memory, and where each widget was drawn (for tests). Panel code is
// plain Dear ImGui, one function per panel (console/panels/).
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "console/console.h"
#include "config/enum_names.h"

namespace fc {

struct Console::Memory {
  std::string field_path, lines_path, seed_file, preset_path = "preset.json", export_path = "flowcave_preset.json", save_path, record_path;
  int selected_stop = 0, selected_vertex = -1, dragging_vertex = -1, dragging_point = -1, dragging_handle = -1;
  std::vector<float> frame_ms;  // the last frames' times, oldest first
  // The current folder's field and line files, listed again at most once a second.
  std::vector<std::string> field_files, line_files;
  double files_age = 1e9;
  // The Volume panel's brush, and whether a stroke is being dragged in the view.
  int paint_surface = 0;
  BrushStroke brush{0, {}, 0.03f, {1.f, 0.55f, 0.15f, 0.9f}, PaintMode::Add, 0.9f};
  bool paint_in_view = false, stroke_open = false;
};

struct PanelContext {
  SceneSpec& spec;
  const ConsoleState& state;
  ConsoleActions& actions;
  std::vector<std::string>& log;
  Console::Memory& memory;
  std::map<std::string, glm::vec4>& rects;
};

// Records where the last widget was drawn, under `id`.
void track(PanelContext& c, std::string_view id);
// A combo's frame, from where it is about to be drawn (its popup takes the "last item" over).
void track_next_frame(PanelContext& c, std::string_view id);
// A combo over an enum's name table; the list's items are tracked as "label/name".
template <class E, std::size_t N>
bool enum_combo(PanelContext& c, const char* label, E& value, const NameTable<E, N>& names);
// A combo over names; true when one was chosen.
bool name_combo(PanelContext& c, const char* label, std::string& value, const std::vector<std::string>& names);
// A text field over a std::string (kept in memory while typed, applied on Enter).
bool text_field(PanelContext& c, const char* label, std::string& value);
// The histogram of an attribute's values in `bins` bins over [lo, hi], drawn under the next
// widget at the current cursor, `height` pixels.
void histogram(const std::vector<float>& values, float lo, float hi, int bins, float height);
// An editable curve of values evenly spaced over [0, 1] (opacity maps, kernel tables): drag a
// point up or down; true when one moved.
bool curve_editor(PanelContext& c, const char* id, std::vector<float>& values, float height, const std::vector<float>* histogram_values = nullptr);
// The line attributes the session shows, by name.
const Attribute* line_attribute(const PanelContext& c, const std::string& name);
// The shortest decimal that reads back to x.
std::string float_text(float x);

void data_panel(PanelContext& c);
void seeds_panel(PanelContext& c);
void volume_panel(PanelContext& c);
void tracing_panel(PanelContext& c);
void filters_panel(PanelContext& c);
void glyphs_panel(PanelContext& c);
void colour_panel(PanelContext& c);
void appearance_panel(PanelContext& c);
void view_panel(PanelContext& c);

}  // namespace fc

#include "console/panel_widgets.inl"
