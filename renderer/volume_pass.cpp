// The implicit flow volume's pass (shaders/volume.frag).
#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

void draw_volume_pass(const PassInputs& in) {
  const VolumeBuffers& v = *in.volume;
  FrameTargets& t = in.targets;
  const GLuint prog = in.programs.get({"fullscreen.vert", "volume.frag"});
  set_frame_uniforms(prog, in.frame);
  glUniform4fv(glGetUniformLocation(prog, "u_pixel_to_ndc"), 1, glm::value_ptr(in.frame.pixel_to_ndc));
  const glm::vec3 hi = v.origin + v.spacing * glm::vec3(v.dims - 1);
  glUniform3fv(glGetUniformLocation(prog, "u_box_lo"), 1, glm::value_ptr(v.origin));
  glUniform3fv(glGetUniformLocation(prog, "u_box_hi"), 1, glm::value_ptr(hi));
  glUniform3fv(glGetUniformLocation(prog, "u_dims"), 1, glm::value_ptr(glm::vec3(v.dims)));
  // Half a sample spacing a step: every sample of the grid is met.
  glUniform1f(glGetUniformLocation(prog, "u_step"), 0.5f * std::min({v.spacing.x, v.spacing.y, v.spacing.z}));
  glUniform1f(glGetUniformLocation(prog, "u_density"), v.density);
  glBindTextureUnit(unit::kOpaqueDepth, t.depth.get());
  glBindTextureUnit(unit::kVolumeSurface, v.surface.get());
  glBindTextureUnit(unit::kVolumeUv, v.uv.get());
  glBindTextureUnit(unit::kInflow, v.inflow_array.get());
  glBindTextureUnit(unit::kInflowLayers, v.layer_of_surface.get());
  glUniform1i(glGetUniformLocation(prog, "u_opaque_depth"), unit::kOpaqueDepth);
  glUniform1i(glGetUniformLocation(prog, "u_surface"), unit::kVolumeSurface);
  glUniform1i(glGetUniformLocation(prog, "u_uv"), unit::kVolumeUv);
  glUniform1i(glGetUniformLocation(prog, "u_inflow"), unit::kInflow);
  glUniform1i(glGetUniformLocation(prog, "u_layer_of_surface"), unit::kInflowLayers);
  glBindFramebuffer(GL_FRAMEBUFFER, t.color_fbo.get());
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over the opaque image
  draw_fullscreen_triangle(in.fullscreen_vao);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
}

}  // namespace fc
