#pragma once
// Draws a front end's plain draw lists (core/gui_draw_list.h: the operator console) with GL:
// over a window's image, into a texture (the CAVE's console panel), or into an image for
// headless capture. Blends in sRGB, as GUI colours are meant. A GL 4.5 context must be
// current for every call, the destructor included.
#include <cstdint>

#include <glm/vec4.hpp>

#include "core/gui_draw_list.h"
#include "renderer/gl/gl_object.h"
#include "renderer/image.h"

namespace fc {

class GuiPass {
 public:
  GuiPass();
  // Draws `list` over `framebuffer`'s `viewport` (x, y from the bottom left, the list's size).
  void draw(const GuiDrawList& list, GLuint framebuffer, const glm::ivec4& viewport);
  // Draws `list` over transparent black into this pass's RGBA8 texture of the list's size
  // (premultiplied alpha) and returns it.
  GLuint draw_to_texture(const GuiDrawList& list);
  // The texture's pixels: linear RGB, the GUI's coverage in alpha (premultiplied), top row first.
  Image capture_texture() const;

 private:
  void upload_font(const GuiFontAtlas& font);
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer vertices_, indices_;
  std::size_t vertex_bytes_ = 0, index_bytes_ = 0;
  GlTexture font_;
  const GuiFontAtlas* font_of_ = nullptr;
  std::uint64_t font_version_ = 0;
  GlTexture target_;
  GlFramebuffer framebuffer_;
  glm::ivec2 target_size_{0};
};

// `gui` (premultiplied, linear RGB from capture_texture) over `image`, blended in sRGB as
// the window would show it.
void composite_gui(Image& image, const Image& gui);

}  // namespace fc
