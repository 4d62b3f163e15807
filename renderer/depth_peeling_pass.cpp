// Exact transparency by depth peeling to completion (the reference mode): each pass keeps,
// per pixel, the nearest transparent fragment behind the last peeled layer and in front of
// the opaque depth, and puts it "under" the layers already accumulated. An occlusion query
// ends the loop when a pass peels nothing. The sum then goes "over" the opaque image. An
// implicit flow volume is marched stretch by stretch between the layers: the ground truth.
#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

void draw_depth_peeling(const PassInputs& in) {
  const PassStateGuard guard;
  const TimedPass timed(in.timer, Pass::Peeling);
  FrameTargets& t = in.targets;
  t.ensure_peeling();
  const GLuint copy = in.programs.get({"fullscreen.vert", "copy_texture.frag"});
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(t.accum_fbo.get(), GL_COLOR, 0, zero);
  const float no_depth = 0.f, far_depth = 1.f;
  glClearTexImage(t.peel_depth[1].get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &no_depth);
  GLuint query = 0;
  glGenQueries(1, &query);
  for (int layer = 0; layer < 1024; ++layer) {
    const GlTexture& previous = t.peel_depth[(layer + 1) % 2];
    const GlTexture& current = t.peel_depth[layer % 2];
    glNamedFramebufferTexture(t.peel_fbo.get(), GL_DEPTH_ATTACHMENT, current.get(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, t.peel_fbo.get());
    glDepthMask(GL_TRUE);  // a depth clear obeys the mask
    glClearNamedFramebufferfv(t.peel_fbo.get(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(t.peel_fbo.get(), GL_DEPTH, 0, &far_depth);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glBindTextureUnit(unit::kPreviousDepth, previous.get());
    glBindTextureUnit(unit::kOpaqueDepth, t.depth.get());
    auto depth_samplers = [](GLuint prog) {
      glUniform1i(glGetUniformLocation(prog, "u_previous_depth"), unit::kPreviousDepth);
      glUniform1i(glGetUniformLocation(prog, "u_opaque_depth"), unit::kOpaqueDepth);
    };
    glBeginQuery(GL_ANY_SAMPLES_PASSED, query);
    draw_surfaces(in, in.transparent, "peel.frag", in.frame.features, BackFaces::Culled, depth_samplers);
    if (!in.transparent_lines.empty()) {
      const GLuint lines = use_line_program(in, 4);
      depth_samplers(lines);
      draw_transparent_lines(in, lines);
    }
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint any = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &any);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // "under"
    glBindFramebuffer(GL_FRAMEBUFFER, t.accum_color_fbo.get());
    // The volume between the last layer and this one (where none is left, `current` is the
    // far plane: the stretch up to the opaque depth), under the layers in front.
    if (in.volume) draw_volume_segment(in, previous.get(), current.get());
    if (!any) break;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(copy);
    glBindTextureUnit(unit::kCopySource, t.peel_color.get());
    glUniform1i(glGetUniformLocation(copy, "u_source"), unit::kCopySource);
    draw_fullscreen_triangle(in.fullscreen_vao);
  }
  glDeleteQueries(1, &query);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  glNamedFramebufferDrawBuffer(t.fbo.get(), GL_COLOR_ATTACHMENT0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over the opaque image
  glUseProgram(copy);
  glBindTextureUnit(unit::kCopySource, t.accum.get());
  glUniform1i(glGetUniformLocation(copy, "u_source"), unit::kCopySource);
  draw_fullscreen_triangle(in.fullscreen_vao);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace fc
