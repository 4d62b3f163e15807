#include "master/scene_pipeline.h"

#include <stdexcept>

#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"
#include "gpu/filter/filter_lines.h"
#include "gpu/lines/line_geometry.h"

namespace fc {

namespace {
// `make` of all the lines, or with a focus filter of the lines that pass it and of the rest.
template <class Make>
auto split_by_focus(const LineSet& lines, const std::string& focus, const Backend& backend, Make make) {
  using T = decltype(make(lines));
  std::pair<T, T> rest_and_focus;
  if (focus.empty()) {
    rest_and_focus.first = make(lines);
    return rest_and_focus;
  }
  try {
    const LineFilter f = parse_line_filter(focus);
    rest_and_focus.second = make(filter_lines(lines, {f}, backend).lines);
    rest_and_focus.first = make(filter_lines(lines, {complement(f)}, backend).lines);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("focus: ") + e.what());
  }
  return rest_and_focus;
}
}  // namespace

ExtrudedLines extrude_with_focus(const LineSet& lines, const ExtrusionConfig& config, const std::string& focus, const Backend& backend) {
  auto [mesh, focus_mesh] = split_by_focus(lines, focus, backend, [&](const LineSet& l) {
    return config.ribbons ? extrude_ribbons(l, config.params, backend) : extrude_lines(l, config.params, backend);
  });
  return ExtrudedLines{std::move(mesh), std::move(focus_mesh)};
}

DrawnLines drawn_with_focus(const LineSet& lines, const LineDrawing& d, const std::string& focus, const Backend& backend) {
  auto [drawn, focus_drawn] = split_by_focus(lines, focus, backend, [&](const LineSet& l) { return line_geometry(l, d.color_attribute, d.opacity_attribute, backend); });
  return DrawnLines{std::move(drawn), std::move(focus_drawn)};
}

std::shared_ptr<const Scene> ScenePipeline::build(const SceneRecipe& r, const Backend& backend) {
  bool changed = false;
  if (!scene_ || r.lines_key != lines_key_) {
    lines_ = r.make_lines(backend);
    lines_key_ = r.lines_key;
    ++runs_.lines;
    changed = true;
  }
  ExtrusionConfig config = r.extrusion;
  if (r.lines_from_file && !lines_.find_vertex_attribute(config.params.glyph_attribute)) config.params.glyph_attribute = "t";
  const std::string mesh_key = lines_key_ + "\n" + (r.lines ? "drawn " + r.lines->color_attribute + " " + r.lines->opacity_attribute : r.extrusion_key) +
                               "\nfocus " + r.focus;
  if (changed || mesh_key != mesh_key_) {
    if (r.lines) {
      DrawnLines d = drawn_with_focus(lines_, *r.lines, r.focus, backend);
      drawn_ = std::move(d.lines);
      focus_drawn_ = std::move(d.focus_lines);
      mesh_ = focus_mesh_ = Mesh{};
    } else {
      ExtrudedLines e = extrude_with_focus(lines_, config, r.focus, backend);
      mesh_ = std::move(e.mesh);
      focus_mesh_ = std::move(e.focus_mesh);
      drawn_ = focus_drawn_ = LineGeometry{};
    }
    mesh_key_ = mesh_key;
    ++runs_.meshes;
    changed = true;
  }
  const bool volumetric = !r.lines && r.material.transparent && r.material.sigma > 0.f;
  const std::string table_key = volumetric ? r.extrusion_key : std::string();
  if (table_key != table_key_) {
    const GlyphTransferFunction& glyphs = config.params.glyphs;
    table_ = !volumetric ? DistanceTable{}
             : glyphs.stops.size() == 1 ? build_distance_table(glyphs.stops[0].glyph, 256, backend)
                                        : build_distance_table(glyphs, 256, 8, backend);
    table_key_ = table_key;
    if (volumetric) ++runs_.tables;
    changed = true;
  }
  const LineStyle style = r.lines ? r.lines->style : LineStyle{};
  if (!changed && r.material == material_ && r.lighting == scene_->lighting && style == style_) return scene_;
  material_ = r.material;
  style_ = style;
  Material focus = r.material;
  focus.transparent = false;
  Scene scene;
  if (r.lines) {
    scene.version = ++version_;
    scene.lines.push_back(LineSurface{drawn_, r.material, style});
    if (!focus_drawn_.positions.empty()) scene.lines.push_back(LineSurface{focus_drawn_, focus, style});
  } else {
    scene = single_surface_scene(mesh_, r.material, table_, ++version_);
    if (!focus_mesh_.positions.empty()) scene.surfaces.push_back(Surface{focus_mesh_, {}, focus});
  }
  scene.lighting = r.lighting;
  ++runs_.scenes;
  scene_ = std::make_shared<const Scene>(std::move(scene));
  return scene_;
}

}  // namespace fc
