#include "master/scene_pipeline.h"

#include <chrono>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "core/line_filter.h"
#include "gpu/ao/line_ao.h"
#include "gpu/attributes/curve_attributes.h"
#include "gpu/attributes/feature_selection.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"
#include "gpu/filter/filter_lines.h"
#include "gpu/implicit/implicit_flow.h"
#include "gpu/implicit/interval_volume.h"
#include "gpu/lines/line_geometry.h"
#include "master/inflow_textures.h"
#include "master/io/field_file.h"
#include "master/progress_bar.h"
#include "master/trace_job.h"

namespace fc {

namespace {

// Traced frames (ribbons that show the flow's rotation) need normals from tracing.
TraceParams effective_tracing(const SceneSpec& s) {
  TraceParams t = s.tracing;
  if (s.data.lines.empty() && s.extrusion.params.frames == FrameSource::Traced && t.frame == FrameMode::None) t.frame = FrameMode::Linearized;
  return t;
}

// A file's size and modification time: an edited file is a new input.
std::string stamp(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return "";
  return " " + std::to_string(std::filesystem::file_size(path)) + " " +
         std::to_string(std::filesystem::last_write_time(path).time_since_epoch().count());
}

bool volumetric(const SceneSpec& s) {
  return !s.render.lines && s.render.transparency != RenderStyle::Transparency::Opaque && s.render.material.sigma > 0.f;
}

std::vector<LineFilter> parsed_filters(const std::vector<std::string>& texts) {
  std::vector<LineFilter> f;
  for (const std::string& t : texts) f.push_back(parse_line_filter(t));
  return f;
}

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

// The range of a vertex (or else line) attribute over `lines`; none for a name they lack.
ValueRange value_range_of(const LineSet& lines, const std::string& name) {
  if (const Attribute* a = lines.find_vertex_attribute(name)) return value_range(*a);
  if (const Attribute* a = lines.find_line_attribute(name)) return value_range(*a);
  return {};
}

// The progress of one long stage, to the terminal and to the hooks.
ProgressFn stage_progress(const BuildHooks& hooks, const char* stage, ProgressBar& bar) {
  return [&hooks, stage, &bar](std::int64_t done, std::int64_t total) {
    bar.update(done, total);
    if (hooks.progress) hooks.progress(stage, done, total);
  };
}
}  // namespace

const VectorField& ScenePipeline::field_for(const SceneSpec& s) {
  DataSpec data = s.data;
  data.lines.clear();  // a field is not read for a line file
  SceneSpec field_only;
  field_only.data = data;
  const std::string key = to_json(field_only)["data"].dump() + stamp(s.data.field);
  if (!field_ || key != field_key_) {
    field_.reset();  // the old field goes before the new one is read; one that fails leaves none
    field_key_.clear();
    mean_key_.clear();
    field_ = load_field(field_source(s.data));
    field_key_ = key;
    ++runs_.fields;
  }
  return *field_;
}

const std::vector<float>& ScenePipeline::mean_scalar_for(const SceneSpec& s, const std::string& name) {
  field_for(s);
  const std::string key = field_key_ + "\nmean " + name;
  if (key != mean_key_) {
    mean_key_.clear();
    mean_scalar_ = load_mean_scalar(field_source(s.data), name);
    mean_key_ = key;
    runs_.mean_scalars += !mean_scalar_.empty();
  }
  return mean_scalar_;
}

StageKeys stage_keys(const SceneSpec& s) {
  const nlohmann::json j = to_json(s);
  StageKeys k;
  nlohmann::json lines = {{"data", j["data"]}};
  if (s.data.lines.empty()) {
    lines["seeding"] = j["seeding"];
    lines["tracing"] = j["tracing"];
    lines["tracing"]["frame"] = name_of(kFrameModeNames, effective_tracing(s).frame);
  }
  k.lines = lines.dump() + stamp(s.data.field) + stamp(s.data.lines) + stamp(s.seeding.file);
  k.filter = k.lines + "\nfilters " + j["filters"].dump();
  nlohmann::json ao;
  if (s.render.ao) ao = {j["render"]["ao"]["voxels"], j["render"]["ao"]["distance"], j["render"]["ao"]["subdivisions"], j["render"]["ao"]["coarsen"]};
  k.ao = k.filter + "\nao " + ao.dump();
  const LineDrawing drawing = resolved_line_drawing(s);
  const std::string how = s.render.lines ? "drawn " + nlohmann::json{drawing.color_attribute, drawing.opacity_attribute}.dump()
                                         : "extrusion " + j["extrusion"].dump();
  k.meshes = k.ao + "\n" + how + "\nfocus " + s.render.focus;
  k.table = volumetric(s) ? "table " + j["extrusion"]["glyphs"].dump() : "";
  if (s.implicit) {  // the advection reads the field and the grid, surfaces and bounds; not the paint
    nlohmann::json advection = j["implicit"];
    advection.erase("inflow");
    advection.erase("interval");
    for (const char* look : {"density", "animation", "age", "detail"}) advection.erase(look);
    k.implicit = nlohmann::json{{"data", j["data"]}, {"implicit", advection}}.dump() + stamp(s.data.field);
    if (s.implicit->interval) {
      const bool textured = s.implicit->interval->phi.kind == PhiKind::Texture;
      nlohmann::json interval = j["implicit"]["interval"];
      interval.erase("stripes");  // the surfaces' material, not their shape
      k.flow_surfaces = k.implicit + "\ninterval " + interval.dump() + (textured ? "\ninflow " + j["implicit"]["inflow"].dump() : "");
    }
  }
  return k;
}

std::pair<std::string, std::string> mapped_attributes(const SceneSpec& s, const LineSet& lines) {
  if (s.render.lines) {
    const LineDrawing d = resolved_line_drawing(s);
    return {d.color_attribute, d.opacity_attribute};
  }
  const ExtrudeParams& e = s.extrusion.params;
  // As the meshes stage extrudes them: lines from a file that lack the glyph attribute morph along t.
  const std::string glyph = !s.data.lines.empty() && !lines.find_vertex_attribute(e.glyph_attribute) ? "t" : e.glyph_attribute;
  const std::string color = e.color_attribute.empty() ? glyph : e.color_attribute;
  return {color, color};
}

LineDrawing resolved_line_drawing(const SceneSpec& s) {
  LineDrawing d = s.render.lines.value_or(LineDrawing{});
  const ExtrudeParams& e = s.extrusion.params;
  if (d.opacity_attribute.empty()) d.opacity_attribute = !s.data.lines.empty() ? "t" : e.glyph_attribute;
  if (d.color_attribute.empty()) d.color_attribute = e.color_attribute.empty() ? d.opacity_attribute : e.color_attribute;
  return d;
}

namespace {
// make_lines with the field the spec names from `field_of_spec` (called only for a traced field).
LineSet lines_of(const SceneSpec& s, const Backend& backend, const BuildHooks& hooks, Bounds* domain,
                 const std::function<const VectorField&()>& field_of_spec) {
  if (!s.data.lines.empty()) {
    LineSet lines = read_line_file(s.data.lines);
    if (domain) {
      *domain = Bounds{};
      for (const glm::vec3& p : lines.positions) domain->add(p);
    }
    compute_curve_attributes(lines, backend);
    compute_feature_selections(lines, backend);
    return lines;
  }
  const VectorField& field = field_of_spec();
  if (domain) {
    const Box box = bounds(field);
    *domain = Bounds{};
    domain->add(box.lower);
    domain->add(box.upper);
  }
  ProgressBar trace_bar("tracing", !hooks.quiet), attribute_bar("attributes", !hooks.quiet);
  TraceProgress progress{stage_progress(hooks, "trace", trace_bar), stage_progress(hooks, "attributes", attribute_bar)};
  return trace_with_attributes(field, place_seeds(seed_spec(s.seeding), field), effective_tracing(s), {}, backend, progress).lines;
}
}  // namespace

LineSet make_lines(const SceneSpec& s, const Backend& backend, const BuildHooks& hooks, Bounds* domain) {
  VectorField field;
  return lines_of(s, backend, hooks, domain, [&]() -> const VectorField& { return field = load_field(field_source(s.data)); });
}

ExtrudedLines extrude_with_focus(const LineSet& lines, const ExtrusionSpec& extrusion, const std::string& focus, const Backend& backend) {
  auto [mesh, focus_mesh] = split_by_focus(lines, focus, backend, [&](const LineSet& l) {
    return extrusion.ribbons ? extrude_ribbons(l, extrusion.params, backend) : extrude_lines(l, extrusion.params, backend);
  });
  return ExtrudedLines{std::move(mesh), std::move(focus_mesh)};
}

DrawnLines drawn_with_focus(const LineSet& lines, const LineDrawing& d, const std::string& focus, const Backend& backend) {
  auto [drawn, focus_drawn] = split_by_focus(lines, focus, backend, [&](const LineSet& l) { return line_geometry(l, d.color_attribute, d.opacity_attribute, backend); });
  return DrawnLines{std::move(drawn), std::move(focus_drawn)};
}

std::shared_ptr<const Scene> ScenePipeline::build(const SceneSpec& s, const Backend& backend, const BuildHooks& hooks) {
  const StageKeys k = stage_keys(s);
  auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(); };
  times_ = {};
  auto t = std::chrono::steady_clock::now();
  auto lap = [&t](double& into) {  // the stage that just ran took this long
    const auto now = std::chrono::steady_clock::now();
    into = std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
  };
  // A stage reruns when its key differs from the one it last finished with. A stage that
  // reruns marks every later one stale, so a cancelled or failed build leaves them to rerun.
  auto rerun = [&](std::string& done, const std::string& key, std::initializer_list<std::string*> later) {
    if (done == key) return false;
    for (std::string* l : later) *l = "(stale)";
    return true;
  };
  if (rerun(keys_.lines, k.lines, {&keys_.filter, &keys_.ao, &keys_.meshes})) {
    traced_ = lines_of(s, backend, hooks, &domain_, [&]() -> const VectorField& { return field_for(s); });
    traced_attributes_ = std::make_shared<const std::vector<Attribute>>(traced_.line_attributes);
    keys_.lines = k.lines;
    ++runs_.lines;
    scene_stale_ = true;
  }
  lap(times_.lines);
  if (cancelled()) return nullptr;
  if (rerun(keys_.filter, k.filter, {&keys_.ao, &keys_.meshes})) {
    filtered_ = s.filters.empty() ? traced_ : filter_lines(traced_, parsed_filters(s.filters), backend).lines;
    keys_.filter = k.filter;
    ++runs_.filters;
    scene_stale_ = true;
  }
  lap(times_.filter);
  if (cancelled()) return nullptr;
  if (rerun(keys_.ao, k.ao, {&keys_.meshes})) {
    LineSet lines = filtered_;
    if (s.render.ao) {
      ProgressBar bar("ambient occlusion", !hooks.quiet);
      set_line_ao_attributes(lines, compute_line_ao(lines, *s.render.ao, backend, stage_progress(hooks, "ao", bar)));
      ++runs_.ao;
    }
    lines_ = std::make_shared<const LineSet>(std::move(lines));
    keys_.ao = k.ao;
    scene_stale_ = true;
  }
  lap(times_.ao);
  if (cancelled()) return nullptr;
  if (rerun(keys_.meshes, k.meshes, {})) {
    if (s.render.lines) {
      DrawnLines d = drawn_with_focus(*lines_, resolved_line_drawing(s), s.render.focus, backend);
      drawn_ = std::move(d.lines);
      focus_drawn_ = std::move(d.focus_lines);
      mesh_ = focus_mesh_ = Mesh{};
    } else {
      ExtrusionSpec e = s.extrusion;
      // Lines from a file that lack the glyph attribute morph along their parameter.
      if (!s.data.lines.empty() && !lines_->find_vertex_attribute(e.params.glyph_attribute)) e.params.glyph_attribute = "t";
      ExtrudedLines x = extrude_with_focus(*lines_, e, s.render.focus, backend);
      mesh_ = std::move(x.mesh);
      focus_mesh_ = std::move(x.focus_mesh);
      drawn_ = focus_drawn_ = LineGeometry{};
    }
    keys_.meshes = k.meshes;
    geometry_in_scene_ = false;
    ++runs_.meshes;
    scene_stale_ = true;
  }
  lap(times_.meshes);
  if (cancelled()) return nullptr;
  if (!tables_built_ || k.table != keys_.table) {  // the table depends on the glyphs alone
    const GlyphTransferFunction& glyphs = s.extrusion.params.glyphs;
    table_ = k.table.empty()                ? DistanceTable{}
             : glyphs.stops.size() == 1 ? build_distance_table(glyphs.stops[0].glyph, 256, backend)
                                        : build_distance_table(glyphs, 256, 8, backend);
    keys_.table = k.table;
    tables_built_ = true;
    if (!k.table.empty()) ++runs_.tables;
    scene_stale_ = true;
  }
  lap(times_.table);
  if (cancelled()) return nullptr;
  if (rerun(keys_.implicit, k.implicit, {&keys_.flow_surfaces})) {
    implicit_.reset();
    if (s.implicit) {
      const VectorField& field = field_for(s);
      const std::vector<float>* mean_of = nullptr;  // a field file's array
      try {
        mean_of = &mean_scalar_for(s, s.implicit->mean);
      } catch (const std::exception& e) {
        throw ConfigError("/implicit/mean", e.what());
      }
      ProgressBar bar("implicit flow", !hooks.quiet);
      implicit_ = std::make_shared<const ImplicitVolume>(
          compute_implicit_flow(field, *s.implicit, backend, stage_progress(hooks, "implicit", bar), *mean_of));
      ++runs_.implicit;
    }
    keys_.implicit = k.implicit;
    scene_stale_ = true;
  }
  lap(times_.implicit);
  if (cancelled()) return nullptr;
  if (rerun(keys_.flow_surfaces, k.flow_surfaces, {})) {
    flow_meshes_.clear();
    if (implicit_ && s.implicit->interval) {
      const ImplicitScalar& phi = s.implicit->interval->phi;
      const std::vector<SurfaceInflow> inflow = phi.kind == PhiKind::Texture ? inflow_textures(*s.implicit) : std::vector<SurfaceInflow>{};
      flow_meshes_ = implicit_surfaces(*implicit_, *s.implicit, inflow_of(inflow, phi.surface)).meshes;
      ++runs_.flow_surfaces;
    }
    keys_.flow_surfaces = k.flow_surfaces;
    scene_stale_ = true;
  }
  lap(times_.flow_surfaces);
  if (!scene_stale_ && scene_) return scene_;
  Scene scene;
  scene.version = ++version_;
  // The geometry moves into the scene (a copy of a few million triangles costs a frame's
  // share); a later scene made without new meshes (only the table changed) copies it back.
  if (geometry_in_scene_) {
    const auto& lines = scene_->lines;
    const auto& surfaces = scene_->surfaces;
    const std::size_t line_surfaces = surfaces.size() - scene_->flow_surfaces;
    drawn_ = lines.empty() ? LineGeometry{} : lines[0].lines;
    focus_drawn_ = lines.size() > 1 ? lines[1].lines : LineGeometry{};
    mesh_ = line_surfaces == 0 ? Mesh{} : surfaces[0].mesh;
    focus_mesh_ = line_surfaces > 1 ? surfaces[1].mesh : Mesh{};
  }
  if (s.render.lines) {
    const bool focus = !focus_drawn_.positions.empty();
    scene.lines.push_back(LineSurface{std::move(drawn_), {}, s.render.lines->style});
    if (focus) scene.lines.push_back(LineSurface{std::move(focus_drawn_), {}, s.render.lines->style});
  } else {
    const bool focus = !focus_mesh_.positions.empty();
    scene.surfaces.push_back(Surface{std::move(mesh_), table_, {}});
    if (focus) scene.surfaces.push_back(Surface{std::move(focus_mesh_), {}, {}});
  }
  for (const Mesh& m : flow_meshes_) scene.surfaces.push_back(Surface{m, {}, {}});  // small: copied, kept for the next scene
  scene.flow_surfaces = std::uint32_t(flow_meshes_.size());
  if (implicit_) scene.implicit = *implicit_;
  geometry_in_scene_ = true;
  if (lines_->vertex_count() > 0) {  // the ranges the look's transfer functions span
    const auto [color, opacity] = mapped_attributes(s, *lines_);
    scene.color_range = value_range_of(*lines_, color);
    if (s.render.lines) scene.opacity_range = value_range_of(*lines_, opacity);
  }
  // The scene carries the look it was built with; style edits change it without a rebuild.
  const SceneStyle look = scene_style(s, scene, 0);
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) scene.surfaces[i].material = look.surfaces[i];
  for (std::size_t i = 0; i < scene.lines.size(); ++i) scene.lines[i].material = look.lines[i];
  scene.lighting = look.lighting;
  scene.inflow = look.inflow;
  scene.volume_look = look.volume_look;
  scene.domain = domain_;
  ++runs_.scenes;
  scene_ = std::make_shared<const Scene>(std::move(scene));
  scene_stale_ = false;
  lap(times_.scene);
  return scene_;
}

SceneStyle scene_style(const SceneSpec& spec, const Scene& scene, std::uint64_t version) {
  SceneStyle y;
  y.version = version;
  y.view = render_style(spec.render);
  y.lighting = spec.render.lighting;
  Material context = surface_material(spec.render);
  // The lines' transfer functions span the fixed ranges, or the data's (core/value_range.h).
  auto window = [](const ValueRange& r, const std::optional<glm::vec2>& fixed) {
    if (r.attribute.empty()) return glm::vec2(0.f, 1.f);
    const glm::vec2 range = mapped_range(r, fixed);
    return normalized_window(r, range.x, range.y);
  };
  context.value_window = window(scene.color_range, spec.render.range);
  context.opacity_window = window(scene.opacity_range, spec.render.opacity_range);
  Material focus = context;
  focus.transparent = false;
  // Stream and time surfaces: the render settings' colour map (over the advection time, in
  // their ring colour), transparency and alpha; no glyph, so no volumetric opacity.
  Material flow = context;
  flow.sigma = 0.f;
  flow.value_window = flow.opacity_window = {0.f, 1.f};  // their colour is the advection time, over its whole range
  std::size_t stream_surfaces = scene.flow_surfaces;  // the first ones; then the time surfaces
  if (spec.implicit && spec.implicit->interval) {
    const IntervalSpec& iv = *spec.implicit->interval;
    flow.stripes = iv.stripes, flow.time_stripes = iv.time_stripes, flow.stripe_width = iv.stripe_width;
    stream_surfaces = (iv.lo < iv.hi ? 2 : 0) + iv.iso.size();  // as this spec builds them; a scene still building may differ briefly
  }
  Material on_time_surface = flow;
  on_time_surface.stripes = 0;  // a time surface has no contour to stripe across
  const std::size_t first_flow = scene.surfaces.size() - std::min<std::size_t>(scene.flow_surfaces, scene.surfaces.size());
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    Material m = i >= first_flow + stream_surfaces ? on_time_surface : i >= first_flow ? flow : i == 0 ? context : focus;
    if (m.transparent && m.sigma > 0.f && scene.surfaces[i].distance_table.size == 0) m.sigma = 0.f;
    y.surfaces.push_back(m);
  }
  if (spec.implicit && scene.implicit) {  // the paint the volume shows
    y.inflow = inflow_textures(*spec.implicit);
    y.volume_look = volume_look(*spec.implicit);
  }
  const LineStyle line_style = spec.render.lines ? spec.render.lines->style : LineStyle{};
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    y.lines.push_back(i == 0 ? context : focus);
    y.line_styles.push_back(line_style);
  }
  return y;
}

}  // namespace fc
