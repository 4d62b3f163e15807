// Moment-based order-independent transparency (Münstermann et al. 2018): (1) every transparent
// fragment adds its absorbance moments, additively; (2) every fragment adds its colour weighted
// by alpha and the transmittance the moments reconstruct in front of it; (3) a full-screen
// pass normalizes that sum and puts it "over" the opaque image, covering 1 - exp(-b0). The
// opaque depth rejects fragments behind opaque surfaces in (1) and (2). An implicit flow volume's
// samples take part in (1) and (2) as fragments (renderer/volume_pass.cpp).
#include <string>

#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {
std::string moment_defines(const View& v) {
  return "#define MOMENT_COUNT " + std::to_string(v.moments) + "\n#define TRIGONOMETRIC " + (v.trigonometric_moments ? "1" : "0");
}
}  // namespace

void draw_mboit_passes(const PassInputs& in) {
  const PassStateGuard guard;
  FrameTargets& t = in.targets;
  t.ensure_mboit();
  const std::string defines = moment_defines(in.view) + "\n" + in.frame.features;
  const GLuint composite = in.programs.get({"fullscreen.vert", "mboit_composite.frag"});
  const float zero[4] = {0, 0, 0, 0};
  auto time = [&](Pass p) {
    if (in.timer) in.timer->begin(p);
  };
  time(Pass::Moments);
  begin_transparent_geometry(in);
  glBlendFunc(GL_ONE, GL_ONE);
  const bool extra = in.view.moments > 4;
  const GLenum targets[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glNamedFramebufferDrawBuffers(t.moment_fbo.get(), extra ? 3 : 2, targets);
  glBindFramebuffer(GL_FRAMEBUFFER, t.moment_fbo.get());
  for (int i = 0; i < (extra ? 3 : 2); ++i) glClearNamedFramebufferfv(t.moment_fbo.get(), GL_COLOR, i, zero);
  draw_surfaces(in, in.transparent, "mboit_moments.frag", defines, BackFaces::Culled);
  if (!in.transparent_lines.empty()) draw_transparent_lines(in, use_line_program(in, 1, moment_defines(in.view)));
  if (in.volume) {  // its samples add their moments as fragments do
    glNamedFramebufferDrawBuffers(t.moment_color_fbo.get(), extra ? 3 : 2, targets);
    glBindFramebuffer(GL_FRAMEBUFFER, t.moment_color_fbo.get());
    use_volume_program(in, "volume_moments.frag", defines);
    draw_volume_rays(in);
    begin_transparent_geometry(in);
    glBlendFunc(GL_ONE, GL_ONE);
  }

  time(Pass::Resolve);
  glBindFramebuffer(GL_FRAMEBUFFER, t.accum_fbo.get());
  glClearNamedFramebufferfv(t.accum_fbo.get(), GL_COLOR, 0, zero);
  glBindTextureUnit(unit::kMomentB0, t.b0.get());
  glBindTextureUnit(unit::kMoments, t.b.get());
  glBindTextureUnit(unit::kMomentsExtra, t.b_extra.get());
  auto moment_samplers = [](GLuint prog) {
    glUniform1i(glGetUniformLocation(prog, "u_b0"), unit::kMomentB0);
    glUniform1i(glGetUniformLocation(prog, "u_b"), unit::kMoments);
    glUniform1i(glGetUniformLocation(prog, "u_b_extra"), unit::kMomentsExtra);
  };
  draw_surfaces(in, in.transparent, "mboit_resolve.frag", defines, BackFaces::Culled, moment_samplers);
  if (!in.transparent_lines.empty()) {
    const GLuint lines = use_line_program(in, 2, moment_defines(in.view));
    moment_samplers(lines);
    draw_transparent_lines(in, lines);
    glEnable(GL_CULL_FACE);
  }
  if (in.volume) {
    glBindFramebuffer(GL_FRAMEBUFFER, t.accum_color_fbo.get());
    const GLuint volume = use_volume_program(in, "volume_resolve.frag", defines);
    moment_samplers(volume);
    draw_volume_rays(in);
  }

  time(Pass::Composite);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over the opaque image
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  glNamedFramebufferDrawBuffer(t.fbo.get(), GL_COLOR_ATTACHMENT0);
  glUseProgram(composite);
  glBindTextureUnit(unit::kMomentB0, t.b0.get());
  glBindTextureUnit(unit::kAccumulated, t.accum.get());
  glUniform1i(glGetUniformLocation(composite, "u_b0"), unit::kMomentB0);
  glUniform1i(glGetUniformLocation(composite, "u_accum"), unit::kAccumulated);
  draw_fullscreen_triangle(in.fullscreen_vao);
  if (in.timer) in.timer->end();
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace fc
