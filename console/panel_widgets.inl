// Templates of console/panel_context.h.
#include <imgui.h>

namespace fc {

template <class E, std::size_t N>
bool enum_combo(PanelContext& c, const char* label, E& value, const NameTable<E, N>& names) {
  bool changed = false;
  track_next_frame(c, label);
  if (ImGui::BeginCombo(label, name_of(names, value))) {
    for (const auto& [v, name] : names) {
      if (ImGui::Selectable(name, v == value)) value = v, changed = true;
      track(c, std::string(label) + "/" + name);
    }
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace fc
