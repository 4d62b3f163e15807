// Colour and opacity, like ParaView's transfer-function editor: colour-map presets and a
// strip of the map, an opacity curve with draggable points over the attribute's histogram,
// the attributes they read, and ParaView preset files imported and exported.
#include <algorithm>

#include <imgui.h>

#include "config/config_error.h"
#include "config/paraview_preset.h"
#include "console/panel_context.h"

namespace fc {

namespace {
ImU32 srgb_colour(glm::vec3 linear) {
  auto c = [](float l) { return int(std::clamp(linear_to_srgb(std::clamp(l, 0.f, 1.f)), 0.f, 1.f) * 255.f + 0.5f); };
  return IM_COL32(c(linear.r), c(linear.g), c(linear.b), 255);
}

std::vector<glm::vec3> map_colours(const Material& m, int n) {
  if (m.color) return std::vector<glm::vec3>(std::size_t(n), *m.color);
  if (!m.colormap_points.empty()) return colormap_table(m.colormap_points, m.colormap_space, n);
  return colormap_table(m.colormap, n);
}

// The attribute's values over [0, 1] of its range (the opacity curve's histogram).
std::vector<float> normalised(const Attribute* a) {
  std::vector<float> v;
  if (!a) return v;
  for (std::size_t i = 0; i < a->values.size(); ++i) v.push_back(a->normalized(i));
  return v;
}
}  // namespace

void colour_panel(PanelContext& c) {
  RenderSpec& r = c.spec.render;
  Material& m = r.material;
  std::vector<std::string> names = colormap_names();
  if (!m.colormap_points.empty()) names.push_back(m.colormap);
  std::string chosen = m.colormap;
  if (name_combo(c, "colormap", chosen, names) && chosen != m.colormap) {
    m.colormap = chosen;
    m.colormap_points.clear();
    m.colormap_space = ColormapSpace::Rgb;
    m.color.reset();
  }
  if (!m.colormap_points.empty()) enum_combo(c, "interpolated in", m.colormap_space, kColormapSpaceNames);
  bool constant = m.color.has_value();
  if (ImGui::Checkbox("one colour", &constant)) {
    if (constant) m.color = glm::vec3(0.8f, 0.8f, 0.85f);
    else m.color.reset();
  }
  track(c, "one colour");
  if (m.color) {
    ImGui::ColorEdit3("colour", &m.color->x);
    track(c, "colour");
  }
  try {  // the map as a strip
    const std::vector<glm::vec3> strip = map_colours(m, 64);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float w = ImGui::CalcItemWidth();
    for (int i = 0; i < 64; ++i)
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(at.x + w * float(i) / 64.f, at.y), ImVec2(at.x + w * float(i + 1) / 64.f, at.y + 16.f), srgb_colour(strip[std::size_t(i)]));
    ImGui::Dummy(ImVec2(w, 16.f));
  } catch (const std::invalid_argument& e) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", e.what());
  }
  std::string& attribute = c.spec.extrusion.params.color_attribute;
  text_field(c, "colour attribute (empty: the glyph's)", attribute);
  // The range the map spans: the data's (1st to 99th percentile) unless fixed here.
  const ValueRange& data = c.state.color_range;
  const glm::vec2 robust = mapped_range(data, std::nullopt);
  bool fixed = r.range.has_value();
  if (ImGui::Checkbox("fixed range", &fixed)) {
    if (fixed) r.range = robust.y > robust.x ? robust : glm::vec2(robust.x, robust.x + 1.f);
    else r.range.reset();
  }
  track(c, "fixed range");
  if (r.range) {
    glm::vec2 lh = *r.range;
    const float step = std::max(1e-6f, (data.max - data.min) / 500.f);
    if (ImGui::DragFloat2("range", &lh.x, step, 0.f, 0.f, "%.4g") && lh.x < lh.y) r.range = lh;
    track(c, "range");
  } else if (!data.attribute.empty()) {
    ImGui::Text("range %.4g .. %.4g of %s (1st to 99th percentile; it spans %.4g .. %.4g)", robust.x, robust.y, data.attribute.c_str(), data.min, data.max);
  }
  ImGui::Checkbox("legend", &r.legend);
  track(c, "legend");

  ImGui::Separator();
  bool mapped = m.opacity_map.size() >= 2;
  if (ImGui::Checkbox("opacity over the value", &mapped)) {
    if (mapped) m.opacity_map = {0.1f, 0.1f, 1.f};
    else m.opacity_map.clear();
  }
  track(c, "opacity over the value");
  if (mapped) {
    const std::vector<float> values = normalised(line_attribute(c, attribute.empty() ? c.spec.extrusion.params.glyph_attribute : attribute));
    curve_editor(c, "opacity curve", m.opacity_map, 80.f, values.empty() ? nullptr : &values);
    int points = int(m.opacity_map.size());
    if (ImGui::SliderInt("points", &points, 2, 32) && points != int(m.opacity_map.size())) {
      std::vector<float> resampled(static_cast<std::size_t>(points));
      for (int i = 0; i < points; ++i) {
        const float x = float(i) / float(points - 1) * float(m.opacity_map.size() - 1);
        const std::size_t k = std::min(std::size_t(x), m.opacity_map.size() - 2);
        resampled[std::size_t(i)] = m.opacity_map[k] + (x - float(k)) * (m.opacity_map[k + 1] - m.opacity_map[k]);
      }
      m.opacity_map = resampled;
    }
    track(c, "points");
  }

  ImGui::Separator();
  ImGui::TextUnformatted("ParaView presets (JSON)");
  text_field(c, "preset file", c.memory.preset_path);
  ImGui::SameLine();
  if (ImGui::Button("Import")) {
    try {
      const std::vector<ColormapPreset> presets = read_paraview_presets(c.memory.preset_path);
      c.spec = patched_spec(c.spec, preset_patch(presets.front()));
      c.log.push_back("imported \"" + presets.front().name + "\" from " + c.memory.preset_path);
    } catch (const ConfigError& e) {
      c.log.push_back(std::string("import: ") + e.what());
    }
  }
  track(c, "Import");
  text_field(c, "export to", c.memory.export_path);
  ImGui::SameLine();
  if (ImGui::Button("Export")) c.actions.export_preset = std::make_pair(c.memory.export_path, paraview_preset_json(preset_of(r)));
  track(c, "Export");
}

}  // namespace fc
