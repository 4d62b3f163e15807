#pragma once
// GL objects that own themselves (STYLE.md): move-only, deleted at scope end; the object's
// context must be current. Typed by kind, so a texture cannot be passed as a buffer.
#include <epoxy/gl.h>

#include <utility>

namespace fc {

enum class GlKind { Buffer, Texture, Framebuffer, Renderbuffer, VertexArray, Program, Shader, Query };

template <GlKind K>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(GLuint id) : id_(id) {}
  GlObject(GlObject&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  ~GlObject() { reset(); }

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

  static GlObject create() {
    GLuint id = 0;
    if constexpr (K == GlKind::Buffer) glCreateBuffers(1, &id);
    if constexpr (K == GlKind::Framebuffer) glCreateFramebuffers(1, &id);
    if constexpr (K == GlKind::Renderbuffer) glCreateRenderbuffers(1, &id);
    if constexpr (K == GlKind::VertexArray) glCreateVertexArrays(1, &id);
    if constexpr (K == GlKind::Program) id = glCreateProgram();
    return GlObject(id);
  }
  static GlObject create_texture(GLenum target) {
    static_assert(K == GlKind::Texture);
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return GlObject(id);
  }
  static GlObject create_query(GLenum target) {
    static_assert(K == GlKind::Query);
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return GlObject(id);
  }
  static GlObject create_shader(GLenum stage) {
    static_assert(K == GlKind::Shader);
    return GlObject(glCreateShader(stage));
  }

 private:
  void reset() {
    if (!id_) return;
    if constexpr (K == GlKind::Buffer) glDeleteBuffers(1, &id_);
    if constexpr (K == GlKind::Texture) glDeleteTextures(1, &id_);
    if constexpr (K == GlKind::Framebuffer) glDeleteFramebuffers(1, &id_);
    if constexpr (K == GlKind::Renderbuffer) glDeleteRenderbuffers(1, &id_);
    if constexpr (K == GlKind::VertexArray) glDeleteVertexArrays(1, &id_);
    if constexpr (K == GlKind::Program) glDeleteProgram(id_);
    if constexpr (K == GlKind::Shader) glDeleteShader(id_);
    if constexpr (K == GlKind::Query) glDeleteQueries(1, &id_);
    id_ = 0;
  }
  GLuint id_ = 0;
};

using GlBuffer = GlObject<GlKind::Buffer>;
using GlTexture = GlObject<GlKind::Texture>;
using GlFramebuffer = GlObject<GlKind::Framebuffer>;
using GlRenderbuffer = GlObject<GlKind::Renderbuffer>;
using GlVertexArray = GlObject<GlKind::VertexArray>;
using GlProgram = GlObject<GlKind::Program>;
using GlShader = GlObject<GlKind::Shader>;
using GlQuery = GlObject<GlKind::Query>;

}  // namespace fc
