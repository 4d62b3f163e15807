// Silhouette and crease outlines (§4.1, [ND03]) from the opaque pass's normals and eye distances,
// blended over the colour. It reads neighbours up to the outline width away, which the guard
// band supplies at the image edges.
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

void draw_outline_pass(const PassInputs& in) {
  const PassStateGuard guard;
  const TimedPass timed(in.timer, Pass::Outlines);
  const View& v = in.view;
  glBindFramebuffer(GL_FRAMEBUFFER, in.targets.fbo.get());
  glNamedFramebufferDrawBuffer(in.targets.fbo.get(), GL_COLOR_ATTACHMENT0);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const GLuint o = in.programs.get({"fullscreen.vert", "outline.frag"});
  glUseProgram(o);
  glBindTextureUnit(unit::kNormals, in.targets.normal.get());
  glUniform1i(glGetUniformLocation(o, "u_normal"), unit::kNormals);
  glUniform1f(glGetUniformLocation(o, "u_width"), v.outline_width);
  glUniform1f(glGetUniformLocation(o, "u_depth_jump"), v.outline_depth_jump);
  glUniform1f(glGetUniformLocation(o, "u_crease_cos"), std::cos(glm::radians(v.crease_degrees)));
  glUniform4fv(glGetUniformLocation(o, "u_outline_color"), 1, &v.outline_color.x);
  draw_fullscreen_triangle(in.fullscreen_vao);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

}  // namespace fc
