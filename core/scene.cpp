#include "core/scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "core/colormap.h"

namespace fc {

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    lo = hi = p;
    empty = false;
  } else {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

float Bounds::radius() const { return empty ? 0.f : 0.5f * glm::length(hi - lo); }

Bounds bounds_of(const Mesh& mesh) {
  Bounds b;
  for (const glm::vec3& p : mesh.positions) b.add(p);
  return b;
}

namespace {
Bounds bounds_where(const Scene& scene, int transparent) {
  Bounds b;
  for (const Surface& s : scene.surfaces) {
    if (transparent >= 0 && s.material.transparent != bool(transparent)) continue;
    const Bounds m = bounds_of(s.mesh);
    if (!m.empty) {
      b.add(m.lo);
      b.add(m.hi);
    }
  }
  for (const LineSurface& s : scene.lines) {
    if (transparent >= 0 && s.material.transparent != bool(transparent)) continue;
    for (const glm::vec3& p : s.lines.positions) b.add(p);
  }
  return b;
}
}  // namespace

Bounds bounds_of(const Scene& scene) {
  Bounds b = bounds_where(scene, -1);
  if (scene.implicit && scene.implicit->samples()) {  // the volume is drawn too: its box
    const ImplicitVolume& v = *scene.implicit;
    b.add(v.origin);
    b.add(v.origin + v.spacing * glm::vec3(v.dims - 1));
  }
  return b;
}
Bounds framing_bounds(const Scene& scene) { return scene.domain.empty ? bounds_of(scene) : scene.domain; }
Bounds bounds_of(const Scene& scene, bool transparent) { return bounds_where(scene, transparent ? 1 : 0); }

namespace {
// The colormap is one the renderer knows; maps and colour hold finite values.
void validate_material_maps(const Material& m, const std::string& at) {
  const auto& names = colormap_names();
  // With control points of its own the name is only the map's label.
  if (m.colormap_points.empty() && std::find(names.begin(), names.end(), m.colormap) == names.end()) throw std::invalid_argument(at + "unknown colormap '" + m.colormap + "'");
  for (const std::vector<float>* map : {&m.opacity_map, &m.ao_opacity_map})
    for (float v : *map)
      if (!(v >= 0.f && v <= 1.f)) throw std::invalid_argument(at + "an opacity map entry is outside [0, 1]");
  if (m.color && !(std::isfinite(m.color->x) && std::isfinite(m.color->y) && std::isfinite(m.color->z))) throw std::invalid_argument(at + "colour is not finite");
  if (!std::isfinite(m.ao_strength)) throw std::invalid_argument(at + "AO strength is not finite");
  for (const glm::vec2* w : {&m.value_window, &m.opacity_window})
    if (!(std::isfinite(w->x) && std::isfinite(w->y) && w->x < w->y)) throw std::invalid_argument(at + "a value window must be finite and rising");
}
}  // namespace

void validate_surface_material(const Material& m, bool has_distance_table, const std::string& at) {
  if (!(m.sigma >= 0.f) || !(m.alpha >= 0.f && m.alpha <= 1.f) || !(m.roughness > 0.f && m.roughness <= 1.f)) {
    throw std::invalid_argument(at + "material sigma, alpha or roughness out of range");
  }
  if (m.opacity_map.size() == 1) throw std::invalid_argument(at + "an opacity map needs at least 2 entries");
  if (m.ao_opacity_map.size() == 1) throw std::invalid_argument(at + "an AO opacity map needs at least 2 entries");
  if (m.transparent && m.sigma > 0.f && !has_distance_table) throw std::invalid_argument(at + "a volumetric material (sigma > 0) needs the surface's distance table");
  if (m.stripes < 0 || m.stripes > 1024 || (m.stripes & (m.stripes - 1)) != 0) throw std::invalid_argument(at + "stripes must be a power of two up to 1024 (0: none)");
  if (m.time_stripes < 0 || m.time_stripes > 1024) throw std::invalid_argument(at + "time stripes must be in 0..1024");
  if (!(m.stripe_width > 0.f && m.stripe_width < 1.f)) throw std::invalid_argument(at + "a stripe's width must be in (0, 1) of its period");
  validate_material_maps(m, at);
}

void validate_line_look(const Material& m, const LineStyle& y, const std::string& at) {
  try {
    validate(y.shading);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(at + e.what());
  }
  if (!(y.width > 0.f) || !(y.width <= (y.world_width ? 1e6f : 256.f))) throw std::invalid_argument(at + "line width must be positive (at most 256 pixels)");
  if (!(y.halo_ratio >= 1.f && y.halo_ratio <= 16.f)) throw std::invalid_argument(at + "halo ratio must be in [1, 16]");
  if (!(y.halo_depth >= 0.f && y.halo_depth <= 1.f)) throw std::invalid_argument(at + "halo depth must be in [0, 1]");
  if (unsigned(y.halo) > unsigned(HaloMode::Colored)) throw std::invalid_argument(at + "unknown halo mode");
  if (!(m.alpha >= 0.f && m.alpha <= 1.f)) throw std::invalid_argument(at + "alpha must be in [0, 1]");
  if (m.opacity_map.size() == 1 || m.ao_opacity_map.size() == 1) throw std::invalid_argument(at + "an opacity map needs at least 2 entries");
  validate_material_maps(m, at);
}

void validate(const Scene& scene) {
  if (scene.flow_surfaces > scene.surfaces.size())
    throw std::invalid_argument("scene: " + std::to_string(scene.flow_surfaces) + " flow surfaces of " + std::to_string(scene.surfaces.size()) + " surfaces");
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& s = scene.surfaces[i];
    const std::string at = "scene surface " + std::to_string(i) + ": ";
    try {
      validate(s.mesh);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + e.what());
    }
    const DistanceTable& t = s.distance_table;
    if (t.size != 0 && (t.size < 2 || t.layers < 1 || t.layer_values.size() != std::size_t(t.layers) ||
                        t.distances.size() != std::size_t(t.layers) * std::size_t(t.size) * std::size_t(t.size))) {
      throw std::invalid_argument(at + "distance table sizes disagree");
    }
    validate_surface_material(s.material, t.size != 0, at);
  }
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    const LineSurface& s = scene.lines[i];
    const std::string at = "scene lines " + std::to_string(i) + ": ";
    try {
      validate(s.lines);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + e.what());
    }
    validate_line_look(s.material, s.style, at);
  }
  if (scene.lighting.lights.size() > std::size_t(kMaxPointLights)) throw std::invalid_argument("scene: more than " + std::to_string(kMaxPointLights) + " lights");
  for (const ValueRange* v : {&scene.color_range, &scene.opacity_range})
    if (!(std::isfinite(v->min) && std::isfinite(v->max) && std::isfinite(v->robust_lo) && std::isfinite(v->robust_hi) && v->min <= v->max &&
          v->robust_lo <= v->robust_hi))
      throw std::invalid_argument("scene: the value range of '" + v->attribute + "' is not finite and ordered");
}

std::size_t triangle_count(const Scene& scene) {
  std::size_t n = 0;
  for (const Surface& s : scene.surfaces) n += s.mesh.triangle_count();
  for (const LineSurface& l : scene.lines) n += 2 * l.lines.segment_count();
  return n;
}

Scene single_surface_scene(Mesh mesh, Material material, DistanceTable table, std::uint64_t version) {
  Scene s;
  s.version = version;
  s.surfaces.push_back(Surface{std::move(mesh), std::move(table), std::move(material)});
  return s;
}

}  // namespace fc
