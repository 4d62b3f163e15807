#include "renderer/material_textures.h"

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
  return t;
}

void MaterialTextures::bind(GLuint prog) const {
  glBindTextureUnit(unit::kTransfer, transfer.get());
  glUniform1i(glGetUniformLocation(prog, "u_transfer"), unit::kTransfer);
  glBindTextureUnit(unit::kOpacityMap, opacity_map.get());
  glUniform1i(glGetUniformLocation(prog, "u_opacity_map"), unit::kOpacityMap);
  glBindTextureUnit(unit::kAoOpacityMap, ao_opacity_map.get());
  glUniform1i(glGetUniformLocation(prog, "u_ao_opacity_map"), unit::kAoOpacityMap);
}

}  // namespace fc
