// Halos, then opaque surfaces and lines (renderer/line_pass.cpp): shading into the colour
// target, viewer-facing normals into the second target when the outline pass will read them,
// depth written (it occludes every transparent fragment behind it). Surfaces are GGX-shaded.
#include "renderer/passes.h"

namespace fc {

void draw_opaque_pass(const PassInputs& in) {
  const PassStateGuard guard;
  const GLenum color_and_normal[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  // Without outlines nothing reads the normals: writing them costs every fragment 16 bytes.
  glNamedFramebufferDrawBuffers(in.targets.fbo.get(), in.view.outlines ? 2 : 1, color_and_normal);
  glBindFramebuffer(GL_FRAMEBUFFER, in.targets.fbo.get());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // lines and halos; surfaces cull as their mesh allows
  draw_line_halos(in);
  if (!in.opaque.empty()) {
    const TimedPass timed(in.timer, Pass::Opaque);
    draw_surfaces(in, in.opaque, "mesh.frag", in.frame.features, BackFaces::CulledWhereHidden);
    glDisable(GL_CULL_FACE);
  }
  draw_opaque_lines(in);
  glNamedFramebufferDrawBuffer(in.targets.fbo.get(), GL_COLOR_ATTACHMENT0);
  if (in.view.panel_texture) {
    const TimedPass timed(in.timer, Pass::Opaque);
    draw_room_panel(in);
  }
}

}  // namespace fc
