#include "renderer/volume_buffers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/common.hpp>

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
// The samples that did not terminate hold no (u, v, t) of a surface, yet filtering mixes them
// into their terminated neighbours' (an edge of the box, beside a critical point): each takes
// the mean of its terminated face neighbours, twice over so that edges and corners fill too.
template <typename T>
std::vector<T> filled(const ImplicitVolume& v, const std::vector<T>& values) {
  std::vector<T> out = values;
  std::vector<std::uint8_t> known(v.samples());
  for (std::size_t i = 0; i < known.size(); ++i) known[i] = v.flag[i] == 0;
  const glm::ivec3 d = v.dims;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint8_t> now = known;
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          const std::size_t i = (std::size_t(z) * std::size_t(d.y) + std::size_t(y)) * std::size_t(d.x) + std::size_t(x);
          if (known[i]) continue;
          double sum = 0.0;
          int n = 0;
          const glm::ivec3 p{x, y, z};
          for (int a = 0; a < 3; ++a)
            for (int s : {-1, 1}) {
              glm::ivec3 q = p;
              q[a] += s;
              if (q[a] < 0 || q[a] >= d[a]) continue;
              const std::size_t j = (std::size_t(q.z) * std::size_t(d.y) + std::size_t(q.y)) * std::size_t(d.x) + std::size_t(q.x);
              if (known[j]) sum += double(out[j]), ++n;
            }
          if (!n) continue;
          if constexpr (std::is_integral_v<T>) out[i] = T(std::lround(sum / n));
          else out[i] = T(sum / n);
          now[i] = 1;
        }
    known = std::move(now);
  }
  return out;
}

}  // namespace

VolumeBuffers VolumeBuffers::upload(const ImplicitVolume& v) {
  VolumeBuffers b;
  b.dims = v.dims;
  b.origin = v.origin;
  b.spacing = v.spacing;
  const std::size_t n = v.samples();
  // f (255 for the samples that did not terminate) and whether a sample within one step on any
  // axis has another f, nearest; u and v filtered. Where the nearest sample is beside another
  // surface, filtering would mix two surfaces' parameterizations: the shader reads its own
  // (u, v) and t instead, by filtering at its texel's centre (one lookup either way).
  std::vector<std::uint8_t> f(2 * n);
  for (std::size_t i = 0; i < n; ++i) f[2 * i] = v.flag[i] == 0 ? v.surface[i] : kNoSurface;
  const glm::ivec3 d = v.dims;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const std::size_t i = (std::size_t(z) * std::size_t(d.y) + std::size_t(y)) * std::size_t(d.x) + std::size_t(x);
        bool mixed = false;
        for (int c = 0; c < 27 && !mixed; ++c) {
          const glm::ivec3 q = glm::clamp(glm::ivec3(x + c % 3 - 1, y + (c / 3) % 3 - 1, z + c / 9 - 1), glm::ivec3(0), d - 1);
          mixed = f[2 * ((std::size_t(q.z) * std::size_t(d.y) + std::size_t(q.y)) * std::size_t(d.x) + std::size_t(q.x))] != f[2 * i];
        }
        f[2 * i + 1] = mixed ? 1 : 0;
      }
  b.surface_mixed = std::move(f);  // surface_layer is made by set_look, once the layers are known
  const std::vector<std::uint16_t> u = filled(v, v.u), w = filled(v, v.v);
  std::vector<std::uint16_t> uv(2 * n);
  for (std::size_t i = 0; i < n; ++i) uv[2 * i] = u[i], uv[2 * i + 1] = w[i];
  b.uv = texture_3d(GL_RG16, GL_RG, GL_UNSIGNED_SHORT, v.dims, uv.data(), GL_LINEAR);
  b.time = texture_3d(GL_R32F, GL_RED, GL_FLOAT, v.dims, filled(v, v.time).data(), GL_LINEAR);
  return b;
}

void VolumeBuffers::set_look(const std::vector<SceneStyle::Inflow>& inflow, const VolumeLook& l) {
  const bool new_tables = !tables || l.table != look.table || l.detail_table != look.detail_table;
  const bool new_detail = l.detail != look.detail || (!detail && !l.detail.texels.empty());
  look = l;
  if (new_tables) upload_tables();
  if (new_detail) upload_detail();
  if (inflow == inflow_uploaded && inflow_uploaded.size()) return;
  inflow_uploaded = inflow;
  if (inflow.empty()) return;
  int w = 1, h = 1;
  for (const SceneStyle::Inflow& f : inflow) w = std::max(w, f.texture.width), h = std::max(h, f.texture.height);
  GlTexture array = GlTexture::create_texture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(array.get(), 1, GL_RGBA8, w, h, GLsizei(inflow.size()));
  const std::array<std::uint8_t, 256> layers_before = layer_of_surface;
  layer_of_surface.fill(0);
  for (std::size_t k = 0; k < inflow.size(); ++k) {
    const InflowTexture& t = inflow[k].texture;
    // Every layer the largest size: a smaller texture is resampled to it, nearest texel.
    std::vector<glm::vec4> texels(std::size_t(w) * std::size_t(h));
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) texels[std::size_t(j) * std::size_t(w) + std::size_t(i)] = t.at(i * t.width / w, j * t.height / h);
    glTextureSubImage3D(array.get(), 0, 0, 0, GLint(k), w, h, 1, GL_RGBA, GL_FLOAT, texels.data());
    layer_of_surface[inflow[k].surface] = std::uint8_t(k + 1);
  }
  if (layer_of_surface != layers_before || !surface_layer) upload_surface_layers();
  glTextureParameteri(array.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(array.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(array.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(array.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  inflow_array = std::move(array);
}

void VolumeBuffers::upload_surface_layers() {
  std::vector<std::uint8_t> texels = surface_mixed;
  for (std::size_t i = 0; i < texels.size(); i += 2) texels[i] = layer_of_surface[texels[i]];
  surface_layer = texture_3d(GL_RG8UI, GL_RG_INTEGER, GL_UNSIGNED_BYTE, dims, texels.data(), GL_NEAREST);
}

void VolumeBuffers::upload_tables() {
  // Both tables at the larger one's size (an empty table is 1 everywhere), repeating over t.
  const std::vector<float>* both[2] = {&look.table.values, &look.detail_table.values};
  const int n = int(std::max<std::size_t>({2, both[0]->size(), both[1]->size()}));
  std::vector<float> texels(2 * std::size_t(n), 1.f);
  for (int layer = 0; layer < 2; ++layer) {
    const std::vector<float>& v = *both[layer];
    if (v.empty()) continue;
    for (int k = 0; k < n; ++k) texels[std::size_t(layer * n + k)] = v[std::size_t(k) * v.size() / std::size_t(n)];
  }
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_1D_ARRAY);
  glTextureStorage2D(t.get(), 1, GL_R16F, n, 2);
  glTextureSubImage2D(t.get(), 0, 0, 0, n, 2, GL_RED, GL_FLOAT, texels.data());
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  tables = std::move(t);
}

void VolumeBuffers::upload_detail() {
  const InflowTexture& d = look.detail;
  if (d.texels.empty()) {
    detail = {};
    return;
  }
  // Mipmapped: the detail is high-frequency, and seen from afar it must average, not alias.
  const int levels = 1 + int(std::floor(std::log2(float(std::max(d.width, d.height)))));
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(t.get(), levels, GL_RGBA8, d.width, d.height);
  glTextureSubImage2D(t.get(), 0, 0, 0, d.width, d.height, GL_RGBA, GL_FLOAT, d.texels.data());
  glGenerateTextureMipmap(t.get());
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  detail = std::move(t);
}

}  // namespace fc
