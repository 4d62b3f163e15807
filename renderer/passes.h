#pragma once
// The render passes of one frame, in order: halos and opaque surfaces and lines (colour,
// normals, depth), their outlines, then the transparent surfaces and lines by the view's
// technique, composited over the opaque image. Each pass is a function over the frame's targets and the uploaded surfaces.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/frame_targets.h"
#include "renderer/gl/program.h"
#include "renderer/line_buffers.h"
#include "renderer/pass_timer.h"
#include "renderer/surface_buffers.h"
#include "renderer/view.h"
#include "renderer/volume_buffers.h"

namespace fc {

// Per-frame uniforms every surface program reads.
struct FrameUniforms {
  glm::mat4 view_projection{1.f};
  glm::mat4 projection{1.f};  // with the guard band
  glm::vec4 pixel_to_ndc{0.f};  // target pixel -> NDC: (pixel + 0.5) * xy + zw
  glm::vec2 viewport_size{1.f};  // the whole image's, guard band included
  glm::vec3 eye{0.f}, view_dir{0.f, 0.f, -1.f};
  bool orthographic = false;
  glm::vec2 moment_range{1.f, 2.f};  // distances the moments' log depth spans
  Lighting lighting;
  float depth_cutoff = 0.f;
  bool depth_opacity_enabled = false;
  std::array<float, 4> depth_opacity{1.f, 1.f, 1.f, 1.f};
  // The shader features this frame uses (FC_AO, FC_PULSE, FC_CUTOFF, the lights, ...), as
  // #define lines every surface and line program is linked with.
  std::string features;
  bool pulse_enabled = false, pulse_width = false;
  Pulse pulse;
  float phase = 0.f;
  bool pulse_per_segment = false;  // lines: one pulse value per segment (else per fragment)
  glm::vec2 color_depth_range{1.f, 2.f};  // eye distances colour by depth spans (all geometry)
  float pixels_per_unit = 1.f;  // pixels per world unit at clip w = 1 (world-width lines)
  // Exact mode (View::exact): fragments decided from per-triangle data (their planes).
  bool exact = false;
  glm::mat4 inverse_view_projection{1.f};
  glm::vec2 pixel_origin{0.f};  // where target pixel (0, 0) lies in the viewport (whole pixels)
};

struct PassInputs {
  FrameTargets& targets;
  ProgramCache& programs;
  const FrameUniforms& frame;
  const View& view;
  const std::vector<const SurfaceBuffers*>& opaque;
  const std::vector<const SurfaceBuffers*>& transparent;
  const std::vector<const LineBuffers*>& opaque_lines;
  const std::vector<const LineBuffers*>& transparent_lines;
  float scene_radius;  // halo depth is a share of it
  GLuint fullscreen_vao;  // empty: full-screen passes make their triangle in the shader
  const VolumeBuffers* volume = nullptr;  // an implicit flow volume to draw (drawable())
  PassTimer* timer = nullptr;  // times each pass (TimedPass); null: untimed
};

void set_frame_uniforms(GLuint program, const FrameUniforms& frame);
// Every pass starts from, and leaves, the same GL state: depth test on (less, writes on), no
// blending (one, zero), no face culling, every colour channel written. A pass opens one of these
// first, so no pass depends on what the one before it left (a depth clear obeys the depth mask).
struct PassStateGuard {
  PassStateGuard();
  ~PassStateGuard();
  PassStateGuard(const PassStateGuard&) = delete;
  PassStateGuard& operator=(const PassStateGuard&) = delete;
};
// Whether the opaque pass writes depth: opaque surfaces, opaque lines or halos.
bool writes_opaque_depth(const PassInputs& in);
bool has_transparent(const PassInputs& in);
// The console's panel in the room (View::panel_texture), into the colour and depth targets.
void draw_room_panel(const PassInputs& in);
// State for drawing transparent surfaces: depth-tested against the opaque depth (when there is
// anything opaque), no depth writes, back faces culled, blending on. Surfaces cull the back faces
// of closed meshes only (each view ray meets a tube's front surface once, and that fragment
// carries the whole chord); open ones (ribbon strips, stream surfaces) show both sides.
void begin_transparent_geometry(const PassInputs& in);

// `surfaces`, in their order, with mesh.vert and `frag` under `defines`, each by the program
// variant its material needs: without the volumetric opacity (FC_VOLUMETRIC 0) for a constant
// one, without stripes (FC_STRIPES 0) where it has none. llvmpipe runs both sides of a branch on
// a uniform, so a feature a surface does not use is compiled out instead. Each variant is made
// current with the frame uniforms, then `prepare` sets its own uniforms.
void draw_surfaces(const PassInputs& in, const std::vector<const SurfaceBuffers*>& surfaces, std::string_view frag,
                   const std::string& defines, BackFaces backs, const std::function<void(GLuint)>& prepare = {});

// Illuminated lines (shaders/line.frag) in a pass: `pass` is its LINE_PASS, `defines` the
// pass's own (moment count). The program is made current with the frame uniforms set.
GLuint use_line_program(const PassInputs& in, int pass, const std::string& defines = {});
// The transparent lines with `program`, both sides of their strips.
void draw_transparent_lines(const PassInputs& in, GLuint program);
void draw_fullscreen_triangle(GLuint vao);

void draw_opaque_pass(const PassInputs& in);  // halos, opaque surfaces, opaque lines
void draw_line_halos(const PassInputs& in);
void draw_opaque_lines(const PassInputs& in);
void draw_outline_pass(const PassInputs& in);
void draw_blended_pass(const PassInputs& in);
void draw_mboit_passes(const PassInputs& in);
void draw_depth_peeling(const PassInputs& in);
// The implicit flow volume (renderer/volume_pass.cpp). Alone, ray-marched over the opaque image,
// each ray ended at the opaque depth: when there is no transparent geometry, and with blended
// transparency, whose surfaces are then composited over it whatever their depth
// (order-dependent against the volume, as blended transparency is). With MBOIT its samples
// join the moment and resolve passes; with exact transparency each stretch between two peeled
// layers is marched and put under the layers in front (draw_volume_segment).
void draw_volume_pass(const PassInputs& in);
// Whether the transparency technique composites the volume itself (MBOIT, exact).
bool volume_in_transparency(const PassInputs& in);
// The volume's rays: the program in use drawn over the target pixels whose rays can meet its box.
void draw_volume_rays(const PassInputs& in);
// The volume program `fragment` current, its textures and uniforms set, depth test off.
GLuint use_volume_program(const PassInputs& in, const char* fragment, const std::string& defines = {});
// Into the bound framebuffer, premultiplied, with the blending the caller set: the stretch of
// each pixel's ray behind `previous_depth` (0: none) and in front of `layer_depth` and the
// opaque depth.
void draw_volume_segment(const PassInputs& in, GLuint previous_depth, GLuint layer_depth);

}  // namespace fc
