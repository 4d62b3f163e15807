#pragma once
// OpenGL 4.5 core contexts in desktop windows (GLFW). A GlfwSession holds GLFW's library state
// for as long as any window lives; windows are made and their events polled on the thread
// that made the session, while each window's context may be current on a render thread of
// its own.
#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "core/desktop_input.h"
#include "core/gui_input.h"
#include "renderer/gl/gl_context.h"

struct GLFWwindow;

namespace fc {

class GlfwSession {
 public:
  // Null, with the reason in *why_not, when there is no display or GLFW cannot start.
  static std::unique_ptr<GlfwSession> start(std::string* why_not);
  ~GlfwSession();
  GlfwSession(const GlfwSession&) = delete;
  GlfwSession& operator=(const GlfwSession&) = delete;
  void poll_events();

 private:
  GlfwSession() = default;
};

struct WindowOptions {
  std::string title = "flowcave";
  glm::ivec2 position{-1}, size{1280, 720};  // position -1: where the window system puts it
  bool fullscreen = false;
  int monitor = 0;
  bool stereo = false;  // quad-buffered; without support the window is made without it
};

class WindowContext : public GlContext {
 public:
  // Null, with the reason in *why_not, when no 4.5 core window can be made.
  static std::unique_ptr<WindowContext> create(GlfwSession& session, const WindowOptions& options, std::string* why_not);
  ~WindowContext() override;
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  void make_current() const override;
  void release_current() const;  // so another thread can make it current
  const GlInfo& info() const override { return info_; }

  bool should_close() const;   // closed by the user, or Escape pressed
  bool close_clicked() const;  // closed by the user (not Escape: a GUI may be using it)
  void swap_buffers();
  void framebuffer_size(int& width, int& height) const;
  bool stereo() const { return stereo_; }  // quad-buffered stereo was granted
  // Input, polled (GLFW key and mouse button codes).
  bool key_down(int glfw_key) const;
  bool mouse_down(int glfw_button) const;
  glm::dvec2 cursor() const;
  // The scrolling and text typed since the last call (GLFW callbacks, main thread).
  float take_scroll();
  std::string take_text();

 private:
  WindowContext() = default;
  GLFWwindow* window_ = nullptr;
  GlInfo info_;
  bool stereo_ = false;
  float scroll_ = 0.f;
  std::string text_;
  friend struct WindowCallbacks;
};

DesktopInput read_desktop_input(const WindowContext& window);
// The window's keys, mouse, scrolling and text for a GUI (the operator console).
GuiInput read_gui_input(WindowContext& window);

}  // namespace fc
