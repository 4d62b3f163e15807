#pragma once
// The look of a scene, apart from its geometry: the render style, the lights, and the material
// of every surface and line surface (in the scene's order) with the lines' style. The master
// sends a new style version when only the look changed (DESIGN.md, "Sessions change while they
// run"): renderers apply it in the next frame without uploading any geometry again.
#include <cstdint>
#include <vector>

#include "core/inflow_texture.h"
#include "core/render_style.h"
#include "core/scene.h"

namespace fc {

struct SceneStyle {
  std::uint64_t version = 0;
  RenderStyle view;
  Lighting lighting;
  std::vector<Material> surfaces;      // one per Scene::surfaces
  std::vector<Material> lines;         // one per Scene::lines
  std::vector<LineStyle> line_styles;  // one per Scene::lines
  // The implicit flow volume's look: per termination surface its inflow texture (§5.1; a
  // stroke is a new style, one small texture uploaded again), and the rest of how it is drawn
  // (core/volume_look.h: density, animation table, release age, dual texture).
  using Inflow = SurfaceInflow;
  std::vector<Inflow> inflow;
  VolumeLook volume_look;
  bool operator==(const SceneStyle&) const = default;
};

// The style a scene carries itself (its materials, line styles and lights) with `view`.
SceneStyle style_of(const Scene& scene, const RenderStyle& view, std::uint64_t version);

// Throws std::invalid_argument when the style does not fit the scene (another number of
// surfaces or line surfaces), or a material, light or line style is invalid.
void validate(const SceneStyle& style, const Scene& scene);
// The checks that need no scene: enum values, counts, lights, line shading.
void validate(const SceneStyle& style);

}  // namespace fc
