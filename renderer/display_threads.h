#pragma once
// The local transport's renderer side: one thread per display window, each with a GL context
// of its own (a GLFW window, or headless EGL on the window's GPU) and a Renderer. Every
// window draws the FrameState it is given and all of them swap on one software barrier, so
// every window shows the same frame. The scene is shared by pointer, never copied; a new
// version is uploaded by each thread before the first frame that uses it.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/display.h"
#include "core/frame_state.h"
#include "core/gui_draw_list.h"
#include "core/scene.h"
#include "core/scene_style.h"
#include "renderer/display_frame.h"
#include "renderer/pass_timer.h"
#include "renderer/gl/window_context.h"
#include "renderer/view.h"

namespace fc {

// What a window showed at one swap.
struct SwapRecord {
  int window = 0;
  std::uint64_t frame = 0;
  float phase = 0.f;
  std::uint64_t scene_version = 0;
  std::uint64_t style_version = 0;  // 0: the scene's own look
  int uploads = 0;                  // scene versions this window's renderer has uploaded so far
  PassTimes gpu;                    // the window's newest GPU pass times at this swap (draws 0: none yet)
  std::uint64_t triangles = 0;      // surface triangles its eye views drew this frame, after culling
};

class DisplayThreads {
 public:
  // Drives `windows` (indices into display.windows: the ones this process's node owns). With
  // `glfw` the windows open on screen (made here, on the calling thread); without, they
  // render headless and keep their images. Throws when a window or context cannot be made.
  // `before_swap` runs once per frame, after every window has drawn and before any swaps (the
  // MPI transport puts its barrier there, so windows on every rank swap together).
  DisplayThreads(const Display& display, std::vector<int> windows, const RenderStyle& style, GlfwSession* glfw = nullptr,
                 std::function<void()> before_swap = {});
  ~DisplayThreads();
  DisplayThreads(const DisplayThreads&) = delete;
  DisplayThreads& operator=(const DisplayThreads&) = delete;

  // Every window renders `state` with `scene` and swaps; returns once all have. A scene whose
  // version differs from the last one is uploaded first, on every thread; a `style` (the
  // materials and render style of a style edit) is applied without uploading geometry, and
  // its render style replaces the constructor's. Throws what a render thread threw.
  // `overlay` (the operator console) is drawn over the first window's image.
  // `room_panel` (the console inside a CAVE) is drawn in every channel of every window.
  void draw_frame(const FrameState& state, std::shared_ptr<const Scene> scene, std::shared_ptr<const SceneStyle> style = nullptr,
                  std::shared_ptr<const GuiDrawList> overlay = nullptr, std::optional<RoomPanelImage> room_panel = std::nullopt);

  // On screen, the next frame's images are also kept, for last_frames() (a screenshot; they
  // are drawn once more offscreen).
  void capture_next_frame() { capture_next_ = true; }
  // Headless (or after capture_next_frame): each driven window's images of the last frame (in
  // `windows` order).
  std::vector<WindowFrame> last_frames() const;
  std::vector<SwapRecord> swaps() const;  // every swap so far, in order
  // Per driven window, the GPU time of its passes in the newest frames the GPU has finished.
  std::vector<PassTimes> pass_times() const;
  bool should_close() const;              // a window was closed (or Escape pressed)
  // Whether Escape closes the windows (not while the console's text field has the keyboard).
  void set_escape_closes(bool closes) { escape_closes_ = closes; }
  // The desktop's controls in the first window at its last swap (windows only).
  DesktopInput desktop_input() const;
  // The first window's keys, mouse, scrolling and text at its last swap, for the console, and
  // its framebuffer's size (windows only).
  GuiInput gui_input() const;
  glm::ivec2 first_window_size() const;
  const std::vector<int>& windows() const { return windows_; }

 private:
  struct Shared;
  void start_thread(std::size_t i);  // the render thread of windows_[i]
  std::vector<int> windows_;
  std::unique_ptr<Shared> shared_;
  bool capture_next_ = false;
  bool escape_closes_ = true;
};

}  // namespace fc
