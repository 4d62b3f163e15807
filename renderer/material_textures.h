#pragma once
// The transfer functions of a Material on the GPU, shared by surfaces and lines: colour over
// the value (or one constant colour), opacity over the value, opacity over the line AO.
#include "core/scene.h"
#include "renderer/gl/gl_object.h"

namespace fc {

struct MaterialTextures {
  GlTexture transfer, opacity_map, ao_opacity_map;

  static MaterialTextures upload(const Material& material);
  // Binds them to units 0, 10 and 13 and points `program`'s samplers (u_transfer,
  // u_opacity_map, u_ao_opacity_map) there; the program must be current.
  void bind(GLuint program) const;
};

}  // namespace fc
