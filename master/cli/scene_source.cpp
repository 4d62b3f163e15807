#include "master/cli/scene_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/scene_cache.h"
#include "master/scene_file.h"
#include "core/serialize.h"

namespace fc {

void add_scene_source_options(CLI::App& app, SceneSource& s) {
  const std::vector<CLI::Option*> before = app.get_options();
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
  for (const CLI::Option* o : app.get_options())
    if (std::find(before.begin(), before.end(), o) == before.end() && o->get_name() != "--threads") s.key_options.push_back(o);
  app.add_option("--cache", s.cache, "geometry cache folder (default: $XDG_CACHE_HOME/flowcave or ~/.cache/flowcave; none: off)");
}

std::uint64_t scene_key(const SceneSource& s) {
  std::string text = "flowcave scene cache, format " + std::to_string(kSerializationVersion) + "\n";
  auto file_hash = [&](const std::string& path) {
    std::error_code ec;
    if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return;
    const std::string bytes = read_file(path);
    text += "file " + path + " " + std::to_string(bytes.size()) + " " + std::to_string(checksum64(std::as_bytes(std::span(bytes.data(), bytes.size())))) + "\n";
  };
  // The binary itself: any change to the code that builds scenes makes a new key.
  file_hash("/proc/self/exe");
  for (const CLI::Option* o : s.key_options) {
    text += o->get_name() + "=";
    if (o->count()) {
      for (const std::string& r : o->results()) text += r + ",";
    } else {
      text += "(default)";
    }
    text += "\n";
  }
  file_hash(s.mesh.trace.field.name_or_path);
  file_hash(s.mesh.trace.seeds.file);
  file_hash(s.mesh.lines_file);
  file_hash(s.mesh.scene);
  return checksum64(std::as_bytes(std::span(text.data(), text.size())));
}

namespace {
// The view settings of the scene file with the command line's overrides.
View finish_style(View style, const SceneSource& s) {
  if (s.outlines) style.outlines = true;
  if (s.moments) style.moments = s.moments;
  if (s.trigonometric) style.trigonometric_moments = true;
  if (!s.transparency.empty()) {
    style.transparency = s.transparency == "blended" ? View::Transparency::Blended
                         : s.transparency == "exact" ? View::Transparency::Exact
                                                     : View::Transparency::Mboit;
  }
  style.guard_band = s.guard_band >= 0 ? s.guard_band : (style.outlines ? int(std::ceil(style.outline_width)) : 0);
  return style;
}
}  // namespace

BuiltScene build_scene(SceneSource& s, const Backend& backend) {
  RenderSettings settings;
  if (!s.mesh.scene.empty()) settings = read_scene_file(s.mesh.scene).render;
  BuiltScene out;
  std::optional<SceneCache> cache;
  if (s.cache != "none") cache.emplace(s.cache.empty() ? default_cache_dir() : std::filesystem::path(s.cache));
  if (cache) {
    if (const std::size_t n = cache->remove_stale_temporaries()) std::fprintf(stderr, "flowcave: cache: removed %zu temporaries of writers that died\n", n);
  }
  if (cache) {
    out.cache_key = scene_key(s);
    CacheLookup hit = cache->load(out.cache_key);
    if (!hit.problem.empty()) std::fprintf(stderr, "flowcave: cache: %s; recomputing\n", hit.problem.c_str());
    if (hit.scene) {
      std::fprintf(stderr, "flowcave: loaded the scene from the cache (%s)\n", cache->file_for(out.cache_key).c_str());
      out.scene = std::make_shared<const Scene>(std::move(*hit.scene));
      out.from_cache = true;
      out.bounds = bounds_of(*out.scene);
      out.triangles = triangle_count(*out.scene);
      out.style = finish_style(settings.view, s);
      return out;
    }
  }
  if ((s.illuminated || !s.halo.empty()) && !settings.lines) settings.lines = LineDrawing{};
  if (!s.halo.empty()) {
    settings.lines->style.halo = s.halo == "invisible" ? HaloMode::Invisible
                                 : s.halo == "opaque"  ? HaloMode::Opaque
                                 : s.halo == "colored" ? HaloMode::Colored
                                                       : HaloMode::None;
  }
  if (s.mesh.focus.empty()) s.mesh.focus = settings.focus;
  if (settings.ao && !s.mesh.ao) {
    s.mesh.ao = true;
    s.mesh.ao_params = *settings.ao;
  }
  out.recipe = mesh_recipe(s.mesh);
  out.style = finish_style(settings.view, s);
  Material& material = out.recipe.material;
  material = settings.material;
  // The command line wins over the scene.
  if (!s.colormap.empty()) material.colormap = s.colormap;
  if (s.sigma > 0.f) {
    material.sigma = s.sigma;
    material.transparent = true;
  }
  if (!s.transparency.empty()) material.transparent = s.transparency != "opaque";
  out.recipe.lighting = settings.lighting;
  if (settings.lines) {
    LineDrawing d = *settings.lines;
    const ExtrudeParams& e = out.recipe.extrusion.params;
    if (d.opacity_attribute.empty()) d.opacity_attribute = out.recipe.lines_from_file ? "t" : e.glyph_attribute;
    if (d.color_attribute.empty()) d.color_attribute = e.color_attribute.empty() ? d.opacity_attribute : e.color_attribute;
    out.recipe.lines = d;
  }
  out.pipeline = std::make_shared<ScenePipeline>();
  out.scene = out.pipeline->build(out.recipe, backend);
  out.bounds = bounds_of(*out.scene);
  out.triangles = triangle_count(*out.scene);
  if (cache) {
    try {
      cache->store(out.cache_key, *out.scene);
      std::fprintf(stderr, "flowcave: cached the scene in %s\n", cache->file_for(out.cache_key).c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "flowcave: cache: %s; going on without it\n", e.what());
    }
  }
  return out;
}

}  // namespace fc
