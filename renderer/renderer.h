#pragma once
// The renderer every channel runs (Filament-style small API): give it a Scene, draw Views.
// set_scene uploads a scene once per version (meshes, tables, transfer functions); draw
// renders one view into an offscreen target: opaque surfaces, their outlines, then the
// transparent surfaces by the view's technique, composited over them. A GL 4.5 context
// (headless or window) must be current for every call, the destructor included.
#include <cstdint>
#include <memory>

#include "core/scene.h"
#include "renderer/image.h"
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

  // Draws into the offscreen target (the view's size plus its guard band).
  void draw(const View& view);
  // The last draw without its guard band: colour, and with `with_depth` the distance from the
  // eye per pixel (+infinity where nothing opaque is).
  Image capture(bool with_depth = false) const;
  // The last draw (without guard band) copied into `framebuffer` (0: a window's), scaled.
  void blit_to(unsigned framebuffer, int width, int height) const;
  Image render(const View& view, bool with_depth = false);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fc
