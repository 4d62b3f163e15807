// What every pass shares: the per-frame uniforms, the transparent-geometry state, the
// full-screen triangle.
#include <algorithm>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/passes.h"

namespace fc {

namespace {
void baseline_state() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}
}  // namespace

PassStateGuard::PassStateGuard() { baseline_state(); }
PassStateGuard::~PassStateGuard() { baseline_state(); }

void set_frame_uniforms(GLuint prog, const FrameUniforms& f) {
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(f.view_projection));
  glUniform3fv(glGetUniformLocation(prog, "u_eye"), 1, glm::value_ptr(f.eye));
  glUniform3fv(glGetUniformLocation(prog, "u_view_dir"), 1, glm::value_ptr(f.view_dir));
  glUniform1i(glGetUniformLocation(prog, "u_orthographic"), f.orthographic);
  glUniform2fv(glGetUniformLocation(prog, "u_moment_range"), 1, glm::value_ptr(f.moment_range));
  glUniform2fv(glGetUniformLocation(prog, "u_viewport_size"), 1, glm::value_ptr(f.viewport_size));
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_inverse_view_projection"), 1, GL_FALSE, glm::value_ptr(f.inverse_view_projection));
  glUniform2fv(glGetUniformLocation(prog, "u_pixel_origin"), 1, glm::value_ptr(f.pixel_origin));
  glUniform1f(glGetUniformLocation(prog, "u_depth_cutoff"), f.depth_cutoff);
  glUniform1fv(glGetUniformLocation(prog, "u_depth_opacity"), 4, f.depth_opacity.data());
  glUniform2fv(glGetUniformLocation(prog, "u_depth_range"), 1, glm::value_ptr(f.moment_range));
  glUniform1i(glGetUniformLocation(prog, "u_pulse_enabled"), f.pulse_enabled);
  glUniform1i(glGetUniformLocation(prog, "u_pulse_width"), f.pulse_enabled && f.pulse_width);
  glUniform1i(glGetUniformLocation(prog, "u_pulse_mode"), int(f.pulse.mode));
  glUniform1f(glGetUniformLocation(prog, "u_pulse_length"), f.pulse.length);
  glUniform1f(glGetUniformLocation(prog, "u_pulse_spacing"), f.pulse.spacing);
  glUniform1f(glGetUniformLocation(prog, "u_phase"), f.phase);
  glUniform1f(glGetUniformLocation(prog, "u_stripe_phase"), f.phase);
  glUniform1i(glGetUniformLocation(prog, "u_pulse_per_segment"), f.pulse_per_segment);
  glUniform2fv(glGetUniformLocation(prog, "u_color_depth_range"), 1, glm::value_ptr(f.color_depth_range));
  glUniform1f(glGetUniformLocation(prog, "u_pixels_per_unit"), f.pixels_per_unit);
  // The headlight and the number of point lights are compiled in (frame_features).
  const int n = std::min(int(f.lighting.lights.size()), kMaxPointLights);
  for (int i = 0; i < n; ++i) {
    const PointLight& l = f.lighting.lights[std::size_t(i)];
    const glm::vec3 radiance = l.color * l.intensity;
    const std::string at = "[" + std::to_string(i) + "]";
    glUniform3fv(glGetUniformLocation(prog, ("u_light_position" + at).c_str()), 1, glm::value_ptr(l.position));
    glUniform3fv(glGetUniformLocation(prog, ("u_light_radiance" + at).c_str()), 1, glm::value_ptr(radiance));
  }
}

void draw_surfaces(const PassInputs& in, const std::vector<const SurfaceBuffers*>& surfaces, std::string_view frag,
                   const std::string& defines, BackFaces backs, const std::function<void(GLuint)>& prepare) {
  GLuint variants[4] = {0, 0, 0, 0};  // by volumetric and striped
  for (const SurfaceBuffers* s : surfaces) {
    const Material& m = s->material;
    const bool volumetric = m.sigma > 0.f, striped = (s->textures.stripes && m.stripes > 0) || m.time_stripes > 0;
    GLuint& prog = variants[2 * int(volumetric) + int(striped)];
    if (!prog) {
      prog = in.programs.get({"mesh.vert", frag}, defines + "\n#define FC_VOLUMETRIC " + (volumetric ? "1" : "0") + "\n#define FC_STRIPES " +
                                                      (striped ? "1" : "0") + "\n");
      set_frame_uniforms(prog, in.frame);
      if (prepare) prepare(prog);
    }
    glUseProgram(prog);
    s->draw(prog, in.frame.exact, backs);
  }
}

bool writes_opaque_depth(const PassInputs& in) {
  if (!in.opaque.empty() || !in.opaque_lines.empty() || in.view.panel_texture) return true;
  for (const LineBuffers* l : in.transparent_lines)
    if (l->has_halo()) return true;
  return false;
}

bool volume_in_transparency(const PassInputs& in) {
  return in.volume && has_transparent(in) && in.view.transparency != View::Transparency::Blended;
}

bool has_transparent(const PassInputs& in) { return !in.transparent.empty() || !in.transparent_lines.empty(); }

void begin_transparent_geometry(const PassInputs& in) {
  if (!writes_opaque_depth(in)) glDisable(GL_DEPTH_TEST);
  else glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glEnable(GL_BLEND);
}

void draw_fullscreen_triangle(GLuint vao) {
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace fc
