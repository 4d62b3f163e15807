#include "renderer/legend_pass.h"

#include <cstdint>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "renderer/gl/upload.h"
#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {
// The quads as the shaders read them (std430: three 16-byte members).
struct GpuQuad {
  glm::ivec4 rect;
  glm::ivec4 atlas_kind;
  glm::vec4 color;
};
}  // namespace

const FontAtlas& LegendPass::font_for(int pixel_size) {
  if (font_.pixel_size == pixel_size) return font_;
  // Without a font the layout keeps a text's metrics at every size, and draws no glyph.
  auto without_text = [&] {
    font_ = FontAtlas{};
    font_.pixel_size = pixel_size, font_.ascender = pixel_size * 3 / 4, font_.descender = -pixel_size / 4;
    return std::cref(font_);
  };
  if (font_failed_) return without_text();
  try {
    font_ = rasterize_font(kLegendFontPath, pixel_size);
  } catch (const std::runtime_error& e) {
    std::cerr << "flowcave: the colour legend is drawn without text: " << e.what() << " (install fonts-dejavu-core)\n";
    font_failed_ = true;
    return without_text();
  }
  atlas_ = GlTexture::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(atlas_.get(), 1, GL_R8, font_.width, font_.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(atlas_.get(), 0, 0, 0, font_.width, font_.height, GL_RED, GL_UNSIGNED_BYTE, font_.coverage.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureParameteri(atlas_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(atlas_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return font_;
}

void LegendPass::draw(const ColorLegend& legend, const MaterialTextures& colors, RenderStyle::Corner corner, const glm::ivec4& area,
                      const glm::ivec2& image_from_target, FrameTargets& t, ProgramCache& programs, GLuint vao) {
  const PassStateGuard guard;
  const FontAtlas& font = font_for(legend_font_size({area.z, area.w}));
  quads_ = layout_legend(legend, area, corner, font);
  if (font_failed_) std::erase_if(quads_, [](const LegendQuad& q) { return q.kind == LegendQuad::Kind::Glyph; });
  std::vector<GpuQuad> gpu;
  gpu.reserve(quads_.size());
  for (const LegendQuad& q : quads_) gpu.push_back({q.rect, glm::ivec4(q.atlas, int(q.kind), 0), q.color});
  fill_stream_buffer(buffer_, buffer_bytes_, gpu.data(), gpu.size() * sizeof(GpuQuad));
  glNamedFramebufferDrawBuffer(t.color_fbo.get(), GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_FRAMEBUFFER, t.color_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const GLuint prog = programs.get({"legend.vert", "legend.frag"});
  glUseProgram(prog);
  glUniform2i(glGetUniformLocation(prog, "u_image_from_target"), image_from_target.x, image_from_target.y);
  glUniform2f(glGetUniformLocation(prog, "u_target_size"), float(t.width), float(t.height));
  glBindTextureUnit(unit::kTransfer, colors.transfer.get());
  glUniform1i(glGetUniformLocation(prog, "u_transfer"), unit::kTransfer);
  glBindTextureUnit(unit::kLegendFont, atlas_.get());
  glUniform1i(glGetUniformLocation(prog, "u_font"), unit::kLegendFont);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer_.get());
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 6 * GLsizei(quads_.size()));
  glBindVertexArray(0);
}

}  // namespace fc
