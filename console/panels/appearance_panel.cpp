// Appearance: the transparency technique and its moments, opacity, outlines, illuminated
// lines and halos, pulses, line AO and density peeling, lights, background and depth cues.
#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

void appearance_panel(PanelContext& c) {
  RenderSpec& r = c.spec.render;
  Material& m = r.material;
  enum_combo(c, "transparency", r.transparency, kTransparencyNames);
  if (r.transparency == RenderStyle::Transparency::Mboit) {
    const NameTable<int, 3> moments{{{4, "4"}, {6, "6"}, {8, "8"}}};
    enum_combo(c, "moments", r.moments, moments);
    ImGui::Checkbox("trigonometric", &r.trigonometric);
    track(c, "trigonometric");
  }
  if (r.transparency != RenderStyle::Transparency::Opaque) {
    ImGui::DragFloat("sigma (absorption per unit)", &m.sigma, 0.5f, 0.f, 10000.f, "%.2f");
    track(c, "sigma");
    ImGui::SliderFloat("alpha", &m.alpha, 0.f, 1.f);
    track(c, "alpha");
  }
  ImGui::SliderFloat("roughness", &m.roughness, 0.01f, 1.f);
  track(c, "roughness");
  ImGui::Checkbox("outlines", &r.outlines);
  track(c, "outlines");
  ImGui::ColorEdit4("background", &r.background.x);
  track(c, "background");

  if (ImGui::CollapsingHeader("Illuminated lines and halos")) {
    bool lines = r.lines.has_value();
    if (ImGui::Checkbox("draw as illuminated lines", &lines)) {
      if (lines) r.lines = LineDrawing{};
      else r.lines.reset();
    }
    track(c, "draw as illuminated lines");
    if (r.lines) {
      LineStyle& s = r.lines->style;
      ImGui::DragFloat("width", &s.width, 0.05f, 0.1f, 64.f);
      track(c, "width");
      ImGui::Checkbox("width in world units", &s.world_width);
      enum_combo(c, "halo", s.halo, kHaloModeNames);
      if (s.halo != HaloMode::None) {
        ImGui::SliderFloat("halo ratio", &s.halo_ratio, 1.f, 8.f);
        track(c, "halo ratio");
        if (s.halo == HaloMode::Colored) ImGui::ColorEdit3("halo colour", &s.halo_color.x);
      }
      ImGui::SliderFloat("ambient", &s.shading.ambient, 0.f, 1.f);
      ImGui::SliderFloat("diffuse", &s.shading.diffuse, 0.f, 1.f);
      ImGui::SliderFloat("specular", &s.shading.specular, 0.f, 1.f);
      ImGui::SliderFloat("shininess", &s.shading.shininess, 1.f, 256.f);
      text_field(c, "line colour attribute", r.lines->color_attribute);
      text_field(c, "line opacity attribute", r.lines->opacity_attribute);
    }
  }
  if (ImGui::CollapsingHeader("Pulses")) {
    bool on = r.pulse.has_value();
    if (ImGui::Checkbox("pulses along the lines", &on)) {
      if (on) r.pulse = Pulse{};
      else r.pulse.reset();
    }
    track(c, "pulses along the lines");
    if (r.pulse) {
      enum_combo(c, "pulse", r.pulse->mode, kPulseModeNames);
      ImGui::DragFloat("length", &r.pulse->length, 0.002f, 0.f, 100.f);
      track(c, "pulse length");
      ImGui::DragFloat("spacing", &r.pulse->spacing, 0.002f, 0.f, 100.f);
      track(c, "pulse spacing");
      ImGui::Checkbox("modulate the width (else the opacity)", &r.pulse_width);
      if (r.lines) ImGui::Checkbox("one value per segment", &r.pulse_per_segment);
    }
  }
  if (ImGui::CollapsingHeader("Ambient occlusion")) {
    bool on = r.ao.has_value();
    if (ImGui::Checkbox("line AO", &on)) {
      if (on) r.ao = LineAoParams{};
      else r.ao.reset();
    }
    track(c, "line AO");
    if (r.ao) {
      ImGui::SliderInt("voxels", &r.ao->voxels, 16, 512);
      ImGui::SliderFloat("distance (voxels)", &r.ao->max_distance, 1.f, 64.f);
      ImGui::SliderInt("coarsen", &r.ao->coarsen, 1, 8);
      ImGui::SliderFloat("strength", &m.ao_strength, 0.f, 1.f);
      track(c, "strength");
      bool peeling = m.ao_opacity_map.size() >= 2;
      if (ImGui::Checkbox("density peeling (opacity over occlusion)", &peeling)) {
        if (peeling) m.ao_opacity_map = {1.f, 0.1f};
        else m.ao_opacity_map.clear();
      }
      if (peeling) curve_editor(c, "density peeling curve", m.ao_opacity_map, 60.f);
    }
  }
  if (ImGui::CollapsingHeader("Lights")) {
    ImGui::Checkbox("headlight", &r.lighting.headlight);
    track(c, "headlight");
    for (std::size_t i = 0; i < r.lighting.lights.size(); ++i) {
      ImGui::PushID(int(i));
      PointLight& l = r.lighting.lights[i];
      ImGui::DragFloat3("position", &l.position.x, 0.05f);
      ImGui::ColorEdit3("colour", &l.color.x);
      ImGui::DragFloat("intensity", &l.intensity, 0.05f, 0.f, 1000.f);
      if (ImGui::Button("remove light")) r.lighting.lights.erase(r.lighting.lights.begin() + long(i));
      ImGui::PopID();
    }
    if (r.lighting.lights.size() < std::size_t(kMaxPointLights) && ImGui::Button("add light")) r.lighting.lights.push_back(PointLight{{0.f, 2.f, 2.f}, {1.f, 1.f, 1.f}, 4.f});
  }
  if (ImGui::CollapsingHeader("Depth")) {
    ImGui::DragFloat("depth cut-off", &r.depth_cutoff, 0.01f, 0.f, 1000.f);
    track(c, "depth cut-off");
    bool fading = r.depth_opacity.size() >= 2;
    if (ImGui::Checkbox("opacity over depth", &fading)) {
      if (fading) r.depth_opacity = {1.f, 0.2f};
      else r.depth_opacity.clear();
    }
    if (fading) curve_editor(c, "depth opacity curve", r.depth_opacity, 50.f);
    ImGui::Checkbox("colour by depth", &r.color_by_depth);
  }
}

}  // namespace fc
