#include "renderer/display_threads.h"

#include <algorithm>
#include <barrier>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <epoxy/gl.h>

#include "renderer/gl/headless_context.h"
#include "renderer/gui_pass.h"

namespace fc {

namespace {
// Runs the before-swap hook as the `rendered` barrier completes, on one thread.
struct BeforeSwap {
  const std::function<void()>* hook;
  void operator()() noexcept {
    if (*hook) (*hook)();
  }
};
}  // namespace

struct DisplayThreads::Shared {
  std::function<void()> before_swap;
  Display display;
  Stereo stereo;  // the display's own, which a frame's eye separation or stereo preview overrides
  View style;
  GlfwSession* glfw = nullptr;
  std::vector<std::unique_ptr<WindowContext>> contexts;  // window mode, one per driven window
  // Published by draw_frame before the `go` barrier, read by the threads after it.
  FrameState state;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const SceneStyle> scene_style;  // null: the scene's own look and `style`
  std::shared_ptr<const GuiDrawList> overlay;      // over the first window
  std::optional<RoomPanelImage> room_panel;        // in every channel
  bool stop = false;
  bool capture = false;  // windows: keep this frame's images too
  std::barrier<> go, done;
  std::barrier<BeforeSwap> rendered;
  mutable std::mutex mutex;  // guards the records below
  std::vector<WindowFrame> frames;
  std::vector<SwapRecord> swaps;
  std::vector<PassTimes> pass_times;
  std::exception_ptr error;
  std::atomic<bool> closed{false};
  DesktopInput desktop;  // guarded by mutex
  GuiInput gui;          // guarded by mutex
  glm::ivec2 first_size{0};
  std::vector<std::thread> threads;

  Shared(std::ptrdiff_t n, std::function<void()> hook)
      : before_swap(std::move(hook)), go(n + 1), done(n + 1), rendered(std::max<std::ptrdiff_t>(n, 1), BeforeSwap{&before_swap}) {}
};

namespace {

// Draws one window's eye views into its back buffer(s).
void present_window(Renderer& r, const Display& d, const Window& w, const WindowContext& context, const FrameState& f, const Bounds& bounds,
                    const View& style) {
  HeadPose head{f.head_position, f.head_orientation};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDrawBuffer(context.stereo() ? GL_BACK_LEFT : GL_BACK);
  glClearColor(style.background.r, style.background.g, style.background.b, style.background.a);
  glClear(GL_COLOR_BUFFER_BIT);
  if (context.stereo()) {
    glDrawBuffer(GL_BACK_RIGHT);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  for (const EyeView& v : eye_views(w, d.stereo)) {
    r.draw(eye_view(d, w, v, head, f.room_from_world, bounds, style));
    if (d.stereo.mode == StereoMode::Anaglyph && v.buffer != StereoBuffer::Back) {
      r.present(0, GL_BACK, v.viewport, v.buffer == StereoBuffer::BackLeft ? glm::bvec3(true, false, false) : glm::bvec3(false, true, true));
    } else if (v.buffer == StereoBuffer::Back) {
      r.present(0, GL_BACK, v.viewport);
    } else if (context.stereo()) {
      r.present(0, v.buffer == StereoBuffer::BackLeft ? GL_BACK_LEFT : GL_BACK_RIGHT, v.viewport);
    } else if (v.buffer == StereoBuffer::BackLeft) {
      r.present(0, GL_BACK, v.viewport);  // no quad-buffered visual: the left eye only
    }
  }
}

}  // namespace

DisplayThreads::DisplayThreads(const Display& display, std::vector<int> windows, const RenderStyle& style, GlfwSession* glfw,
                               std::function<void()> before_swap)
    : windows_(std::move(windows)), shared_(std::make_unique<Shared>(std::ptrdiff_t(windows_.size()), std::move(before_swap))) {
  Shared& s = *shared_;
  s.display = display;
  s.stereo = display.stereo;
  s.style = View(style);
  s.glfw = glfw;
  s.frames.resize(windows_.size());
  s.pass_times.resize(windows_.size());
  for (int w : windows_)
    if (w < 0 || w >= int(display.windows.size())) throw std::invalid_argument("no window " + std::to_string(w) + " in the display");
  if (glfw) {
    for (int w : windows_) {
      const Window& win = display.windows[std::size_t(w)];
      WindowOptions o;
      o.title = "flowcave: " + (win.name.empty() ? "window " + std::to_string(w) : win.name);
      o.position = win.position;
      o.size = win.size;
      o.fullscreen = win.fullscreen;
      o.monitor = win.monitor;
      o.stereo = display.stereo.mode == StereoMode::QuadBuffer;
      std::string why;
      auto c = WindowContext::create(*glfw, o, &why);
      if (!c) throw std::runtime_error("window '" + win.name + "': " + why);
      if (o.stereo && !c->stereo()) std::fprintf(stderr, "flowcave: window '%s': no quad-buffered stereo here; showing the left eye\n", win.name.c_str());
      c->release_current();
      s.contexts.push_back(std::move(c));
    }
  }
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    try {
      start_thread(i);
    } catch (const std::exception& e) {
      // The threads that did start wait at `go`: arrive for the ones that did not, let the
      // others see `stop`, join them all, and say which window could not start.
      s.stop = true;
      for (std::size_t k = i; k < windows_.size(); ++k) s.go.arrive_and_drop();
      s.go.arrive_and_wait();
      for (std::thread& t : s.threads) t.join();
      s.threads.clear();
      const Window& w = display.windows[std::size_t(windows_[i])];
      throw std::runtime_error("window '" + (w.name.empty() ? std::to_string(windows_[i]) : w.name) + "': its render thread could not start (" +
                               e.what() + "; " + std::to_string(i) + " of " + std::to_string(windows_.size()) + " started)");
    }
  }
}

void DisplayThreads::start_thread(std::size_t i) {
  Shared& s = *shared_;
  s.threads.emplace_back([&s, i, index = windows_[i]] {
    std::unique_ptr<HeadlessContext> headless;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<GuiPass> gui;
    bool failed = false;
    auto fail = [&] {
      std::lock_guard lock(s.mutex);
      if (!s.error) s.error = std::current_exception();
      failed = true;
    };
    try {
      if (s.contexts.empty()) headless = HeadlessContext::create(s.display.windows[std::size_t(index)].gpu);
      else s.contexts[i]->make_current();
      renderer = std::make_unique<Renderer>();
    } catch (...) {
      fail();
    }
    Bounds bounds;  // of the current scene, computed once per version
    for (;;) {
      s.go.arrive_and_wait();
      if (s.stop) break;
      const std::uint64_t triangles_before = renderer ? renderer->triangles_drawn() : 0;
      if (!failed) {
        try {
          if (s.scene && (renderer->uploads() == 0 || s.scene->version != renderer->scene_version())) {
            renderer->set_scene(s.scene);
            bounds = bounds_of(*s.scene);
          }
          View base = s.style;
          if (s.scene_style) {
            renderer->set_style(*s.scene_style);
            static_cast<RenderStyle&>(base) = s.scene_style->view;
          }
          const Window& w = s.display.windows[std::size_t(index)];
          View style = frame_style(base, s.state);
          Bounds view_bounds = bounds;  // the channels' depth ranges hold the panel too
          if (s.room_panel && s.room_panel->gui && !s.room_panel->gui->empty()) {
            if (!gui) gui = std::make_unique<GuiPass>();
            style.panel_texture = gui->draw_to_texture(*s.room_panel->gui);
            const glm::mat4 world_from_room = glm::inverse(s.state.room_from_world);
            for (int c = 0; c < 4; ++c) style.panel_corners[std::size_t(c)] = glm::vec3(world_from_room * glm::vec4(s.room_panel->corners[std::size_t(c)], 1.f));
            for (const glm::vec3& c : style.panel_corners) view_bounds.add(c);
          }
          if (s.contexts.empty()) {
            WindowFrame f = render_window(*renderer, s.display, index, HeadPose{s.state.head_position, s.state.head_orientation},
                                          s.state.room_from_world, view_bounds, style);
            if (i == 0 && s.overlay && !s.overlay->empty()) {
              if (!gui) gui = std::make_unique<GuiPass>();
              gui->draw_to_texture(*s.overlay);
              composite_gui(f.image, gui->capture_texture());
            }
            std::lock_guard lock(s.mutex);
            s.frames[i] = std::move(f);
          } else {
            if (s.capture) {
              WindowFrame f = render_window(*renderer, s.display, index, HeadPose{s.state.head_position, s.state.head_orientation},
                                            s.state.room_from_world, view_bounds, style);
              std::lock_guard lock(s.mutex);
              s.frames[i] = std::move(f);
            }
            present_window(*renderer, s.display, w, *s.contexts[i], s.state, view_bounds, style);
            if (i == 0 && s.overlay && !s.overlay->empty()) {
              if (!gui) gui = std::make_unique<GuiPass>();
              int fw = 0, fh = 0;
              s.contexts[i]->framebuffer_size(fw, fh);
              glDrawBuffer(s.contexts[i]->stereo() ? GL_BACK_LEFT : GL_BACK);
              gui->draw(*s.overlay, 0, {0, 0, fw, fh});
            }
            glFlush();
          }
        } catch (...) {
          fail();
        }
      }
      if (!failed && renderer) {
        const PassTimes t = renderer->take_pass_times();
        if (t.draws) {
          std::lock_guard lock(s.mutex);
          s.pass_times[i] = t;
        }
      }
      s.rendered.arrive_and_wait();  // every window has drawn this frame: swap together
      // Swapping may happen on any thread; input is read on the main thread (draw_frame).
      if (!failed && !s.contexts.empty()) s.contexts[i]->swap_buffers();
      {
        std::lock_guard lock(s.mutex);
        s.swaps.push_back({index, s.state.frame, s.state.phase, s.scene ? s.scene->version : 0, s.scene_style ? s.scene_style->version : 0,
                           renderer ? renderer->uploads() : 0, s.pass_times[i],
                           renderer ? renderer->triangles_drawn() - triangles_before : 0});
      }
      s.done.arrive_and_wait();
    }
    renderer.reset();  // GL objects go while the context is current
    gui.reset();
    if (!s.contexts.empty()) s.contexts[i]->release_current();
  });
}

DisplayThreads::~DisplayThreads() {
  Shared& s = *shared_;
  if (s.threads.empty()) return;
  s.stop = true;
  s.go.arrive_and_wait();
  for (std::thread& t : s.threads) t.join();
}

void DisplayThreads::draw_frame(const FrameState& state, std::shared_ptr<const Scene> scene, std::shared_ptr<const SceneStyle> style,
                                std::shared_ptr<const GuiDrawList> overlay, std::optional<RoomPanelImage> room_panel) {
  Shared& s = *shared_;
  s.display.stereo = s.stereo;  // the threads wait at `go`: their display may change here
  if (state.eye_separation > 0.f) s.display.stereo.eye_separation = state.eye_separation;
  if (state.stereo_mode >= 0 && state.stereo_mode <= int(StereoMode::Anaglyph)) s.display.stereo.mode = StereoMode(state.stereo_mode);
  s.overlay = std::move(overlay);
  s.room_panel = std::move(room_panel);
  s.capture = std::exchange(capture_next_, false);
  s.state = state;
  s.scene = std::move(scene);
  s.scene_style = std::move(style);
  s.go.arrive_and_wait();
  if (windows_.empty() && s.before_swap) s.before_swap();  // no window here: still keep step with the others
  s.done.arrive_and_wait();
  if (s.glfw) {
    // GLFW reads events and input on the main thread only.
    s.glfw->poll_events();
    for (const auto& c : s.contexts)
      if (escape_closes_ ? c->should_close() : c->close_clicked()) s.closed = true;
    if (!s.contexts.empty()) {
      const DesktopInput in = read_desktop_input(*s.contexts[0]);
      const GuiInput gui = read_gui_input(*s.contexts[0]);
      int fw = 0, fh = 0;
      s.contexts[0]->framebuffer_size(fw, fh);
      std::lock_guard lock(s.mutex);
      s.desktop = in;
      s.gui = gui;
      s.first_size = {fw, fh};
    }
  }
  std::lock_guard lock(s.mutex);
  if (s.error) std::rethrow_exception(s.error);
}

GuiInput DisplayThreads::gui_input() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->gui;
}

glm::ivec2 DisplayThreads::first_window_size() const {
  std::lock_guard lock(shared_->mutex);
  if (shared_->first_size.x > 0 || windows_.empty()) return shared_->first_size;
  return shared_->display.windows[std::size_t(windows_[0])].size;
}

std::vector<WindowFrame> DisplayThreads::last_frames() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->frames;
}

std::vector<PassTimes> DisplayThreads::pass_times() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->pass_times;
}

std::vector<SwapRecord> DisplayThreads::swaps() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->swaps;
}

bool DisplayThreads::should_close() const { return shared_->closed; }

DesktopInput DisplayThreads::desktop_input() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->desktop;
}

}  // namespace fc
