// Seeds: where the traced lines start: a random box, a line rake, a plane rake or a file.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

namespace {
// The data's box, where a new rake, plane or sub-box starts.
std::array<float, 6> default_box(const ConsoleState& s) {
  return {s.domain_lo.x, s.domain_lo.y, s.domain_lo.z, s.domain_hi.x, s.domain_hi.y, s.domain_hi.z};
}

bool floats(PanelContext& c, const char* label, float* v, int n) {
  const float speed = std::max(0.001f, 0.005f * glm::length(c.state.domain_hi - c.state.domain_lo));
  bool changed = false;
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  for (int i = 0; i < n; i += 3) {
    ImGui::PushID(i);
    changed |= ImGui::DragFloat3(i == 0 ? "from" : i == 3 ? (n == 6 ? "to" : "u") : "v", v + i, speed);
    track(c, std::string(label) + "/" + std::to_string(i / 3));
    ImGui::PopID();
  }
  ImGui::PopID();
  return changed;
}
// Handles on the seeding geometry in the 3D view the console is drawn over: the rake's end
// points, the plane's corner and the ends of its two sides, the box's two corners. A handle
// is dragged in the plane parallel to the screen through it.
void seed_handles(PanelContext& c) {
  if (!c.state.clip_from_world) return;
  SeedingSpec& s = c.spec.seeding;
  float* values = nullptr;
  std::vector<glm::vec3> points;
  std::vector<std::pair<int, int>> edges;
  if (s.placement == SeedPlacement::LineRake && s.rake) {
    values = s.rake->data();
    points = {{values[0], values[1], values[2]}, {values[3], values[4], values[5]}};
    edges = {{0, 1}};
  } else if (s.placement == SeedPlacement::PlaneRake && s.plane) {
    values = s.plane->data();
    const glm::vec3 o(values[0], values[1], values[2]), u(values[3], values[4], values[5]), v(values[6], values[7], values[8]);
    points = {o, o + u, o + v};
    edges = {{0, 1}, {0, 2}};
  } else if (s.placement == SeedPlacement::Random && s.box) {
    values = s.box->data();
    points = {{values[0], values[1], values[2]}, {values[3], values[4], values[5]}};
    edges = {{0, 1}};
  } else {
    return;
  }
  const glm::mat4& m = *c.state.clip_from_world;
  const glm::vec4 vp = c.state.viewport;
  auto project = [&](const glm::vec3& p) -> std::optional<glm::vec3> {
    const glm::vec4 q = m * glm::vec4(p, 1.f);
    if (!(q.w > 0.f)) return std::nullopt;
    const glm::vec3 n = glm::vec3(q) / q.w;
    return glm::vec3(vp.x + (0.5f * n.x + 0.5f) * vp.z, vp.y + (0.5f - 0.5f * n.y) * vp.w, n.z);
  };
  auto unproject = [&](ImVec2 at, float depth) {
    const glm::vec4 n((at.x - vp.x) / vp.z * 2.f - 1.f, 1.f - (at.y - vp.y) / vp.w * 2.f, depth, 1.f);
    const glm::vec4 w = glm::inverse(m) * n;
    return glm::vec3(w) / w.w;
  };
  std::vector<std::optional<glm::vec3>> screen;
  for (const glm::vec3& p : points) screen.push_back(project(p));
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int hovered = -1;
  float best = 10.f * 10.f;
  for (std::size_t i = 0; i < screen.size(); ++i) {
    if (!screen[i]) continue;
    const float dx = screen[i]->x - mouse.x, dy = screen[i]->y - mouse.y;
    if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, hovered = int(i);
    c.rects["seed handle/" + std::to_string(i)] = {screen[i]->x - 1.f, screen[i]->y - 1.f, screen[i]->x + 1.f, screen[i]->y + 1.f};
  }
  int& dragging = c.memory.dragging_handle;
  const bool over_console = ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow);
  if (hovered >= 0 && !over_console && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) dragging = hovered;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging = -1;
  if ((hovered >= 0 && !over_console) || dragging >= 0) ImGui::CaptureMouseFromApp(true);  // not the navigation's
  if (dragging >= 0 && std::size_t(dragging) < points.size() && screen[std::size_t(dragging)]) {
    const glm::vec3 p = unproject(mouse, screen[std::size_t(dragging)]->z);
    if (s.placement == SeedPlacement::PlaneRake) {  // the corner moves the plane; a side's end changes that side
      const glm::vec3 o = points[0];
      if (dragging == 0) values[0] = p.x, values[1] = p.y, values[2] = p.z;
      else for (int k = 0; k < 3; ++k) values[3 * dragging + k] = p[k] - o[k];
    } else {
      for (int k = 0; k < 3; ++k) values[3 * dragging + k] = p[k];
    }
  }
  ImDrawList& draw = *ImGui::GetForegroundDrawList();
  for (const auto& [a, b] : edges)
    if (screen[std::size_t(a)] && screen[std::size_t(b)])
      draw.AddLine(ImVec2(screen[std::size_t(a)]->x, screen[std::size_t(a)]->y), ImVec2(screen[std::size_t(b)]->x, screen[std::size_t(b)]->y), IM_COL32(255, 210, 90, 200), 2.f);
  for (std::size_t i = 0; i < screen.size(); ++i)
    if (screen[i])
      draw.AddCircleFilled(ImVec2(screen[i]->x, screen[i]->y), int(i) == dragging || int(i) == hovered ? 8.f : 6.f, IM_COL32(255, 210, 90, 255));
}
}  // namespace

void seeds_panel(PanelContext& c) {
  SeedingSpec& s = c.spec.seeding;
  if (enum_combo(c, "placement", s.placement, kSeedPlacementNames)) {
    const std::array<float, 6> b = default_box(c.state);
    if (s.placement == SeedPlacement::LineRake && !s.rake) s.rake = std::array<float, 6>{b[0], (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, b[3], (b[1] + b[4]) / 2, (b[2] + b[5]) / 2};
    if (s.placement == SeedPlacement::PlaneRake && !s.plane)
      s.plane = std::array<float, 9>{b[0], b[1], (b[2] + b[5]) / 2, b[3] - b[0], 0.f, 0.f, 0.f, b[4] - b[1], 0.f};
    if (s.placement == SeedPlacement::File && s.file.empty()) s.file = "seeds.txt";
  }
  if (s.placement == SeedPlacement::Random || s.placement == SeedPlacement::LineRake) {
    int count = int(std::min<std::uint64_t>(s.count, 1000000));
    if (ImGui::DragInt("count", &count, 5.f, 1, 1000000)) s.count = std::uint64_t(std::max(count, 1));
    track(c, "count");
  }
  if (s.placement == SeedPlacement::Random) {
    int seed = int(std::min<std::uint64_t>(s.random_seed, 1u << 30));
    if (ImGui::InputInt("random seed", &seed)) s.random_seed = std::uint64_t(std::max(seed, 0));
    track(c, "random seed");
    bool sub_box = s.box.has_value();
    if (ImGui::Checkbox("a sub-box (else the domain)", &sub_box)) {
      if (sub_box) s.box = default_box(c.state);
      else s.box.reset();
    }
    track(c, "a sub-box (else the domain)");
    if (s.box) floats(c, "box", s.box->data(), 6);
  }
  if (s.placement == SeedPlacement::LineRake && s.rake) floats(c, "rake", s.rake->data(), 6);
  if (s.placement == SeedPlacement::PlaneRake && s.plane) {
    floats(c, "plane: origin, u, v", s.plane->data(), 9);
    int res[2] = {s.plane_resolution.x, s.plane_resolution.y};
    if (ImGui::DragInt2("resolution", res, 0.2f, 1, 1000)) s.plane_resolution = {res[0], res[1]};
    track(c, "resolution");
  }
  if (c.state.clip_from_world) ImGui::TextDisabled("drag the handles in the view to move the seeds");
  seed_handles(c);
  if (s.placement == SeedPlacement::File) {
    if (c.memory.seed_file.empty()) c.memory.seed_file = s.file;
    if (text_field(c, "seed file", c.memory.seed_file)) s.file = c.memory.seed_file;
  }
}

}  // namespace fc
