#pragma once
// An OpenGL 4.5 core context in a desktop window (GLFW). One window at a time: GLFW's library
// state lives as long as the window.
#include <memory>
#include <string>

#include "renderer/gl/gl_context.h"

struct GLFWwindow;

namespace fc {

class WindowContext : public GlContext {
 public:
  // Null, with the reason in *why_not, when there is no display or no 4.5 core context.
  static std::unique_ptr<WindowContext> create(int width, int height, const std::string& title, std::string* why_not);
  ~WindowContext() override;
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  void make_current() const override;
  const GlInfo& info() const override { return info_; }

  bool should_close() const;   // closed by the user, or Escape pressed
  void poll_events();
  void swap_buffers();
  void framebuffer_size(int& width, int& height) const;

 private:
  WindowContext() = default;
  GLFWwindow* window_ = nullptr;
  GlInfo info_;
};

}  // namespace fc
