// Seeds: where the traced lines start: a random box, a line rake, a plane rake or a file.
#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

namespace {
// The domain's box (the default of every placement) from the scene's built-in dims.
std::array<float, 6> default_box(const SceneSpec& s) {
  return {0.f, 0.f, 0.f, float(std::max(s.data.dims.x - 1, 1)), float(std::max(s.data.dims.y - 1, 1)), float(std::max(s.data.dims.z - 1, 1))};
}

bool floats(PanelContext& c, const char* label, float* v, int n) {
  bool changed = false;
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  for (int i = 0; i < n; i += 3) {
    ImGui::PushID(i);
    changed |= ImGui::DragFloat3(i == 0 ? "from" : i == 3 ? (n == 6 ? "to" : "u") : "v", v + i, 0.05f);
    track(c, std::string(label) + "/" + std::to_string(i / 3));
    ImGui::PopID();
  }
  ImGui::PopID();
  return changed;
}
}  // namespace

void seeds_panel(PanelContext& c) {
  SeedingSpec& s = c.spec.seeding;
  if (enum_combo(c, "placement", s.placement, kSeedPlacementNames)) {
    const std::array<float, 6> b = default_box(c.spec);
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
      if (sub_box) s.box = default_box(c.spec);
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
  if (s.placement == SeedPlacement::File) {
    if (c.memory.seed_file.empty()) c.memory.seed_file = s.file;
    if (text_field(c, "seed file", c.memory.seed_file)) s.file = c.memory.seed_file;
  }
}

}  // namespace fc
