// Volume: the implicit flow volume's look (implicit-flow-volumes paper §5): its density, the
// opacity table over the advection time and its motion, the release age, the dual texture; and
// painting (§5.1): a brush (surface, mode, radius, colour, fade) that paints on a termination
// surface where the mouse drags across it in the 3D view, at the (u, v) the ray through the
// mouse hits (core/surface_hit.h, the advection's own parameterization). A stroke is data in the
// spec's inflow list, so the edit of each frame is that list with the stroke grown: replayable,
// recorded, and seen on every channel at once.
#include <algorithm>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <imgui.h>

#include "console/panel_context.h"
#include "core/surface_hit.h"

namespace fc {

namespace {

const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> names{kPaintModeNames[0], kPaintModeNames[1], kPaintModeNames[2], kPaintModeNames[3]};
  return names;
}

void table_widgets(PanelContext& c, const char* label, std::optional<OpacityTableSpec>& table) {
  bool on = table.has_value();
  ImGui::PushID(label);
  if (ImGui::Checkbox(label, &on)) table = on ? std::optional<OpacityTableSpec>(OpacityTableSpec{}) : std::nullopt;
  track(c, label);
  if (table) {
    std::string name = table->values.empty() ? table->name : "values";
    if (name_combo(c, "table", name, opacity_table_names())) table->name = name, table->values.clear();
    ImGui::DragFloat("period (advection time)", &table->period, 0.01f, 1e-3f, 1e4f, "%.3f", ImGuiSliderFlags_Logarithmic);
    track(c, std::string(label) + "/period");
    ImGui::DragFloat("cycles per animation period", &table->cycles, 0.05f, -100.f, 100.f, "%.2f");
    track(c, std::string(label) + "/cycles");
  }
  ImGui::PopID();
}

// The (u, v) on `surface` under the mouse in the 3D view, if the ray through it meets it.
std::optional<glm::vec2> surface_under_mouse(const PanelContext& c, const TerminationSurface& surface) {
  const glm::vec4 vp = c.state.viewport;
  if (!(vp.z > 0.f && vp.w > 0.f)) return std::nullopt;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const glm::vec2 ndc{(mouse.x - vp.x) / vp.z * 2.f - 1.f, 1.f - (mouse.y - vp.y) / vp.w * 2.f};
  if (std::abs(ndc.x) > 1.f || std::abs(ndc.y) > 1.f) return std::nullopt;
  const glm::mat4 world_from_clip = glm::inverse(*c.state.clip_from_world);
  auto at = [&](float z) {
    const glm::vec4 w = world_from_clip * glm::vec4(ndc, z, 1.f);
    return glm::vec3(w) / w.w;
  };
  const glm::vec3 near = at(-1.f), far = at(1.f);
  const float reach = glm::length(far - near);
  if (!(reach > 0.f)) return std::nullopt;
  const std::optional<SurfaceHit> hit = ray_hit(surface, c.state.domain_lo, c.state.domain_hi, near, (far - near) / reach, reach);
  if (!hit) return std::nullopt;
  return glm::vec2(hit->u, hit->v);
}

void paint_in_view(PanelContext& c, ImplicitParams& p) {
  Console::Memory& m = c.memory;
  const auto surface = std::find_if(p.surfaces.begin(), p.surfaces.end(), [&](const TerminationSurface& s) { return s.id == m.paint_surface; });
  if (surface == p.surfaces.end()) return;
  const bool over_console = ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow);
  const std::optional<glm::vec2> uv = over_console ? std::nullopt : surface_under_mouse(c, *surface);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) m.stroke_open = false;
  if (uv || m.stroke_open) ImGui::CaptureMouseFromApp(true);  // the brush's, not the navigation's
  if (uv) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    ImGui::GetForegroundDrawList()->AddCircle(mouse, 8.f, IM_COL32(255, 210, 90, 220), 24, 1.5f);
    c.rects["paint cursor"] = {mouse.x, mouse.y, mouse.x, mouse.y};
  }
  if (!uv) return;
  auto inflow = std::find_if(p.inflow.begin(), p.inflow.end(), [&](const InflowSpec& t) { return t.surface == m.paint_surface; });
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (inflow == p.inflow.end()) {  // a surface without paint gets a clear texture to paint on
      InflowSpec t;
      t.surface = std::uint8_t(m.paint_surface);
      p.inflow.push_back(t);
      inflow = p.inflow.end() - 1;
    }
    inflow->strokes.push_back(BrushStroke{std::uint8_t(m.paint_surface), {*uv}, m.brush.radius, m.brush.colour, m.brush.mode, m.brush.fade});
    m.stroke_open = true;
  } else if (m.stroke_open && inflow != p.inflow.end() && !inflow->strokes.empty()) {
    std::vector<glm::vec2>& points = inflow->strokes.back().points;
    // A new point a quarter of the brush on: the stroke stays short however slowly one drags.
    if (glm::length(*uv - points.back()) > 0.25f * m.brush.radius) points.push_back(*uv);
  }
}

}  // namespace

void volume_panel(PanelContext& c) {
  if (!c.spec.implicit) {
    ImGui::TextWrapped("The scene has no implicit flow volume: its file's \"implicit\" object makes one (see the README).");
    return;
  }
  ImplicitParams& p = *c.spec.implicit;
  ImGui::DragFloat("density", &p.density, 0.05f, 0.f, 1000.f, "%.2f");
  track(c, "density");
  table_widgets(c, "puffs (opacity over time)", p.animation);
  bool released = p.age.has_value();
  if (ImGui::Checkbox("release the paint", &released)) p.age = released ? std::optional<glm::vec2>(glm::vec2(0.f, 4.f)) : std::nullopt;
  track(c, "release the paint");
  if (p.age) {
    ImGui::DragFloatRange2("age from / to", &p.age->x, &p.age->y, 0.02f, 0.f, 1e6f, "%.2f");
    track(c, "age from / to");
  }
  bool detail = p.detail.has_value();
  if (ImGui::Checkbox("dual texture", &detail)) p.detail = detail ? std::optional<DetailSpec>(DetailSpec{}) : std::nullopt;
  track(c, "dual texture");
  if (p.detail) {
    DetailSpec& d = *p.detail;
    ImGui::PushID("detail");
    name_combo(c, "pattern", d.pattern, detail_pattern_names());
    std::string mode = kDetailModeNames[int(d.mode)];
    if (name_combo(c, "mode", mode, {kDetailModeNames[0], kDetailModeNames[1]})) d.mode = mode == "over" ? DetailMode::Over : DetailMode::Replace;
    ImGui::DragInt("cells", &d.cells, 0.1f, 1, d.size / 2);
    ImGui::DragFloat2("tiles", &d.tiles.x, 0.05f, 0.01f, 1000.f, "%.2f");
    ImGui::ColorEdit4("colour", &d.colour.x);
    table_widgets(c, "its own puffs", d.animation);
    ImGui::PopID();
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Paint");
  Console::Memory& m = c.memory;
  if (std::none_of(p.surfaces.begin(), p.surfaces.end(), [&](const TerminationSurface& s) { return s.id == m.paint_surface; }) && !p.surfaces.empty())
    m.paint_surface = p.surfaces.front().id;
  std::vector<std::string> ids;
  for (const TerminationSurface& s : p.surfaces) ids.push_back(std::to_string(s.id) + (s.kind == SurfaceKind::Face ? std::string(" (") + kBoxFaceNames[s.face] + ")" : ""));
  std::string current;
  for (std::size_t i = 0; i < p.surfaces.size(); ++i)
    if (p.surfaces[i].id == m.paint_surface) current = ids[i];
  if (name_combo(c, "surface", current, ids))
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == current) m.paint_surface = p.surfaces[i].id;
  std::string mode = kPaintModeNames[int(m.brush.mode)];
  if (name_combo(c, "brush mode", mode, mode_names()))
    m.brush.mode = PaintMode(std::find(mode_names().begin(), mode_names().end(), mode) - mode_names().begin());
  ImGui::DragFloat("radius", &m.brush.radius, 0.001f, 0.001f, 0.5f, "%.3f");
  ImGui::ColorEdit4("paint", &m.brush.colour.x);
  if (m.brush.mode == PaintMode::Fade) ImGui::DragFloat("fade", &m.brush.fade, 0.005f, 0.f, 1.f, "%.3f");
  ImGui::Checkbox("paint in the view", &m.paint_in_view);
  track(c, "paint in the view");
  if (!c.state.clip_from_world) {
    ImGui::TextDisabled("(over the desktop and simulator windows)");
  } else if (m.paint_in_view) {
    ImGui::TextWrapped("Drag over surface %d in the view to paint it.", m.paint_surface);
    paint_in_view(c, p);
  }
  const auto painted = std::find_if(p.inflow.begin(), p.inflow.end(), [&](const InflowSpec& t) { return t.surface == m.paint_surface; });
  if (painted != p.inflow.end() && !painted->strokes.empty()) {
    if (ImGui::Button("Undo the last stroke")) painted->strokes.pop_back();
    track(c, "Undo the last stroke");
  }
}

}  // namespace fc
