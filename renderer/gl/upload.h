#pragma once
// Immutable GPU copies of host arrays: a buffer, and a linearly filtered 1D float texture
// (transfer functions and lookup tables), clamped at its ends.
#include <algorithm>
#include <cstddef>

#include "renderer/gl/gl_object.h"

namespace fc {

inline GlBuffer upload_buffer(const void* data, std::size_t bytes) {
  GlBuffer b = GlBuffer::create();
  glNamedBufferStorage(b.get(), GLsizeiptr(std::max<std::size_t>(bytes, 4)), bytes ? data : nullptr, 0);
  return b;
}

// A buffer rewritten often (a front end's draw lists, a legend's quads): grows `buffer` to at
// least `bytes` (doubling `capacity`), then writes `data`.
inline void fill_stream_buffer(GlBuffer& buffer, std::size_t& capacity, const void* data, std::size_t bytes) {
  if (bytes > capacity || !buffer) {
    capacity = std::max({bytes, 2 * capacity, std::size_t(64)});
    buffer = GlBuffer::create();
    glNamedBufferData(buffer.get(), GLsizeiptr(capacity), nullptr, GL_STREAM_DRAW);
  }
  if (bytes) glNamedBufferSubData(buffer.get(), 0, GLsizeiptr(bytes), data);
}

inline GlTexture linear_1d(GLenum format, GLenum layout, GLsizei n, const void* data) {
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_1D);
  glTextureStorage1D(t.get(), 1, format, n);
  glTextureSubImage1D(t.get(), 0, 0, n, layout, GL_FLOAT, data);
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace fc
