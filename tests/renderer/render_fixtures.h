#pragma once
// Geometry, views and renderers the render tests share: flat squares, stacks of them, real
// extruded tubes, an orthographic view down -z, and a renderer holding a one-surface scene.
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/glyph.h"
#include "core/mesh.h"
#include "gpu/attributes/curve_attributes.h"
#include "gpu/extrude/extrude.h"
#include "renderer/renderer.h"

namespace fc::test {

// Two triangles covering [-0.5, 0.5]^2 at z = 0, facing +z, one ring with value 1.
inline Mesh square() {
  Mesh m;
  m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.ring_of_vertex.assign(4, 0);
  m.indices = {0, 1, 2, 0, 2, 3};
  m.ring_line = {0};
  m.ring_center = {{0, 0, 0}};
  m.ring_normal = {{0, 1, 0}};
  m.ring_binormal = {{1, 0, 0}};
  m.ring_t = {0};
  m.ring_value = {1};
  m.ring_radius = {1};
  m.ring_opacity = {1};
  m.ring_ao = {1};
  return m;
}

inline View orthographic(int w, int h) {
  View v;
  v.width = w;
  v.height = h;
  v.eye = {0, 0, 5};
  v.view = glm::lookAt(v.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = glm::ortho(-1.f, 1.f, -1.f, 1.f, 0.1f, 10.f);
  return v;
}

// A renderer holding a one-surface scene.
inline std::unique_ptr<Renderer> renderer_for(Mesh mesh, Material material = {}, DistanceTable table = {}) {
  auto r = std::make_unique<Renderer>();
  r->set_scene(std::make_shared<const Scene>(single_surface_scene(std::move(mesh), std::move(material), std::move(table))));
  return r;
}

inline Material grey() {
  Material m;
  m.colormap = "grey";
  return m;
}

inline Material transparent(float alpha, float sigma = 0.f, std::string colormap = "viridis") {
  Material m;
  m.transparent = true;
  m.alpha = alpha;
  m.sigma = sigma;
  m.colormap = std::move(colormap);
  return m;
}

// The lines extruded for real with glyph g (morphed by t, which every line has).
inline Mesh tubes(LineSet lines, const Glyph& g, float radius) {
  const Backend backend = Backend::cpu(1);
  compute_curve_attributes(lines, backend);
  ExtrudeParams p;
  p.glyphs = {{{0.f, g}}, MorphMode::Continuous, 0.f};
  p.glyph_attribute = "t";
  p.radius = radius;
  return extrude_lines(lines, p, backend);
}

// A straight tube along x from -half to +half with glyph g.
inline Mesh straight_tube(float half, const Glyph& g, float radius) {
  LineSet line;
  const glm::vec3 pts[] = {{-half, 0, 0}, {-0.5f * half, 0, 0}, {0, 0, 0}, {0.5f * half, 0, 0}, {half, 0, 0}};
  append_line(line, pts, 5);
  return tubes(std::move(line), g, radius);
}

// Three parallel squares at z = 0.5 (front), 0 and -0.5, grey values 1, 0.2 and 0.6.
inline Mesh stacked_squares(bool reversed) {
  const float zs[3] = {0.5f, 0.f, -0.5f}, greys[3] = {1.f, 0.2f, 0.6f};
  Mesh m;
  for (int k = 0; k < 3; ++k) {
    const int layer = reversed ? 2 - k : k;
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (glm::vec2 c : {glm::vec2(-0.5f, -0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(0.5f, 0.5f), glm::vec2(-0.5f, 0.5f)}) {
      m.positions.push_back({c.x, c.y, zs[layer]});
      m.normals.push_back({0, 0, 1});
      m.ring_of_vertex.push_back(std::uint32_t(k));
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    m.ring_line.push_back(0);
    m.ring_center.push_back({0, 0, zs[layer]});
    m.ring_normal.push_back({0, 1, 0});
    m.ring_binormal.push_back({1, 0, 0});
    m.ring_t.push_back(0);
    m.ring_value.push_back(greys[layer]);
    m.ring_radius.push_back(1);
    m.ring_opacity.push_back(1);
    m.ring_ao.push_back(1);
  }
  return m;
}

inline Mesh single_square(int layer) {
  Mesh all = stacked_squares(false), m;
  m = all;
  m.indices.assign(all.indices.begin() + 6 * layer, all.indices.begin() + 6 * layer + 6);
  return m;
}

}  // namespace fc::test
