// The implicit flow volume's passes (shaders/volume*.frag): alone over the opaque image, inside
// the MBOIT moment and resolve passes, and between the peeled layers of exact transparency.
#include <algorithm>
#include <cmath>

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

void draw_volume_rays(const PassInputs& in) {
  // Only the target pixels whose rays can meet the box are shaded: those inside the rectangle
  // around its corners' projections, widened by two pixels against rounding (rays outside it
  // miss the box and leave nothing, so every tile still draws exactly its part). A corner at or
  // behind the eye plane gives no such rectangle: then every pixel.
  const VolumeBuffers& v = *in.volume;
  const glm::vec3 lo = v.origin, hi = v.origin + v.spacing * glm::vec3(v.dims - 1);
  const glm::vec4& p2n = in.frame.pixel_to_ndc;  // ndc = (pixel + 0.5) * xy + zw
  glm::vec2 first(1e30f), last(-1e30f);
  bool bounded = true;
  for (int c = 0; c < 8; ++c) {
    const glm::vec4 clip = in.frame.view_projection * glm::vec4(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z, 1.f);
    if (!(clip.w > 1e-6f)) {
      bounded = false;
      break;
    }
    const glm::vec2 pixel = (glm::vec2(clip) / clip.w - glm::vec2(p2n.z, p2n.w)) / glm::vec2(p2n.x, p2n.y) - 0.5f;
    first = glm::min(first, pixel), last = glm::max(last, pixel);
  }
  const int w = in.targets.width, h = in.targets.height;
  if (bounded) {
    const int x0 = std::clamp(int(std::floor(first.x)) - 2, 0, w), y0 = std::clamp(int(std::floor(first.y)) - 2, 0, h);
    const int x1 = std::clamp(int(std::ceil(last.x)) + 3, 0, w), y1 = std::clamp(int(std::ceil(last.y)) + 3, 0, h);
    if (x1 <= x0 || y1 <= y0) return;  // the box is beside this target
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);
  }
  draw_fullscreen_triangle(in.fullscreen_vao);
  glDisable(GL_SCISSOR_TEST);
}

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
  sampler(prog, "u_surface_layer", unit::kVolumeSurface, v.surface_layer.get());
  sampler(prog, "u_uv", unit::kVolumeUv, v.uv.get());
  sampler(prog, "u_time", unit::kVolumeTime, v.time.get());
  sampler(prog, "u_inflow", unit::kInflow, v.inflow_array.get());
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
  draw_volume_rays(in);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
}

void draw_volume_segment(const PassInputs& in, GLuint previous_depth, GLuint layer_depth) {
  const GLuint prog = use_volume_program(in, "volume.frag");
  glUniform1i(glGetUniformLocation(prog, "u_segment"), 1);
  sampler(prog, "u_previous_depth", unit::kPreviousDepth, previous_depth);
  sampler(prog, "u_layer_depth", unit::kLayerDepth, layer_depth);
  draw_volume_rays(in);
  glDepthMask(GL_TRUE);  // depth peeling goes on with its next layer
  glEnable(GL_DEPTH_TEST);
}

}  // namespace fc
