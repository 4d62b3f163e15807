#include "renderer/material_textures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/colormap.h"
#include "renderer/gl/upload.h"
#include "renderer/texture_units.h"

namespace fc {

MaterialTextures MaterialTextures::upload(const Material& m) {
  MaterialTextures t;
  // A constant colour is a transfer function with one colour.
  const std::vector<glm::vec3> colors = m.color                      ? std::vector<glm::vec3>{*m.color, *m.color}
                                        : m.colormap_points.empty() ? colormap_table(m.colormap)
                                                                    : colormap_table(m.colormap_points, m.colormap_space);
  t.transfer = linear_1d(GL_RGB32F, GL_RGB, GLsizei(colors.size()), colors.data());
  const std::vector<float> opacity = m.opacity_map.size() >= 2 ? m.opacity_map : std::vector<float>{1.f, 1.f};
  t.opacity_map = linear_1d(GL_R32F, GL_RED, GLsizei(opacity.size()), opacity.data());
  const std::vector<float> by_ao = m.ao_opacity_map.size() >= 2 ? m.ao_opacity_map : std::vector<float>{1.f, 1.f};
  t.ao_opacity_map = linear_1d(GL_R32F, GL_RED, GLsizei(by_ao.size()), by_ao.data());
  if (m.stripes > 0) t.stripes = stripe_texture(m.stripes, m.stripe_width);
  return t;
}

GlTexture stripe_texture(int stripes, float width) {
  // Level k holds stripes / 2^k periods of 8 texels each; levels narrower than one period are
  // empty. Not averaged: each level is the square wave of its own count (§6.2.1, Fig. 9).
  constexpr int kTexelsPerStripe = 8;
  const int size = stripes * kTexelsPerStripe;
  int levels = 1;
  while ((size >> (levels - 1)) > 1) ++levels;
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_1D);
  glTextureStorage1D(t.get(), levels, GL_R8, size);
  for (int k = 0; k < levels; ++k) {
    const int n = std::max(1, size >> k), periods = stripes >> k;
    std::vector<std::uint8_t> texels(std::size_t(n), 0);
    if (periods >= 1)
      for (int i = 0; i < n; ++i) {
        const float x = (float(i) + 0.5f) / float(n) * float(periods);
        texels[std::size_t(i)] = x - std::floor(x) < width ? 255 : 0;
      }
    glTextureSubImage1D(t.get(), k, 0, n, GL_RED, GL_UNSIGNED_BYTE, texels.data());
  }
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);  // a disc's contour closes on itself
  return t;
}

void MaterialTextures::bind(GLuint prog) const {
  if (stripes) glBindTextureUnit(unit::kStripes, stripes.get());
  glUniform1i(glGetUniformLocation(prog, "u_stripe_texture"), unit::kStripes);
  glBindTextureUnit(unit::kTransfer, transfer.get());
  glUniform1i(glGetUniformLocation(prog, "u_transfer"), unit::kTransfer);
  glBindTextureUnit(unit::kOpacityMap, opacity_map.get());
  glUniform1i(glGetUniformLocation(prog, "u_opacity_map"), unit::kOpacityMap);
  glBindTextureUnit(unit::kAoOpacityMap, ao_opacity_map.get());
  glUniform1i(glGetUniformLocation(prog, "u_ao_opacity_map"), unit::kAoOpacityMap);
}

}  // namespace fc
