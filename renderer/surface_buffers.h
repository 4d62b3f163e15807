#pragma once
// One Surface of a Scene on the GPU: its mesh buffers, the ring data the shaders read, its
// distance table as a 3D texture, and its transfer functions. Made once per scene version.
#include <cstddef>

#include "core/scene.h"
#include "renderer/gl/gl_object.h"
#include "renderer/material_textures.h"

namespace fc {

struct SurfaceBuffers {
  GlVertexArray vao;
  // Exact mode (renderer/view.h View::exact): each triangle's plane (triangle_planes.comp),
  // made on first use and again every frame while width pulses move the vertices.
  mutable GlBuffer planes;
  mutable bool planes_current = false;
  GlBuffer positions, normals, rings, indices, ring_data;
  MaterialTextures textures;
  GlTexture distance, layer_of_value;    // volumetric opacity; empty without a table
  float table_radius = 0.f;
  std::size_t index_count = 0;
  Material material;
  Bounds bounds;

  static SurfaceBuffers upload(const Surface& surface);
  // Another material for the same geometry (a style edit): only its transfer-function
  // textures are made again. Throws for a volumetric material without a distance table.
  void set_material(const Material& material);
  // Binds the surface's buffers and textures and sets its material uniforms on `program`
  // (current), then draws it; `exact`: for a program built with FC_EXACT, with the triangles'
  // planes, back faces culled by the shader where culling is on.
  void draw(GLuint program, bool exact) const;
  // Exact mode: the planes, made with `planes_program` (triangle_planes.comp, its frame
  // uniforms set) unless they are current; `moving`: width pulses move the vertices.
  void update_planes(GLuint planes_program, bool moving) const;
};

}  // namespace fc
