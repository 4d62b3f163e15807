#include "renderer/frame_targets.h"

#include <stdexcept>

namespace fc {

namespace {
GlTexture target(GLenum format, int width, int height) {
  GlTexture t = GlTexture::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(t.get(), 1, format, width, height);
  return t;
}

void check_complete(const GlFramebuffer& f, const char* what) {
  if (glCheckNamedFramebufferStatus(f.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string(what) + " framebuffer is incomplete");
  }
}
}  // namespace

void FrameTargets::resize(int w, int h) {
  if (w == width && h == height && fbo) return;
  *this = FrameTargets{};
  width = w;
  height = h;
  color = target(GL_RGBA32F, w, h);
  normal = target(GL_RGBA32F, w, h);  // viewer-facing normal and eye distance, for outlines
  depth = target(GL_DEPTH_COMPONENT32F, w, h);  // a texture: outlines and peeling read it
  fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, color.get(), 0);
  glNamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT1, normal.get(), 0);
  glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
  check_complete(fbo, "offscreen");
  color_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(color_fbo.get(), GL_COLOR_ATTACHMENT0, color.get(), 0);
  check_complete(color_fbo, "colour");
}

void FrameTargets::ensure_mboit() {
  if (moment_fbo) return;
  b0 = target(GL_R32F, width, height);
  b = target(GL_RGBA32F, width, height);
  b_extra = target(GL_RGBA32F, width, height);
  ensure_accumulation();
  moment_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(moment_fbo.get(), GL_COLOR_ATTACHMENT0, b0.get(), 0);
  glNamedFramebufferTexture(moment_fbo.get(), GL_COLOR_ATTACHMENT1, b.get(), 0);
  glNamedFramebufferTexture(moment_fbo.get(), GL_COLOR_ATTACHMENT2, b_extra.get(), 0);
  glNamedFramebufferTexture(moment_fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
  check_complete(moment_fbo, "MBOIT moment");
  moment_color_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(moment_color_fbo.get(), GL_COLOR_ATTACHMENT0, b0.get(), 0);
  glNamedFramebufferTexture(moment_color_fbo.get(), GL_COLOR_ATTACHMENT1, b.get(), 0);
  glNamedFramebufferTexture(moment_color_fbo.get(), GL_COLOR_ATTACHMENT2, b_extra.get(), 0);
  check_complete(moment_color_fbo, "MBOIT moment (colour)");
}

void FrameTargets::ensure_accumulation() {
  if (accum_fbo) return;
  accum = target(GL_RGBA32F, width, height);
  accum_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(accum_fbo.get(), GL_COLOR_ATTACHMENT0, accum.get(), 0);
  glNamedFramebufferTexture(accum_fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
  check_complete(accum_fbo, "accumulation");
  accum_color_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(accum_color_fbo.get(), GL_COLOR_ATTACHMENT0, accum.get(), 0);
  check_complete(accum_color_fbo, "accumulation (colour)");
}

void FrameTargets::ensure_peeling() {
  if (peel_fbo) return;
  ensure_accumulation();
  peel_color = target(GL_RGBA32F, width, height);
  for (GlTexture& d : peel_depth) d = target(GL_DEPTH_COMPONENT32F, width, height);
  peel_fbo = GlFramebuffer::create();
  glNamedFramebufferTexture(peel_fbo.get(), GL_COLOR_ATTACHMENT0, peel_color.get(), 0);
}

}  // namespace fc
