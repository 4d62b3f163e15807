#include "renderer/gl/window_context.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <utility>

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

struct WindowCallbacks {
  static void scroll(GLFWwindow* w, double, double y) { static_cast<WindowContext*>(glfwGetWindowUserPointer(w))->scroll_ += float(y); }
  static void character(GLFWwindow* w, unsigned int c) {
    std::string& t = static_cast<WindowContext*>(glfwGetWindowUserPointer(w))->text_;
    if (c < 0x80) t += char(c);  // UTF-8 of the code point
    else if (c < 0x800) t += char(0xC0 | (c >> 6)), t += char(0x80 | (c & 0x3F));
    else if (c < 0x10000) t += char(0xE0 | (c >> 12)), t += char(0x80 | ((c >> 6) & 0x3F)), t += char(0x80 | (c & 0x3F));
    else t += char(0xF0 | (c >> 18)), t += char(0x80 | ((c >> 12) & 0x3F)), t += char(0x80 | ((c >> 6) & 0x3F)), t += char(0x80 | (c & 0x3F));
  }
};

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
  glfwSetWindowUserPointer(w, c.get());
  glfwSetScrollCallback(w, WindowCallbacks::scroll);
  glfwSetCharCallback(w, WindowCallbacks::character);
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
bool WindowContext::close_clicked() const { return glfwWindowShouldClose(window_); }
void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }
bool WindowContext::key_down(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool WindowContext::mouse_down(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }
glm::dvec2 WindowContext::cursor() const {
  glm::dvec2 p;
  glfwGetCursorPos(window_, &p.x, &p.y);
  return p;
}

float WindowContext::take_scroll() { return std::exchange(scroll_, 0.f); }
std::string WindowContext::take_text() { return std::exchange(text_, {}); }

GuiInput read_gui_input(WindowContext& w) {
  const std::pair<int, GuiKey> keys[] = {
      {GLFW_KEY_TAB, kGuiTab},       {GLFW_KEY_LEFT, kGuiLeft},       {GLFW_KEY_RIGHT, kGuiRight}, {GLFW_KEY_UP, kGuiUp},
      {GLFW_KEY_DOWN, kGuiDown},     {GLFW_KEY_PAGE_UP, kGuiPageUp},  {GLFW_KEY_PAGE_DOWN, kGuiPageDown}, {GLFW_KEY_HOME, kGuiHome},
      {GLFW_KEY_END, kGuiEnd},       {GLFW_KEY_INSERT, kGuiInsert},   {GLFW_KEY_DELETE, kGuiDelete}, {GLFW_KEY_BACKSPACE, kGuiBackspace},
      {GLFW_KEY_SPACE, kGuiSpace},   {GLFW_KEY_ENTER, kGuiEnter},     {GLFW_KEY_KP_ENTER, kGuiEnter}, {GLFW_KEY_ESCAPE, kGuiEscape},
      {GLFW_KEY_A, kGuiA},           {GLFW_KEY_C, kGuiC},             {GLFW_KEY_V, kGuiV},         {GLFW_KEY_X, kGuiX},
      {GLFW_KEY_Y, kGuiY},           {GLFW_KEY_Z, kGuiZ},             {GLFW_KEY_F1, kGuiF1}};
  GuiInput in;
  for (const auto& [key, ours] : keys)
    if (w.key_down(key)) in.keys |= 1u << ours;
  const glm::dvec2 c = w.cursor();
  in.mouse = glm::vec2(float(c.x), float(c.y));
  in.buttons = {w.mouse_down(GLFW_MOUSE_BUTTON_LEFT), w.mouse_down(GLFW_MOUSE_BUTTON_RIGHT), w.mouse_down(GLFW_MOUSE_BUTTON_MIDDLE)};
  in.ctrl = w.key_down(GLFW_KEY_LEFT_CONTROL) || w.key_down(GLFW_KEY_RIGHT_CONTROL);
  in.shift = w.key_down(GLFW_KEY_LEFT_SHIFT) || w.key_down(GLFW_KEY_RIGHT_SHIFT);
  in.alt = w.key_down(GLFW_KEY_LEFT_ALT) || w.key_down(GLFW_KEY_RIGHT_ALT);
  in.wheel = w.take_scroll();
  in.text = w.take_text();
  return in;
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
