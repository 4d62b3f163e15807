#include "core/scene_style.h"

#include <stdexcept>
#include <string>

namespace fc {

SceneStyle style_of(const Scene& scene, const RenderStyle& view, std::uint64_t version) {
  SceneStyle s;
  s.version = version;
  s.view = view;
  s.lighting = scene.lighting;
  for (const Surface& surface : scene.surfaces) s.surfaces.push_back(surface.material);
  for (const LineSurface& l : scene.lines) {
    s.lines.push_back(l.material);
    s.line_styles.push_back(l.style);
  }
  s.inflow = scene.inflow;
  s.volume_look = scene.volume_look;
  return s;
}

void validate(const SceneStyle& s) {
  const RenderStyle& v = s.view;
  if (unsigned(v.transparency) > unsigned(RenderStyle::Transparency::Exact)) throw std::invalid_argument("style: unknown transparency technique");
  if (v.moments != 4 && v.moments != 6 && v.moments != 8) throw std::invalid_argument("style: MBOIT moments must be 4, 6 or 8, not " + std::to_string(v.moments));
  if (v.guard_band < 0 || v.guard_band > 256) throw std::invalid_argument("style: guard band " + std::to_string(v.guard_band) + " is not in 0..256");
  if (unsigned(v.pulse.mode) > unsigned(PulseMode::Dash)) throw std::invalid_argument("style: unknown pulse mode");
  if (unsigned(v.legend_corner) > unsigned(RenderStyle::Corner::TopLeft)) throw std::invalid_argument("style: unknown legend corner");
  if (s.lines.size() != s.line_styles.size()) throw std::invalid_argument("style: " + std::to_string(s.lines.size()) + " line materials but " +
                                                                         std::to_string(s.line_styles.size()) + " line styles");
  if (s.lighting.lights.size() > std::size_t(kMaxPointLights)) throw std::invalid_argument("style: more than " + std::to_string(kMaxPointLights) + " lights");
  for (std::size_t i = 0; i < s.lines.size(); ++i) validate_line_look(s.lines[i], s.line_styles[i], "style lines " + std::to_string(i) + ": ");
  try {
    validate(s.volume_look);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("style: ") + e.what());
  }
}

void validate(const SceneStyle& s, const Scene& scene) {
  validate(s);
  if (s.surfaces.size() != scene.surfaces.size() || s.lines.size() != scene.lines.size()) {
    throw std::invalid_argument("style " + std::to_string(s.version) + " is for " + std::to_string(s.surfaces.size()) + " surfaces and " +
                                std::to_string(s.lines.size()) + " line surfaces; scene " + std::to_string(scene.version) + " has " +
                                std::to_string(scene.surfaces.size()) + " and " + std::to_string(scene.lines.size()));
  }
  for (std::size_t i = 0; i < s.surfaces.size(); ++i) {
    validate_surface_material(s.surfaces[i], scene.surfaces[i].distance_table.size != 0, "style surface " + std::to_string(i) + ": ");
  }
}

}  // namespace fc
