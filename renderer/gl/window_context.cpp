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

std::unique_ptr<GlfwSession> GlfwSession::start(std::string* why_not) {
  auto fail = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::unique_ptr<GlfwSession>();
  };
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return fail("no display (DISPLAY and WAYLAND_DISPLAY are unset)");
  if (!glfwInit()) return fail("GLFW could not start: " + glfw_error());
  return std::unique_ptr<GlfwSession>(new GlfwSession);
}

GlfwSession::~GlfwSession() { glfwTerminate(); }
void GlfwSession::poll_events() { glfwPollEvents(); }

std::unique_ptr<WindowContext> WindowContext::create(GlfwSession&, const WindowOptions& o, std::string* why_not) {
  auto make = [&](bool stereo) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_STEREO, stereo ? GLFW_TRUE : GLFW_FALSE);
    GLFWmonitor* monitor = nullptr;
    if (o.fullscreen) {
      int count = 0;
      GLFWmonitor** monitors = glfwGetMonitors(&count);
      if (count > 0) monitor = monitors[o.monitor < count ? o.monitor : 0];
    }
    return glfwCreateWindow(o.size.x, o.size.y, o.title.c_str(), monitor, nullptr);
  };
  GLFWwindow* w = o.stereo ? make(true) : nullptr;
  const bool stereo = w != nullptr;
  if (!w) w = make(false);
  if (!w) {
    if (why_not) *why_not = "no OpenGL 4.5 core window: " + glfw_error();
    return nullptr;
  }
  if (o.position.x >= 0 && o.position.y >= 0 && !o.fullscreen) glfwSetWindowPos(w, o.position.x, o.position.y);
  std::unique_ptr<WindowContext> c(new WindowContext);
  c->window_ = w;
  c->stereo_ = stereo;
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  c->info_ = current_gl_info("window");
  return c;
}

WindowContext::~WindowContext() {
  if (window_) glfwDestroyWindow(window_);
}

void WindowContext::make_current() const { glfwMakeContextCurrent(window_); }
void WindowContext::release_current() const { glfwMakeContextCurrent(nullptr); }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) || glfwGetKey(window_, GLFW_KEY_ESCAPE) == GLFW_PRESS; }
void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }
bool WindowContext::key_down(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool WindowContext::mouse_down(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }
glm::dvec2 WindowContext::cursor() const {
  glm::dvec2 p;
  glfwGetCursorPos(window_, &p.x, &p.y);
  return p;
}

void WindowContext::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

DesktopInput read_desktop_input(const WindowContext& w) {
  // I/K forward and back, J/L turn, N/M sideways, U/O down and up, Home resets the view.
  const std::pair<int, DesktopKey> keys[] = {{GLFW_KEY_N, kKeyLeft},    {GLFW_KEY_M, kKeyRight},    {GLFW_KEY_U, kKeyDown},
                                             {GLFW_KEY_O, kKeyUp},      {GLFW_KEY_I, kKeyForward},  {GLFW_KEY_K, kKeyBack},
                                             {GLFW_KEY_J, kKeyTurnLeft}, {GLFW_KEY_L, kKeyTurnRight}, {GLFW_KEY_HOME, kKeyHome}};
  DesktopInput in;
  for (const auto& [key, bit] : keys)
    if (w.key_down(key)) in.keys |= bit;
  in.dragging = w.mouse_down(GLFW_MOUSE_BUTTON_LEFT);
  in.cursor = w.cursor();
  return in;
}

}  // namespace fc
