#pragma once
// The renderer every channel runs (Filament-style small API): give it a Scene, draw Views.
// set_scene uploads a scene once per version (meshes, tables, transfer functions); draw
// renders one view into an offscreen target: opaque surfaces, their outlines, then the
// transparent surfaces by the view's technique, composited over them. A GL 4.5 context
// (headless or window) must be current for every call, the destructor included.
#include <cstdint>
#include <memory>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/scene.h"
#include "core/scene_style.h"
#include "renderer/image.h"
#include "renderer/pass_timer.h"
#include "renderer/view.h"

namespace fc {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `scene` unless this very version is already on the GPU.
  void set_scene(std::shared_ptr<const Scene> scene);
  std::uint64_t scene_version() const;
  int uploads() const;  // how many scene versions were uploaded so far
  // Gives the current scene another look (materials, line styles, lights) unless this style
  // version is already applied; no geometry is uploaded. The style must fit the scene
  // (core/scene_style.h), else std::invalid_argument and nothing changes. A new scene
  // version starts with its own materials until the next set_style.
  void set_style(const SceneStyle& style);
  std::uint64_t style_version() const;
  int restyles() const;  // how many style versions were applied so far

  // Draws into the offscreen target (the view's size plus its guard band).
  void draw(const View& view);
  // The last draw without its guard band: colour, and with `with_depth` the distance from the
  // eye per pixel (+infinity where nothing opaque is).
  Image capture(bool with_depth = false) const;
  // The last draw (without guard band) copied into `framebuffer` (0: a window's), scaled.
  void blit_to(unsigned framebuffer, int width, int height) const;
  // The last draw (without guard band) drawn 1:1 into `viewport` (x, y from the bottom left,
  // the draw's size) of `framebuffer` and its draw buffer (GL_BACK, GL_BACK_LEFT, ...),
  // writing only the colour channels in `mask` (anaglyph stereo).
  void present(unsigned framebuffer, unsigned draw_buffer, const glm::ivec4& viewport, const glm::bvec3& mask = glm::bvec3(true)) const;
  Image render(const View& view, bool with_depth = false);
  // The GPU time of the passes of the draws finished since the last call (never waits).
  PassTimes take_pass_times();
  // The surface triangles the draws' frusta kept (their chunks), summed over every draw so far,
  // each surface counted once per draw however many passes drew it.
  std::uint64_t triangles_drawn() const;
  // The same for the segments of illuminated lines (their halos not counted).
  std::uint64_t segments_drawn() const;
  // The last draw (without guard band) copied into `texture`, an RGBA32F 2D texture of its size.
  void copy_color_to(unsigned texture) const;

 private:
  // What the current materials make of the uploaded scene: whether line AO shades it, and
  // the bounds of its transparent surfaces (the moments' depth range).
  void update_look();
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fc
