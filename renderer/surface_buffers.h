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
  GlBuffer positions, normals, rings, indices, ring_data;
  MaterialTextures textures;
  GlTexture distance, layer_of_value;    // volumetric opacity; empty without a table
  float table_radius = 0.f;
  std::size_t index_count = 0;
  Material material;
  Bounds bounds;

  static SurfaceBuffers upload(const Surface& surface);
  // Binds the surface's buffers and textures and sets its material uniforms on `program`
  // (current), then draws it.
  void draw(GLuint program) const;
};

}  // namespace fc
