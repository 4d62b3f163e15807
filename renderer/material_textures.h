#pragma once
// The transfer functions of a Material on the GPU, shared by surfaces and lines: colour over
// the value (or one constant colour), opacity over the value, opacity over the line AO.
#include "core/scene.h"
#include "renderer/gl/gl_object.h"

namespace fc {

struct MaterialTextures {
  GlTexture transfer, opacity_map, ao_opacity_map;
  GlTexture stripes;  // Material::stripes' square wave with its halving mip levels; empty without

  static MaterialTextures upload(const Material& material);
  // Binds them to their units (renderer/texture_units.h) and points `program`'s samplers
  // (u_transfer, u_opacity_map, u_ao_opacity_map, u_stripe_texture) there; the program must be
  // current.
  void bind(GLuint program) const;
};

// The square wave of `stripes` periods (a power of two) with `width` of each period dark, its
// mip levels each half as many periods (Material::stripes).
GlTexture stripe_texture(int stripes, float width);

}  // namespace fc
