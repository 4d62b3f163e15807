// Illuminated lines in the passes. Halos go first, with depth (illuminated-lines paper §5):
// each is the ring around its line, pushed a little behind it, so a line passing behind is
// cut next to the line in front while lines that touch in depth are not; invisible halos
// write depth only, so the background shows through the cut. Then opaque lines. Transparent
// lines go through the view's technique with the meshes, drawn from both sides (their mitred
// strips cover each pixel once).
#include <optional>
#include <string>

#include "renderer/passes.h"

namespace fc {

GLuint use_line_program(const PassInputs& in, int pass, const std::string& defines) {
  const GLuint prog = in.programs.get({"line.vert", "line.frag"}, "#define LINE_PASS " + std::to_string(pass) + "\n" + defines + "\n" + in.frame.features);
  set_frame_uniforms(prog, in.frame);
  return prog;
}

void draw_line_halos(const PassInputs& in) {
  std::optional<TimedPass> timed;
  GLuint variants[2] = {0, 0};  // visible, invisible
  for (const auto* list : {&in.opaque_lines, &in.transparent_lines})
    for (const LineBuffers* l : *list) {
      if (!l->has_halo()) continue;
      if (!timed) timed.emplace(in.timer, Pass::Halos);
      // Its own variant: an invisible halo writes depth alone, a visible one its colour unshaded.
      const bool invisible = l->style.halo == HaloMode::Invisible;
      GLuint& prog = variants[invisible];
      if (!prog) prog = use_line_program(in, 0, invisible ? "#define LINE_HALO 2" : "#define LINE_HALO 1");
      glUseProgram(prog);
      if (invisible) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      l->draw(prog, true, in.scene_radius, in.view.background, in.frame.exact);
      if (invisible) glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
}

void draw_opaque_lines(const PassInputs& in) {
  if (in.opaque_lines.empty()) return;
  const TimedPass timed(in.timer, Pass::Lines);
  const GLuint prog = use_line_program(in, 0);
  for (const LineBuffers* l : in.opaque_lines) l->draw(prog, false, in.scene_radius, in.view.background);
}

void draw_transparent_lines(const PassInputs& in, GLuint prog) {
  glDisable(GL_CULL_FACE);
  for (const LineBuffers* l : in.transparent_lines) l->draw(prog, false, in.scene_radius, in.view.background);
}

}  // namespace fc
