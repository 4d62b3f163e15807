#include "master/cli/scene_source.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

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
  app.add_flag("--illuminated", s.illuminated, "draw the lines as texture-shaded illuminated lines instead of tubes");
  app.add_option("--halo", s.halo, "halos around illuminated lines: none, invisible, opaque or colored (implies --illuminated)")
      ->check(CLI::IsMember({"none", "invisible", "opaque", "colored"}));
  app.add_option("--guard-band", s.guard_band, "pixels rendered beyond each edge for screen-space passes (default: the outline width)")
      ->check(CLI::Range(0, 256));
  app.add_flag("--legend", s.legend, "a colour legend: the colour map's bar with its attribute's name and range (also the scene's \"render\": {\"legend\": true})");
  app.add_option("--range", s.range, "LO HI: the attribute values the colour map spans (default: the scene's, else the 1st to 99th percentile of the lines')")
      ->expected(2);
  app.add_option("--cache", s.cache, "geometry cache folder (default: $XDG_CACHE_HOME/flowcave or ~/.cache/flowcave; none: off)");
}

SceneSpec scene_spec_of(SceneSource& s) {
  SceneSpec spec = mesh_scene_spec(s.mesh);
  RenderSpec& r = spec.render;
  if (!s.colormap.empty()) r.material.colormap = s.colormap;
  if (!s.transparency.empty()) r.transparency = *value_of(kTransparencyNames, s.transparency);
  if (s.sigma > 0.f) {
    r.material.sigma = s.sigma;
    if (s.transparency.empty() && r.transparency == RenderStyle::Transparency::Opaque) r.transparency = RenderStyle::Transparency::Mboit;
  }
  if (s.outlines) r.outlines = true;
  if (s.moments) r.moments = s.moments;
  if (s.trigonometric) r.trigonometric = true;
  if ((s.illuminated || !s.halo.empty()) && !r.lines) r.lines = LineDrawing{};
  if (!s.halo.empty()) r.lines->style.halo = *value_of(kHaloModeNames, s.halo);
  if (s.guard_band >= 0) r.guard_band = s.guard_band;
  if (s.legend) r.legend = true;
  if (s.range.size() == 2) {
    if (!(std::isfinite(s.range[0]) && std::isfinite(s.range[1]) && s.range[0] < s.range[1])) throw std::invalid_argument("--range: must be LO HI with LO < HI");
    r.range = glm::vec2(s.range[0], s.range[1]);
  }
  return scene_spec_from_json(to_json(spec));
}

SessionOptions session_options_of(SceneSource& s) {
  SessionOptions o;
  o.spec = scene_spec_of(s);
  o.cache = s.cache;
  o.backend = s.mesh.trace.backend;
  return o;
}

void report_color_range(const Scene& scene, const SceneSpec& spec) {
  const ValueRange& r = scene.color_range;
  if (r.attribute.empty() || spec.render.material.color || spec.render.color_by_depth) return;
  const glm::vec2 mapped = mapped_range(r, spec.render.range);
  if (spec.render.range) {
    std::fprintf(stderr, "flowcave: colour: %s over %.4g .. %.4g (the scene's range; the lines span %.4g .. %.4g)\n", r.attribute.c_str(), mapped.x, mapped.y, r.min, r.max);
  } else {
    std::fprintf(stderr, "flowcave: colour: %s over %.4g .. %.4g (1st to 99th percentile of %.4g .. %.4g)\n", r.attribute.c_str(), mapped.x, mapped.y, r.min, r.max);
  }
}

BuiltScene build_scene(SceneSource& s, const Backend& backend) { return build_scene(scene_spec_of(s), s.cache, backend); }

}  // namespace fc
