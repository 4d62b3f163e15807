#include "master/cli/scene_source.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "gpu/distance/traveled_distance.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

void add_scene_source_options(CLI::App& app, SceneSource& s) {
  add_mesh_source_options(app, s.mesh);
  app.add_option("--colormap", s.colormap, "transfer function: viridis, magma, coolwarm or grey (default: the scene's, else viridis)")
      ->check(CLI::IsMember({"viridis", "magma", "coolwarm", "grey"}));
  app.add_option("--sigma", s.sigma, "volumetric opacity: absorption per world unit (0: opaque), composited with MBOIT")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--transparency", s.transparency, "opaque, blended, mboit or exact (depth peeling); default: the scene's, mboit with --sigma")
      ->check(CLI::IsMember({"opaque", "blended", "mboit", "exact"}));
  app.add_flag("--outlines", s.outlines, "silhouette and crease outlines on opaque geometry");
  app.add_option("--moments", s.moments, "MBOIT moments: 4, 6 or 8 (default: the scene's, else 4)")->check(CLI::IsMember({4, 6, 8}));
  app.add_flag("--trigonometric", s.trigonometric, "MBOIT with trigonometric instead of power moments");
  app.add_option("--focus", s.mesh.focus, "focus + context: lines passing this filter (e.g. \"length>=1.2\") are opaque, the rest as the scene says");
  app.add_option("--guard-band", s.guard_band, "pixels rendered beyond each edge for screen-space passes (default: the outline width)")
      ->check(CLI::Range(0, 256));
}

BuiltScene build_scene(SceneSource& s, const Backend& backend) {
  RenderSettings settings;
  if (!s.mesh.scene.empty()) {
    const auto j = nlohmann::json::parse(read_file(s.mesh.scene), nullptr, false);  // build_mesh reports bad JSON
    if (j.is_object() && j.contains("render")) {
      try {
        apply_render_settings(j["render"], "/render", settings);
      } catch (const std::exception& e) {
        throw InputError(s.mesh.scene, e.what());
      }
    }
  }
  if (s.mesh.focus.empty()) s.mesh.focus = settings.focus;
  BuiltMesh b = build_mesh(s.mesh, backend);
  BuiltScene out;
  out.triangles = b.mesh.triangle_count() + b.focus_mesh.triangle_count();
  out.bounds = bounds_of(b.mesh);
  if (const Bounds f = bounds_of(b.focus_mesh); !f.empty) out.bounds.add(f.lo), out.bounds.add(f.hi);
  View& style = out.style;
  style = settings.view;
  Material material = settings.material;
  // The command line wins over the scene.
  if (!s.colormap.empty()) material.colormap = s.colormap;
  if (s.outlines) style.outlines = true;
  if (s.moments) style.moments = s.moments;
  if (s.trigonometric) style.trigonometric_moments = true;
  if (s.sigma > 0.f) {
    material.sigma = s.sigma;
    material.transparent = true;
  }
  if (!s.transparency.empty()) {
    material.transparent = s.transparency != "opaque";
    style.transparency = s.transparency == "blended" ? View::Transparency::Blended
                         : s.transparency == "exact" ? View::Transparency::Exact
                                                     : View::Transparency::Mboit;
  }
  style.guard_band = s.guard_band >= 0 ? s.guard_band : (style.outlines ? int(std::ceil(style.outline_width)) : 0);
  DistanceTable table;
  if (material.transparent && material.sigma > 0.f) {
    table = b.glyphs.stops.size() == 1 ? build_distance_table(b.glyphs.stops[0].glyph, 256, backend)
                                       : build_distance_table(b.glyphs, 256, 8, backend);
  }
  Scene scene = single_surface_scene(std::move(b.mesh), material, std::move(table));
  scene.lighting = settings.lighting;
  if (!b.focus_mesh.positions.empty()) {  // focus + context: the focus lines opaque
    Material focus = material;
    focus.transparent = false;
    scene.surfaces.push_back(Surface{std::move(b.focus_mesh), {}, focus});
  }
  out.scene = std::make_shared<const Scene>(std::move(scene));
  return out;
}

}  // namespace fc
