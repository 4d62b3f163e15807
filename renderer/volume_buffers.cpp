#include "renderer/volume_buffers.h"

#include <algorithm>
#include <cstdint>

namespace fc {

namespace {
GlTexture texture_3d(GLenum format, GLenum layout, GLenum type, glm::ivec3 d, const void* data, GLenum filter) {
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_3D);
  glTextureStorage3D(t.get(), 1, format, d.x, d.y, d.z);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage3D(t.get(), 0, 0, 0, 0, d.x, d.y, d.z, layout, type, data);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, filter);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTextureParameteri(t.get(), wrap, GL_CLAMP_TO_EDGE);
  return t;
}
}  // namespace

VolumeBuffers VolumeBuffers::upload(const ImplicitVolume& v) {
  VolumeBuffers b;
  b.dims = v.dims;
  b.origin = v.origin;
  b.spacing = v.spacing;
  const std::size_t n = v.samples();
  // f, with the samples that did not terminate as 255: one nearest lookup decides both.
  std::vector<std::uint8_t> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = v.flag[i] == 0 ? v.surface[i] : kNoSurface;
  b.surface = texture_3d(GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, v.dims, f.data(), GL_NEAREST);
  std::vector<std::uint16_t> uv(2 * n);
  for (std::size_t i = 0; i < n; ++i) uv[2 * i] = v.u[i], uv[2 * i + 1] = v.v[i];
  b.uv = texture_3d(GL_RG16, GL_RG, GL_UNSIGNED_SHORT, v.dims, uv.data(), GL_LINEAR);
  return b;
}

void VolumeBuffers::set_inflow(const std::vector<SceneStyle::Inflow>& inflow, float d) {
  density = d;
  if (inflow == inflow_uploaded && inflow_uploaded.size()) return;
  inflow_uploaded = inflow;
  if (inflow.empty()) return;
  int w = 1, h = 1;
  for (const SceneStyle::Inflow& f : inflow) w = std::max(w, f.texture.width), h = std::max(h, f.texture.height);
  GlTexture array = GlTexture::create_texture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(array.get(), 1, GL_RGBA16F, w, h, GLsizei(inflow.size()));
  std::vector<std::uint8_t> layer(256, 0);
  for (std::size_t k = 0; k < inflow.size(); ++k) {
    const InflowTexture& t = inflow[k].texture;
    // Every layer the largest size: a smaller texture is resampled to it, nearest texel.
    std::vector<glm::vec4> texels(std::size_t(w) * std::size_t(h));
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) texels[std::size_t(j) * std::size_t(w) + std::size_t(i)] = t.at(i * t.width / w, j * t.height / h);
    glTextureSubImage3D(array.get(), 0, 0, 0, GLint(k), w, h, 1, GL_RGBA, GL_FLOAT, texels.data());
    layer[inflow[k].surface] = std::uint8_t(k + 1);
  }
  glTextureParameteri(array.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(array.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(array.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(array.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  GlTexture table = GlTexture::create_texture(GL_TEXTURE_1D);
  glTextureStorage1D(table.get(), 1, GL_R8UI, 256);
  glTextureSubImage1D(table.get(), 0, 0, 256, GL_RED_INTEGER, GL_UNSIGNED_BYTE, layer.data());
  glTextureParameteri(table.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(table.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  inflow_array = std::move(array);
  layer_of_surface = std::move(table);
}

}  // namespace fc
