// The implicit flow volume's passes (shaders/volume*.frag): alone over the opaque image, inside
// the MBOIT moment and resolve passes, and between the peeled layers of exact transparency.
#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {

void sampler(GLuint prog, const char* name, GLuint unit, GLuint texture) {
  glBindTextureUnit(unit, texture);
  glUniform1i(glGetUniformLocation(prog, name), GLint(unit));
}

}  // namespace

GLuint use_volume_program(const PassInputs& in, const char* fragment, const std::string& defines) {
  const VolumeBuffers& v = *in.volume;
  const VolumeLook& look = v.look;
  const bool detail = bool(v.detail);
  const bool timed = !look.table.values.empty() || look.age_from >= 0.f || (detail && !look.detail_table.values.empty());
  // The detail mode and whether t is read are compiled in, not uniforms: a rasterizer on the CPU
  // (llvmpipe) runs both sides of a branch under a mask, so the untaken detail lookups cost as
  // much as taken ones (there they took two thirds of the march).
  const std::string look_defines = "#define DETAIL_MODE " + std::to_string(detail ? 1 + int(look.detail_mode) : 0) + "\n#define TIMED " + (timed ? "1" : "0");
  const GLuint prog = in.programs.get({"fullscreen.vert", fragment}, defines.empty() ? look_defines : defines + "\n" + look_defines);
  set_frame_uniforms(prog, in.frame);
  const glm::vec3 hi = v.origin + v.spacing * glm::vec3(v.dims - 1);
  glUniform3fv(glGetUniformLocation(prog, "u_box_lo"), 1, glm::value_ptr(v.origin));
  glUniform3fv(glGetUniformLocation(prog, "u_box_hi"), 1, glm::value_ptr(hi));
  glUniform3fv(glGetUniformLocation(prog, "u_dims"), 1, glm::value_ptr(glm::vec3(v.dims)));
  const glm::vec3 dims(v.dims), scale = (dims - 1.f) / ((hi - v.origin) * dims), offset = (0.5f - v.origin * (dims - 1.f) / (hi - v.origin)) / dims;
  glUniform3fv(glGetUniformLocation(prog, "u_tc_scale"), 1, glm::value_ptr(scale));
  glUniform3fv(glGetUniformLocation(prog, "u_tc_offset"), 1, glm::value_ptr(offset));
  // A sample spacing a step, as the paper's slices are spaced.
  glUniform1f(glGetUniformLocation(prog, "u_step"), std::min({v.spacing.x, v.spacing.y, v.spacing.z}));
  glUniform1f(glGetUniformLocation(prog, "u_density"), look.density);
  const float phase = in.view.phase;
  const glm::vec4 shift{1.f / look.table.period, look.table.cycles * phase, 1.f / look.detail_table.period, look.detail_table.cycles * phase};
  glUniform4fv(glGetUniformLocation(prog, "u_table_shift"), 1, glm::value_ptr(shift));
  glUniform1f(glGetUniformLocation(prog, "u_age"), release_age(look, phase));
  glUniform2fv(glGetUniformLocation(prog, "u_detail_tiles"), 1, glm::value_ptr(look.detail_tiles));
  sampler(prog, "u_opaque_depth", unit::kOpaqueDepth, in.targets.depth.get());
  sampler(prog, "u_surface", unit::kVolumeSurface, v.surface.get());
  sampler(prog, "u_uv", unit::kVolumeUv, v.uv.get());
  sampler(prog, "u_time", unit::kVolumeTime, v.time.get());
  sampler(prog, "u_inflow", unit::kInflow, v.inflow_array.get());
  // A uniform array, not a texture: one lookup per sample fewer on the march's hot path; four
  // to a vector, so 256 uniform components however a driver pads arrays of scalars.
  glUniform4iv(glGetUniformLocation(prog, "u_layer_of_surface"), GLsizei(v.layer_of_surface.size() / 4), v.layer_of_surface.data());
  sampler(prog, "u_tables", unit::kVolumeTables, v.tables.get());
  sampler(prog, "u_detail", unit::kVolumeDetail, detail ? v.detail.get() : 0);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  return prog;
}

void draw_volume_pass(const PassInputs& in) {
  const PassStateGuard guard;
  const TimedPass timed(in.timer, Pass::Volume);
  FrameTargets& t = in.targets;
  const GLuint prog = use_volume_program(in, "volume.frag");
  glUniform1i(glGetUniformLocation(prog, "u_segment"), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, t.color_fbo.get());
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over the opaque image
  draw_fullscreen_triangle(in.fullscreen_vao);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
}

void draw_volume_segment(const PassInputs& in, GLuint previous_depth, GLuint layer_depth) {
  const GLuint prog = use_volume_program(in, "volume.frag");
  glUniform1i(glGetUniformLocation(prog, "u_segment"), 1);
  sampler(prog, "u_previous_depth", unit::kPreviousDepth, previous_depth);
  sampler(prog, "u_layer_depth", unit::kLayerDepth, layer_depth);
  draw_fullscreen_triangle(in.fullscreen_vao);
  glDepthMask(GL_TRUE);  // depth peeling goes on with its next layer
  glEnable(GL_DEPTH_TEST);
}

}  // namespace fc
