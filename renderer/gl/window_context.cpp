#include "renderer/gl/window_context.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace fc {

namespace {
std::string glfw_error() {
  const char* d = nullptr;
  glfwGetError(&d);
  return d ? d : "unknown GLFW error";
}
}  // namespace

std::unique_ptr<WindowContext> WindowContext::create(int width, int height, const std::string& title, std::string* why_not) {
  auto fail = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::unique_ptr<WindowContext>();
  };
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return fail("no display (DISPLAY and WAYLAND_DISPLAY are unset)");
  if (!glfwInit()) return fail("GLFW could not start: " + glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    const std::string why = "no OpenGL 4.5 core window: " + glfw_error();
    glfwTerminate();
    return fail(why);
  }
  std::unique_ptr<WindowContext> c(new WindowContext);
  c->window_ = w;
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  c->info_ = current_gl_info("window");
  return c;
}

WindowContext::~WindowContext() {
  if (window_) {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
}

void WindowContext::make_current() const { glfwMakeContextCurrent(window_); }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) || glfwGetKey(window_, GLFW_KEY_ESCAPE) == GLFW_PRESS; }
void WindowContext::poll_events() { glfwPollEvents(); }
void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }
void WindowContext::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

}  // namespace fc
