// Glyphs (geometric-flow paper §3.2): the glyph transfer function's stops, each a built-in
// shape or a polygon edited by dragging its vertices in a 2D canvas (right click: flat or
// smooth; add and remove vertices in every stop at once, so they keep morphing), the morph
// mode and the attribute that drives it, a strip previewing the cross-section at evenly
// spaced values, and the longitudinal radius and opacity kernels as editable curves.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <imgui.h>

#include "console/panel_context.h"
#include "core/longitudinal_kernel.h"

namespace fc {

namespace {
const NameTable<MorphMode, 3> kMorphNames{{{MorphMode::Continuous, "continuous"}, {MorphMode::Instant, "instant"}, {MorphMode::Threshold, "threshold"}}};
const std::vector<std::string> kShapes{"circle", "ellipse", "triangle", "quad", "star", "ribbon"};

Glyph shape(const std::string& name, int n) {
  if (name == "ellipse") return make_ellipse(n, 1.f, 0.5f);
  if (name == "triangle") return make_triangle(std::max(n, 3));
  if (name == "quad") return make_quad(std::max(n, 4));
  if (name == "star") return make_star(n + n % 2);
  if (name == "ribbon") return make_ribbon(n + n % 2);
  return make_circle(n);
}

// Canvas coordinates: glyph space [-1.4, 1.4]^2, y to the right and z up.
struct Canvas {
  ImVec2 origin;
  float size;
  ImVec2 to_screen(glm::vec2 p) const { return ImVec2(origin.x + (p.x / 2.8f + 0.5f) * size, origin.y + (0.5f - p.y / 2.8f) * size); }
  glm::vec2 to_glyph(ImVec2 s) const { return {((s.x - origin.x) / size - 0.5f) * 2.8f, (0.5f - (s.y - origin.y) / size) * 2.8f}; }
};

void draw_glyph(ImDrawList& draw, const Glyph& g, ImVec2 centre, float scale, ImU32 colour) {
  const std::size_t n = g.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec2 a = g.points[i], b = g.points[(i + 1) % n];
    draw.AddLine(ImVec2(centre.x + a.x * scale, centre.y - a.y * scale), ImVec2(centre.x + b.x * scale, centre.y - b.y * scale), colour, 1.5f);
  }
}

// The polygon canvas of one stop; true when it changed.
bool polygon_canvas(PanelContext& c, std::vector<GlyphStop>& stops, int stop) {
  Glyph& g = stops[std::size_t(stop)].glyph;
  const float size = std::min(ImGui::CalcItemWidth(), 240.f);
  const Canvas canvas{ImGui::GetCursorScreenPos(), size};
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.AddRectFilled(canvas.origin, ImVec2(canvas.origin.x + size, canvas.origin.y + size), IM_COL32(28, 30, 38, 255));
  draw.AddLine(canvas.to_screen({-1.4f, 0.f}), canvas.to_screen({1.4f, 0.f}), IM_COL32(70, 70, 80, 255));
  draw.AddLine(canvas.to_screen({0.f, -1.4f}), canvas.to_screen({0.f, 1.4f}), IM_COL32(70, 70, 80, 255));
  ImGui::InvisibleButton("glyph canvas", ImVec2(size, size), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  track(c, "glyph canvas");
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  auto nearest = [&] {
    int best = -1;
    float d2 = 12.f * 12.f;
    for (std::size_t i = 0; i < g.points.size(); ++i) {
      const ImVec2 p = canvas.to_screen(g.points[i]);
      const float d = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
      if (d < d2) d2 = d, best = int(i);
    }
    return best;
  };
  bool changed = false;
  if (ImGui::IsItemActivated() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    c.memory.dragging_vertex = nearest();
    if (c.memory.dragging_vertex >= 0) c.memory.selected_vertex = c.memory.dragging_vertex;
  }
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    const int v = nearest();
    if (v >= 0) {
      VertexKind& k = g.kinds[std::size_t(v)];
      k = k == VertexKind::Flat ? VertexKind::Smooth : VertexKind::Flat;
      changed = true;
    }
  }
  if (ImGui::IsItemActive() && c.memory.dragging_vertex >= 0 && std::size_t(c.memory.dragging_vertex) < g.points.size()) {
    glm::vec2 p = canvas.to_glyph(mouse);
    p = glm::clamp(p, glm::vec2(-1.4f), glm::vec2(1.4f));
    if (g.points[std::size_t(c.memory.dragging_vertex)] != p) g.points[std::size_t(c.memory.dragging_vertex)] = p, changed = true;
  }
  if (!ImGui::IsItemActive()) c.memory.dragging_vertex = -1;
  const std::size_t n = g.points.size();
  for (std::size_t i = 0; i < n; ++i) draw.AddLine(canvas.to_screen(g.points[i]), canvas.to_screen(g.points[(i + 1) % n]), IM_COL32(235, 235, 245, 255), 2.f);
  for (std::size_t i = 0; i < n; ++i) {
    const ImVec2 p = canvas.to_screen(g.points[i]);
    const ImU32 col = int(i) == c.memory.selected_vertex ? IM_COL32(255, 200, 80, 255) : IM_COL32(120, 190, 255, 255);
    if (g.kinds[i] == VertexKind::Flat) draw.AddRectFilled(ImVec2(p.x - 4, p.y - 4), ImVec2(p.x + 4, p.y + 4), col);
    else draw.AddCircleFilled(p, 4.5f, col);
    c.rects["glyph vertex/" + std::to_string(i)] = {p.x - 1, p.y - 1, p.x + 1, p.y + 1};
  }
  // Adding or removing a vertex does it in every stop, at the same index, so they still morph.
  const int sel = std::clamp(c.memory.selected_vertex, 0, int(n) - 1);
  if (ImGui::Button("add vertex")) {
    for (GlyphStop& s : stops) {
      const std::size_t m = s.glyph.points.size(), i = std::size_t(sel) % m;
      s.glyph.points.insert(s.glyph.points.begin() + long(i) + 1, 0.5f * (s.glyph.points[i] + s.glyph.points[(i + 1) % m]));
      s.glyph.kinds.insert(s.glyph.kinds.begin() + long(i) + 1, VertexKind::Smooth);
    }
    changed = true;
  }
  track(c, "add vertex");
  ImGui::SameLine();
  if (ImGui::Button("remove vertex") && n > 3) {
    for (GlyphStop& s : stops) {
      if (std::size_t(sel) >= s.glyph.points.size()) continue;
      s.glyph.points.erase(s.glyph.points.begin() + sel);
      s.glyph.kinds.erase(s.glyph.kinds.begin() + sel);
    }
    changed = true;
  }
  track(c, "remove vertex");
  ImGui::SameLine();
  ImGui::TextDisabled("right click: flat/smooth");
  return changed;
}

void kernel_editor(PanelContext& c, const char* label, LongitudinalKernel& k) {
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  if (enum_combo(c, (std::string(label) + " shape").c_str(), k.shape, kKernelShapeNames) && k.shape == KernelShape::Table && k.table.size() < 2)
    k.table = {1.f, 0.6f, 1.f, 0.6f, 1.f, 0.6f, 1.f, 0.6f};
  if (k.shape == KernelShape::Ramps) {
    ImGui::SliderInt("ramps", &k.ramps, 1, 32);
    track(c, std::string(label) + " ramps");
  }
  ImGui::SliderFloat("floor", &k.floor, 0.f, 1.f);
  track(c, std::string(label) + " floor");
  if (k.shape == KernelShape::Table) {
    curve_editor(c, (std::string(label) + " table").c_str(), k.table, 60.f);
  } else {
    try {
      const std::vector<float> curve = sample_kernel(k, 64);
      ImGui::PlotLines("##curve", curve.data(), int(curve.size()), 0, nullptr, 0.f, 1.f, ImVec2(ImGui::CalcItemWidth(), 40.f));
    } catch (const std::invalid_argument& e) {
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", e.what());
    }
  }
  ImGui::PopID();
}
}  // namespace

void glyphs_panel(PanelContext& c) {
  ExtrudeParams& e = c.spec.extrusion.params;
  GlyphTransferFunction& tf = e.glyphs;
  ImGui::Checkbox("ribbons between neighbouring lines' vertices", &c.spec.extrusion.ribbons);
  track(c, "ribbons");
  enum_combo(c, "morph", tf.mode, kMorphNames);
  if (tf.mode == MorphMode::Instant) {
    ImGui::SliderFloat("instant value", &tf.instant, 0.f, 1.f);
    track(c, "instant value");
  }
  text_field(c, "glyph attribute", e.glyph_attribute);
  ImGui::DragFloat("radius", &e.radius, 0.0005f, 1e-5f, 10.f, "%.4f", ImGuiSliderFlags_Logarithmic);
  track(c, "radius");
  if (tf.stops.empty()) tf.stops.push_back({0.f, make_circle(16)});
  int& stop = c.memory.selected_stop;
  stop = std::clamp(stop, 0, int(tf.stops.size()) - 1);
  for (std::size_t i = 0; i < tf.stops.size(); ++i) {
    ImGui::PushID(int(i));
    if (ImGui::RadioButton("##stop", stop == int(i))) stop = int(i);
    track(c, "stop/" + std::to_string(i));
    ImGui::SameLine();
    ImGui::SliderFloat("stop value", &tf.stops[i].value, 0.f, 1.f);
    track(c, "stop value/" + std::to_string(i));
    ImGui::PopID();
  }
  if (ImGui::Button("add stop")) {
    GlyphStop s = tf.stops.back();
    s.value = std::min(1.f, s.value + 0.25f);
    if (tf.stops.size() >= 2 || s.value > tf.stops.back().value) tf.stops.push_back(s);
    else tf.stops.back().value = 0.f, tf.stops.push_back({1.f, s.glyph});
    stop = int(tf.stops.size()) - 1;
  }
  track(c, "add stop");
  ImGui::SameLine();
  if (ImGui::Button("remove stop") && tf.stops.size() > 1) {
    tf.stops.erase(tf.stops.begin() + stop);
    stop = std::max(0, stop - 1);
  }
  track(c, "remove stop");
  std::string chosen = "polygon";
  std::vector<std::string> shapes = kShapes;
  shapes.push_back("polygon");
  if (name_combo(c, "shape", chosen, shapes) && chosen != "polygon")
    tf.stops[std::size_t(stop)].glyph = shape(chosen, int(tf.stops[std::size_t(stop)].glyph.points.size()));
  polygon_canvas(c, tf.stops, stop);

  // The cross-section at evenly spaced attribute values, as the extrusion will morph it.
  ImGui::TextUnformatted("preview over the attribute, 0 to 1");
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float cell = std::min(ImGui::CalcItemWidth() / 7.f, 40.f);
  ImGui::Dummy(ImVec2(cell * 7.f, cell));
  try {
    validate(tf);
    for (int i = 0; i < 7; ++i)
      draw_glyph(*ImGui::GetWindowDrawList(), glyph_at(tf, float(i) / 6.f), ImVec2(at.x + cell * (float(i) + 0.5f), at.y + cell * 0.5f), cell * 0.38f,
                 IM_COL32(200, 220, 255, 255));
  } catch (const std::invalid_argument& err) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", err.what());
  }
  ImGui::Separator();
  text_field(c, "kernel attribute", e.kernel_attribute);
  kernel_editor(c, "radius kernel", e.radius_kernel);
  kernel_editor(c, "opacity kernel", e.opacity_kernel);
}

}  // namespace fc
