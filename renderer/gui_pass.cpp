#include "renderer/gui_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include <glm/common.hpp>

#include "core/colormap.h"
#include "renderer/gl/program.h"
#include "renderer/gl/upload.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {
float to_linear(float s) { return srgb_to_linear(s); }
float to_srgb(float l) { return linear_to_srgb(std::clamp(l, 0.f, 1.f)); }
}  // namespace

GuiPass::GuiPass() : program_(link_program({"gui.vert", "gui.frag"})), vao_(GlVertexArray::create()) {
  glEnableVertexArrayAttrib(vao_.get(), 0);
  glEnableVertexArrayAttrib(vao_.get(), 1);
  glEnableVertexArrayAttrib(vao_.get(), 2);
  glVertexArrayAttribFormat(vao_.get(), 0, 2, GL_FLOAT, GL_FALSE, GLuint(offsetof(GuiVertex, position)));
  glVertexArrayAttribFormat(vao_.get(), 1, 2, GL_FLOAT, GL_FALSE, GLuint(offsetof(GuiVertex, uv)));
  glVertexArrayAttribFormat(vao_.get(), 2, 4, GL_UNSIGNED_BYTE, GL_TRUE, GLuint(offsetof(GuiVertex, rgba)));
  for (GLuint a = 0; a < 3; ++a) glVertexArrayAttribBinding(vao_.get(), a, 0);
}

void GuiPass::upload_font(const GuiFontAtlas& font) {
  if (font_ && font_of_ == &font && font_version_ == font.version) return;
  if (font.width <= 0 || font.height <= 0 || font.rgba.size() != std::size_t(font.width) * std::size_t(font.height) * 4)
    throw std::invalid_argument("GUI font atlas: its pixels do not match its size");
  font_ = GlTexture::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(font_.get(), 1, GL_RGBA8, font.width, font.height);
  glTextureSubImage2D(font_.get(), 0, 0, 0, font.width, font.height, GL_RGBA, GL_UNSIGNED_BYTE, font.rgba.data());
  glTextureParameteri(font_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(font_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  font_of_ = &font;
  font_version_ = font.version;
}

void GuiPass::draw(const GuiDrawList& list, GLuint framebuffer, const glm::ivec4& viewport) {
  if (list.empty() || !list.font) return;
  for (std::uint32_t i : list.indices)
    if (i >= list.vertices.size()) throw std::invalid_argument("GUI draw list: an index past its vertices");
  upload_font(*list.font);
  fill_stream_buffer(vertices_, vertex_bytes_, list.vertices.data(), list.vertices.size() * sizeof(GuiVertex));
  fill_stream_buffer(indices_, index_bytes_, list.indices.data(), list.indices.size() * sizeof(std::uint32_t));
  glVertexArrayVertexBuffer(vao_.get(), 0, vertices_.get(), 0, sizeof(GuiVertex));
  glVertexArrayElementBuffer(vao_.get(), indices_.get());
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glUseProgram(program_.get());
  glUniform2f(glGetUniformLocation(program_.get(), "u_size"), float(viewport.z), float(viewport.w));
  glBindTextureUnit(unit::kGuiFont, font_.get());
  glUniform1i(glGetUniformLocation(program_.get(), "u_font"), unit::kGuiFont);
  glBindVertexArray(vao_.get());
  for (const GuiCommand& c : list.commands) {
    const int x0 = std::max(0, int(std::floor(c.clip.x))), y0 = std::max(0, int(std::floor(c.clip.y)));
    const int x1 = std::min(viewport.z, int(std::ceil(c.clip.z))), y1 = std::min(viewport.w, int(std::ceil(c.clip.w)));
    if (x1 <= x0 || y1 <= y0 || std::size_t(c.first_index) + c.index_count > list.indices.size()) continue;
    glScissor(viewport.x + x0, viewport.y + viewport.w - y1, x1 - x0, y1 - y0);
    glDrawElements(GL_TRIANGLES, GLsizei(c.index_count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t(c.first_index) * sizeof(std::uint32_t)));
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

GLuint GuiPass::draw_to_texture(const GuiDrawList& list) {
  const glm::ivec2 size = glm::max(list.size, glm::ivec2(1));
  if (!target_ || size != target_size_) {
    target_ = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(target_.get(), 1, GL_RGBA8, size.x, size.y);
    glTextureParameteri(target_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(target_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    framebuffer_ = GlFramebuffer::create();
    glNamedFramebufferTexture(framebuffer_.get(), GL_COLOR_ATTACHMENT0, target_.get(), 0);
    target_size_ = size;
  }
  const float clear[4] = {0.f, 0.f, 0.f, 0.f};
  glClearNamedFramebufferfv(framebuffer_.get(), GL_COLOR, 0, clear);
  draw(list, framebuffer_.get(), {0, 0, size.x, size.y});
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return target_.get();
}

Image GuiPass::capture_texture() const {
  Image img;
  if (!target_) return img;
  img.width = target_size_.x, img.height = target_size_.y;
  std::vector<std::uint8_t> rgba(std::size_t(img.width) * std::size_t(img.height) * 4);
  glGetTextureImage(target_.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(rgba.size()), rgba.data());
  img.pixels.resize(std::size_t(img.width) * std::size_t(img.height));
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = &rgba[(std::size_t(img.height - 1 - y) * std::size_t(img.width) + std::size_t(x)) * 4];  // GL rows are bottom up
      img.pixels[std::size_t(y) * std::size_t(img.width) + std::size_t(x)] = {to_linear(p[0] / 255.f), to_linear(p[1] / 255.f), to_linear(p[2] / 255.f), p[3] / 255.f};
    }
  }
  return img;
}

void composite_gui(Image& image, const Image& gui) {
  const int w = std::min(image.width, gui.width), h = std::min(image.height, gui.height);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      glm::vec4& d = image.pixels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
      const glm::vec4 g = gui.pixels[std::size_t(y) * std::size_t(gui.width) + std::size_t(x)];
      if (g.a <= 0.f && g.r <= 0.f && g.g <= 0.f && g.b <= 0.f) continue;
      for (int k = 0; k < 3; ++k) d[k] = to_linear(std::clamp(to_srgb(g[k]) + to_srgb(d[k]) * (1.f - g.a), 0.f, 1.f));
      d.a = g.a + d.a * (1.f - g.a);
    }
  }
}

}  // namespace fc
