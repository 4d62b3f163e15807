#include "renderer/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "renderer/legend_pass.h"
#include "renderer/passes.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {
constexpr int kClipMargin = 256;  // pixels beyond the guard band where triangles are clipped
}  // namespace

struct Renderer::State {
  std::shared_ptr<const Scene> scene;
  std::uint64_t version = 0;
  int uploads = 0;
  std::vector<SurfaceBuffers> surfaces;
  std::vector<LineBuffers> lines;
  std::optional<VolumeBuffers> volume;  // the implicit flow volume
  // The wand's ray, uploaded again when it moves.
  std::optional<LineBuffers> wand;
  glm::vec3 wand_from{0.f}, wand_to{0.f}, wand_color{0.f};
  Bounds transparent_bounds, all_bounds;
  Lighting lighting;
  std::uint64_t style_version = 0;
  int restyles = 0;
  bool any_occlusion = false;  // a surface carries line AO that shades it or sets its opacity
  ProgramCache programs;
  // Targets per image size, so channels of different sizes (a window's viewports, a tile and
  // the whole wall) do not reallocate every frame; the last drawn is captured.
  std::vector<std::unique_ptr<FrameTargets>> targets;
  FrameTargets* current = nullptr;
  GlVertexArray fullscreen_vao;
  PassTimer timer;
  LegendPass legend;
  std::uint64_t triangles_drawn = 0, segments_drawn = 0;  // over every draw, after culling
  View last;  // the last view drawn, for capture
  glm::ivec2 last_origin{0};  // where its image's pixel (0, 0) lies in the target
  glm::mat4 last_projection{1.f};
  glm::vec4 pixel_to_ndc{0.f};  // ndc = (pixel + 0.5) * xy + zw
  GLint max_viewport[2] = {0, 0};  // GL_MAX_VIEWPORT_DIMS, asked once
};

Renderer::Renderer() : state_(std::make_unique<State>()) { state_->fullscreen_vao = GlVertexArray::create(); }
Renderer::~Renderer() = default;

void Renderer::set_scene(std::shared_ptr<const Scene> scene) {
  State& s = *state_;
  if (!scene) throw std::invalid_argument("set_scene: no scene");
  if (s.scene && scene->version == s.version) {
    s.scene = std::move(scene);
    return;
  }
  if (scene->lighting.lights.size() > std::size_t(kMaxPointLights)) {
    throw std::invalid_argument("scene has " + std::to_string(scene->lighting.lights.size()) + " point lights; at most " +
                                std::to_string(kMaxPointLights));
  }
  std::vector<SurfaceBuffers> uploaded;
  for (std::size_t i = 0; i < scene->surfaces.size(); ++i) {
    try {
      uploaded.push_back(SurfaceBuffers::upload(scene->surfaces[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("scene surface " + std::to_string(i) + ": " + e.what());
    }
  }
  std::vector<LineBuffers> lines;
  for (std::size_t i = 0; i < scene->lines.size(); ++i) {
    try {
      lines.push_back(LineBuffers::upload(scene->lines[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("scene lines " + std::to_string(i) + ": " + e.what());
    }
  }
  std::optional<VolumeBuffers> volume;
  if (scene->implicit) {
    volume = VolumeBuffers::upload(*scene->implicit);
    volume->set_look(scene->inflow, scene->volume_look);  // the look it was built with
  }
  s.surfaces = std::move(uploaded);  // only now: a failed upload keeps the previous scene
  s.lines = std::move(lines);
  s.volume = std::move(volume);
  s.all_bounds = bounds_of(*scene);
  s.lighting = scene->lighting;
  s.version = scene->version;
  s.style_version = 0;
  s.scene = std::move(scene);
  update_look();
  ++s.uploads;
}

void Renderer::set_style(const SceneStyle& style) {
  State& s = *state_;
  if (!s.scene) throw std::invalid_argument("set_style: no scene");
  if (style.version == s.style_version) return;
  validate(style, *s.scene);
  for (std::size_t i = 0; i < s.surfaces.size(); ++i) s.surfaces[i].set_material(style.surfaces[i]);
  for (std::size_t i = 0; i < s.lines.size(); ++i) s.lines[i].set_look(style.lines[i], style.line_styles[i]);
  if (s.volume) s.volume->set_look(style.inflow, style.volume_look);
  s.lighting = style.lighting;
  s.style_version = style.version;
  update_look();
  ++s.restyles;
}

void Renderer::update_look() {
  State& s = *state_;
  s.any_occlusion = false;
  s.transparent_bounds = Bounds{};
  for (std::size_t i = 0; i < s.surfaces.size(); ++i) {
    const SurfaceBuffers& b = s.surfaces[i];
    s.any_occlusion |= !s.scene->surfaces[i].mesh.ring_occlusion.empty() && (b.material.ao_strength > 0.f || !b.material.ao_opacity_map.empty());
    if (b.material.transparent && !b.bounds.empty) s.transparent_bounds.add(b.bounds.lo), s.transparent_bounds.add(b.bounds.hi);
  }
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    const Material& m = s.lines[i].material;
    s.any_occlusion |= !s.scene->lines[i].lines.occlusion.empty() && (m.ao_strength > 0.f || !m.ao_opacity_map.empty());
    if (m.transparent)
      for (const glm::vec3& p : s.scene->lines[i].lines.positions) s.transparent_bounds.add(p);
  }
}

std::uint64_t Renderer::style_version() const { return state_->style_version; }
int Renderer::restyles() const { return state_->restyles; }

std::uint64_t Renderer::scene_version() const { return state_->version; }
int Renderer::uploads() const { return state_->uploads; }


void Renderer::draw(const View& v) {
  if (v.width < 1 || v.height < 1 || v.width > 16384 || v.height > 16384) {
    throw std::invalid_argument("render size " + std::to_string(v.width) + "x" + std::to_string(v.height) + " is not in 1..16384");
  }
  if (v.guard_band < 0 || v.guard_band > 256) throw std::invalid_argument("guard band " + std::to_string(v.guard_band) + " is not in 0..256");
  if (v.moments != 4 && v.moments != 6 && v.moments != 8) throw std::invalid_argument("MBOIT moments must be 4, 6 or 8, not " + std::to_string(v.moments));
  State& s = *state_;
  const int g = v.guard_band;
  // A tile at an odd offset gets one more pixel on that side, so that its target's 2 x 2 pixel
  // quads are the whole image's: derivatives (fwidth, a texture's level of detail) are taken
  // across the same pixels in both.
  const glm::ivec2 pad(v.image_offset.x & 1, v.image_offset.y & 1);
  const int tw = v.width + 2 * g + pad.x, th = v.height + 2 * g + pad.y;
  s.current = nullptr;
  for (auto& t : s.targets)
    if (t->width == tw && t->height == th) s.current = t.get();
  if (!s.current) {
    if (s.targets.size() >= 4) s.targets.erase(s.targets.begin());  // the oldest size
    s.targets.push_back(std::make_unique<FrameTargets>());
    s.current = s.targets.back().get();
    s.current->resize(tw, th);
  }
  s.last = v;
  s.last_origin = glm::ivec2(g) + pad;
  const glm::ivec2 full = v.full_size.x > 0 ? v.full_size : glm::ivec2(v.width, v.height);
  if (v.full_size.x > 0 && (v.image_offset.x < 0 || v.image_offset.y < 0 || v.image_offset.x + v.width > full.x || v.image_offset.y + v.height > full.y)) {
    throw std::invalid_argument("view tile is not inside its full image");
  }
  // The clip planes sit kClipMargin pixels beyond the guard band, outside every target:
  // llvmpipe clips triangles at them (it has no guard band), and the vertices it makes there
  // round differently in a tile and in the whole image, whose viewports differ by an offset.
  // Out there they cannot change a pixel that is drawn. The targets stay their size.
  if (!s.max_viewport[0]) glGetIntegerv(GL_MAX_VIEWPORT_DIMS, s.max_viewport);
  const int k = std::max(0, std::min({kClipMargin, (s.max_viewport[0] - full.x - 2 * g) / 2, (s.max_viewport[1] - full.y - 2 * g) / 2}));
  const int m = g + k;  // pixels from the image's edge to the clip planes
  s.last_projection = with_guard_band(v.projection, full.x, full.y, m);
  // Target pixel i is pixel i + image_offset + k - pad of the full image with its margins.
  const glm::ivec2 first = v.image_offset + k - pad;
  s.pixel_to_ndc = glm::vec4(2.f / float(full.x + 2 * m), 2.f / float(full.y + 2 * m), 2.f * float(first.x) / float(full.x + 2 * m) - 1.f,
                             2.f * float(first.y) / float(full.y + 2 * m) - 1.f);

  FrameUniforms frame;
  frame.projection = s.last_projection;
  frame.pixel_to_ndc = s.pixel_to_ndc;
  frame.viewport_size = glm::vec2(full.x + 2 * m, full.y + 2 * m);
  frame.view_projection = frame.projection * v.view;
  frame.eye = v.eye;
  frame.view_dir = -glm::vec3(v.view[0][2], v.view[1][2], v.view[2][2]);
  frame.orthographic = v.projection[3][3] == 1.f;
  frame.lighting = s.lighting;
  frame.depth_cutoff = v.depth_cutoff;
  frame.depth_opacity_enabled = v.depth_opacity_enabled;
  frame.depth_opacity = v.depth_opacity;
  frame.features = std::string("#define FC_AO ") + (s.any_occlusion ? "1" : "0") + "\n#define FC_PULSE " + (v.pulse_enabled ? "1" : "0") +
                   "\n#define FC_CUTOFF " + (v.depth_cutoff > 0.f ? "1" : "0") + "\n#define FC_DEPTH_OPACITY " +
                   (v.depth_opacity_enabled ? "1" : "0") + "\n#define FC_DEPTH_COLOR " + (v.color_by_depth ? "1" : "0") + "\n#define FC_EXACT " +
                   (v.exact ? "1" : "0") + "\n#define FC_HEADLIGHT " + (s.lighting.headlight ? "1" : "0") + "\n#define FC_POINT_LIGHTS " +
                   std::to_string(std::min(int(s.lighting.lights.size()), kMaxPointLights)) + "\n";
  frame.exact = v.exact;
  frame.inverse_view_projection = glm::inverse(frame.view_projection);
  frame.pixel_origin = glm::vec2(first);
  frame.pulse_enabled = v.pulse_enabled;
  frame.pulse_width = v.pulse_width;
  frame.pulse = v.pulse;
  frame.phase = v.phase;
  const VolumeBuffers* volume = s.volume && s.volume->drawable() ? &*s.volume : nullptr;
  Bounds transparent_bounds = s.transparent_bounds;
  if (volume) {  // the moments' depth range covers the volume's box too
    transparent_bounds.add(volume->origin);
    transparent_bounds.add(volume->origin + volume->spacing * glm::vec3(volume->dims - 1));
  }
  frame.moment_range = moment_depth_range(transparent_bounds, v.eye, frame.view_dir, frame.orthographic);
  frame.color_depth_range = moment_depth_range(s.all_bounds, v.eye, frame.view_dir, frame.orthographic);
  frame.pulse_per_segment = v.pulse_per_segment;
  frame.pixels_per_unit = frame.projection[1][1] * 0.5f * frame.viewport_size.y;

  std::vector<const SurfaceBuffers*> opaque, transparent;
  const bool all_opaque = v.transparency == View::Transparency::Opaque;
  for (const SurfaceBuffers& b : s.surfaces) {
    if (!b.index_count) continue;
    (b.material.transparent && !all_opaque ? transparent : opaque).push_back(&b);
  }
  std::vector<const LineBuffers*> opaque_lines, transparent_lines;
  for (const LineBuffers& b : s.lines) {
    if (!b.segment_count) continue;
    (b.material.transparent && !all_opaque ? transparent_lines : opaque_lines).push_back(&b);
  }
  const float scene_radius = s.all_bounds.empty ? 1.f : s.all_bounds.radius();
  if (v.wand_ray) {
    const glm::vec3 to = v.wand_origin + v.wand_direction * v.wand_length;
    if (!s.wand || s.wand_from != v.wand_origin || s.wand_to != to || s.wand_color != v.wand_color) {
      LineSurface ray;
      ray.lines.positions = {v.wand_origin, to};
      ray.lines.offsets = {0, 2};
      ray.lines.color_value = ray.lines.opacity_value = {0.f, 0.f};
      ray.lines.arc_length = {0.f, v.wand_length};
      ray.material.color = v.wand_color;
      ray.material.ao_strength = 0.f;
      ray.style.width = 3.f;
      s.wand = LineBuffers::upload(ray);
      s.wand_from = v.wand_origin, s.wand_to = to, s.wand_color = v.wand_color;
    }
    opaque_lines.push_back(&*s.wand);
  }

  s.timer.begin_draw();
  // Each surface keeps the chunks this target's part of the frustum meets: pixels 0..tw, 0..th.
  const glm::vec4 target_ndc(s.pixel_to_ndc.z, s.pixel_to_ndc.z + float(tw) * s.pixel_to_ndc.x, s.pixel_to_ndc.w,
                             s.pixel_to_ndc.w + float(th) * s.pixel_to_ndc.y);
  // The depth cut-off removes what is nearer than it along the view direction (shading.glsl cut_off).
  const glm::vec4 cut_plane = v.depth_cutoff > 0.f ? glm::vec4(frame.view_dir, -glm::dot(frame.view_dir, v.eye) - v.depth_cutoff) : glm::vec4(0.f);
  for (const std::vector<const SurfaceBuffers*>* list : {&opaque, &transparent})
    for (const SurfaceBuffers* b : *list) {
      b->cull_to(frame.view_projection, target_ndc, cut_plane, list == &opaque);
      s.triangles_drawn += b->visible_triangles();
    }
  for (const std::vector<const LineBuffers*>* list : {&opaque_lines, &transparent_lines})
    for (const LineBuffers* b : *list) {
      b->cull_to(frame.view_projection, target_ndc, glm::vec2(s.pixel_to_ndc.x, s.pixel_to_ndc.y), list == &opaque_lines);
      s.segments_drawn += b->visible_segments();
    }
  if (v.exact) {  // the triangles' planes fragments decide from (renderer/view.h)
    const TimedPass timed(&s.timer, Pass::Planes);
    const GLuint planes = s.programs.get({"triangle_planes.comp"}, frame.features);
    set_frame_uniforms(planes, frame);
    for (const std::vector<const SurfaceBuffers*>* list : {&opaque, &transparent})
      for (const SurfaceBuffers* b : *list) b->update_planes(planes, v.pulse_enabled && v.pulse_width);
    const GLuint fronts = s.programs.get({"front_faces.comp"});
    set_frame_uniforms(fronts, frame);
    for (const std::vector<const SurfaceBuffers*>* list : {&opaque, &transparent})
      for (const SurfaceBuffers* b : *list) b->keep_front_faces(fronts);
  }
  FrameTargets& t = *s.current;
  glViewport(-first.x, -first.y, full.x + 2 * m, full.y + 2 * m);
  const float no_normal[4] = {0, 0, 0, 0};
  const float far_depth = 1.f;
  glClearNamedFramebufferfv(t.fbo.get(), GL_COLOR, 0, &v.background.x);
  // The normal target directly: the framebuffer's draw buffers may name the colour alone. Only
  // the outline pass reads it (a 1080p RGBA32F clear costs llvmpipe 10-20 ms).
  if (v.outlines) glClearTexImage(t.normal.get(), 0, GL_RGBA, GL_FLOAT, no_normal);
  glClearNamedFramebufferfv(t.fbo.get(), GL_DEPTH, 0, &far_depth);
  const PassInputs in{t, s.programs, frame, v, opaque, transparent, opaque_lines, transparent_lines, scene_radius, s.fullscreen_vao.get(), volume, &s.timer};
  const bool opaque_depth = writes_opaque_depth(in);
  if (opaque_depth) draw_opaque_pass(in);
  if (opaque_depth && v.outlines) draw_outline_pass(in);
  if (volume && !volume_in_transparency(in)) draw_volume_pass(in);
  if (has_transparent(in)) {
    switch (v.transparency) {
      case View::Transparency::Blended: draw_blended_pass(in); break;
      case View::Transparency::Exact: draw_depth_peeling(in); break;
      default: draw_mboit_passes(in); break;
    }
  }
  if (v.legend && !v.color_by_depth && s.scene && !s.scene->color_range.attribute.empty()) {
    // The lines' colour map (their first surface, the context), over the range its window spans.
    const std::size_t line_surfaces = s.surfaces.size() - std::min<std::size_t>(s.scene->flow_surfaces, s.surfaces.size());
    const Material* m = nullptr;
    const MaterialTextures* colors = nullptr;
    if (!s.lines.empty()) m = &s.lines[0].material, colors = &s.lines[0].textures;
    else if (line_surfaces > 0) m = &s.surfaces[0].material, colors = &s.surfaces[0].textures;
    if (m && !m->color) {
      const ValueRange& r = s.scene->color_range;
      const ColorLegend legend{r.attribute, r.min + m->value_window.x * (r.max - r.min), r.min + m->value_window.y * (r.max - r.min)};
      const glm::ivec4 area = v.legend_area.z > 0 ? v.legend_area : glm::ivec4(0, 0, full.x, full.y);
      s.legend.draw(legend, *colors, v.legend_corner, area, v.image_offset - glm::ivec2(g) - pad, t, s.programs, s.fullscreen_vao.get());
    }
  }
  s.timer.end_draw();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
}

PassTimes Renderer::take_pass_times() { return state_->timer.take(); }
std::uint64_t Renderer::triangles_drawn() const { return state_->triangles_drawn; }
std::uint64_t Renderer::segments_drawn() const { return state_->segments_drawn; }

Image Renderer::render(const View& v, bool with_depth) {
  draw(v);
  return capture(with_depth);
}

Image Renderer::capture(bool with_depth) const {
  const State& s = *state_;
  Image img;
  if (!s.current) return img;
  const FrameTargets& t = *s.current;
  const glm::ivec2 o = s.last_origin;
  const int w = s.last.width, h = s.last.height;
  img.width = w;
  img.height = h;
  img.pixels.resize(std::size_t(w) * std::size_t(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<glm::vec4> rows(img.pixels.size());
  glGetTextureSubImage(t.color.get(), 0, o.x, o.y, 0, w, h, 1, GL_RGBA, GL_FLOAT, GLsizei(rows.size() * sizeof(glm::vec4)), rows.data());
  for (int y = 0; y < h; ++y) {  // GL rows start at the bottom
    std::copy_n(rows.begin() + std::ptrdiff_t(y) * w, w, img.pixels.begin() + std::ptrdiff_t(h - 1 - y) * w);
  }
  if (with_depth) {
    std::vector<float> d(img.pixels.size());
    glGetTextureSubImage(t.depth.get(), 0, o.x, o.y, 0, w, h, 1, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(d.size() * sizeof(float)), d.data());
    const glm::mat4 inverse = glm::inverse(s.last_projection);
    img.depth.resize(d.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float z = d[std::size_t(y) * std::size_t(w) + std::size_t(x)];
        float distance = std::numeric_limits<float>::infinity();
        if (z < 1.f) {
          const glm::vec4 ndc((float(x + o.x) + 0.5f) * s.pixel_to_ndc.x + s.pixel_to_ndc.z,
                              (float(y + o.y) + 0.5f) * s.pixel_to_ndc.y + s.pixel_to_ndc.w, 2.f * z - 1.f, 1.f);
          const glm::vec4 p = inverse * ndc;
          distance = glm::length(glm::vec3(p) / p.w);
        }
        img.depth[std::size_t(h - 1 - y) * std::size_t(w) + std::size_t(x)] = distance;
      }
  }
  return img;
}

void Renderer::present(unsigned framebuffer, unsigned draw_buffer, const glm::ivec4& vp, const glm::bvec3& mask) const {
  const State& s = *state_;
  if (!s.current) return;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  if (framebuffer == 0) glDrawBuffer(draw_buffer);
  glViewport(vp.x, vp.y, vp[2], vp[3]);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glColorMask(mask.r, mask.g, mask.b, GL_TRUE);
  const GLuint copy = state_->programs.get({"fullscreen.vert", "copy_texture.frag"});
  glUseProgram(copy);
  glBindTextureUnit(unit::kCopySource, s.current->color.get());
  glUniform1i(glGetUniformLocation(copy, "u_source"), unit::kCopySource);
  glUniform2i(glGetUniformLocation(copy, "u_source_offset"), s.last_origin.x - vp.x, s.last_origin.y - vp.y);
  draw_fullscreen_triangle(s.fullscreen_vao.get());
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::copy_color_to(unsigned texture) const {
  const State& s = *state_;
  if (!s.current) return;
  const glm::ivec2 o = s.last_origin;
  glCopyImageSubData(s.current->color.get(), GL_TEXTURE_2D, 0, o.x, o.y, 0, texture, GL_TEXTURE_2D, 0, 0, 0, 0, s.last.width, s.last.height, 1);
}

void Renderer::blit_to(unsigned framebuffer, int width, int height) const {
  const State& s = *state_;
  if (!s.current) return;
  const glm::ivec2 o = s.last_origin;
  glBlitNamedFramebuffer(s.current->fbo.get(), framebuffer, o.x, o.y, o.x + s.last.width, o.y + s.last.height, 0, 0, width, height,
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace fc
