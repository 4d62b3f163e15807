// The operator console's panel in the room: a textured quad in the colour and depth targets
// after the opaque surfaces, so transparent ones composite in front of it or hide behind it.
#include <glm/gtc/type_ptr.hpp>

#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

void draw_room_panel(const PassInputs& in) {
  const PassStateGuard guard;
  if (!in.view.panel_texture) return;
  glNamedFramebufferDrawBuffer(in.targets.fbo.get(), GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_FRAMEBUFFER, in.targets.fbo.get());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  const GLuint prog = in.programs.get({"room_panel.vert", "room_panel.frag"});
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(in.frame.view_projection));
  glUniform3fv(glGetUniformLocation(prog, "u_corners"), 4, glm::value_ptr(in.view.panel_corners[0]));
  glBindTextureUnit(unit::kGuiPanel, in.view.panel_texture);
  glUniform1i(glGetUniformLocation(prog, "u_gui"), unit::kGuiPanel);
  glBindVertexArray(in.fullscreen_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

}  // namespace fc
