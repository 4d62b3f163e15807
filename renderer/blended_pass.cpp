// Transparent surfaces blended "over" in draw order (premultiplied), behind-opaque fragments
// rejected by the opaque depth: exact for one layer, order-dependent for more.
#include "renderer/passes.h"

namespace fc {

void draw_blended_pass(const PassInputs& in) {
  const PassStateGuard guard;
  const TimedPass timed(in.timer, Pass::Blended);
  glBindFramebuffer(GL_FRAMEBUFFER, in.targets.fbo.get());
  glNamedFramebufferDrawBuffer(in.targets.fbo.get(), GL_COLOR_ATTACHMENT0);
  begin_transparent_geometry(in);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw_surfaces(in, in.transparent, "mesh_volumetric.frag", in.frame.features, BackFaces::Culled);
  if (!in.transparent_lines.empty()) draw_transparent_lines(in, use_line_program(in, 3));
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
}

}  // namespace fc
